#include "llmbt/update/trace.hpp"

#include <nlohmann/json.hpp>
#include <ostream>

namespace llmbt::update {

Trace::Field Trace::text(std::string name, std::string value) {
  return {std::move(name), std::move(value), 0, Field::Kind::Text, {}};
}
Trace::Field Trace::number(std::string name, long long value) {
  return {std::move(name), {}, value, Field::Kind::Number, {}};
}
Trace::Field Trace::null(std::string name) {
  return {std::move(name), {}, 0, Field::Kind::Null, {}};
}
Trace::Field Trace::list(std::string name, std::vector<std::string> values) {
  return {std::move(name), {}, 0, Field::Kind::TextList, std::move(values)};
}

void Trace::write(unsigned long long tick, const std::string& event,
                  const std::vector<Field>& fields) {
  if (!out_) return;
  nlohmann::ordered_json line;
  line["tick"] = tick;
  line["event"] = event;
  for (const Field& f : fields) {
    switch (f.kind) {
      case Field::Kind::Text:
        line[f.name] = f.text;
        break;
      case Field::Kind::Number:
        line[f.name] = f.number;
        break;
      case Field::Kind::Null:
        line[f.name] = nullptr;
        break;
      case Field::Kind::TextList:
        line[f.name] = f.list;
        break;
    }
  }
  *out_ << line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
}

}  // namespace llmbt::update
