#include "llmbt/map/map_xml.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <span>

#include "../common/read_file.hpp"
#include "../common/xml_parse_error.hpp"
#include "llmbt/error.hpp"

namespace llmbt::map {

namespace {

constexpr double kLargestMetres = 100'000;  // any coordinate or size

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

std::string in_quotes(std::string_view s) { return "\"" + std::string(s) + "\""; }

bool blank(std::string_view s) {
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; });
}

// A short excerpt of text for a message, on one line.
std::string excerpt(std::string_view text) {
  std::string s;
  for (char c : text) {
    if (s.size() >= 30) {
      s += "...";
      break;
    }
    s += (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
  }
  auto first = s.find_first_not_of(' ');
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(' ') - first + 1);
}

// Reads the attributes of one element of the schema, failing with the element's line.
class ElementReader {
 public:
  ElementReader(const XMLElement& element, const std::string& source,
                std::span<const std::string_view> schema)
      : element_(element), source_(source), schema_(schema) {
    who_ = element.Name();
    if (const char* id = element.Attribute("id"); id && *id) who_ += " " + in_quotes(id);
  }

  const std::string& who() const { return who_; }
  int line() const { return element_.GetLineNum(); }

  [[noreturn]] void fail(const std::string& reason) const {
    throw InputError(source_, line(), who_ + ": " + reason);
  }

  std::optional<std::string> optional_text(const char* name) const {
    const char* v = element_.Attribute(name);
    if (!v) return std::nullopt;
    return std::string(v);
  }

  std::string required_id() const {
    std::string id = required_text("id");
    if (id.empty()) fail("id is empty");
    return id;
  }

  std::string required_text(const char* name) const {
    const char* v = element_.Attribute(name);
    if (!v) fail("missing attribute " + std::string(name) + case_hint(name));
    return v;
  }

  double required_number(const char* name) const { return to_number(name, required_text(name)); }

  std::optional<Vec3> size() const {
    static constexpr const char* kNames[] = {"size_x", "size_y", "size_z"};
    std::string given, missing;
    for (const char* n : kNames) {
      std::string& list = element_.Attribute(n) ? given : missing;
      list += (list.empty() ? "" : ", ") + std::string(n);
    }
    if (given.empty()) return std::nullopt;
    if (!missing.empty())
      fail(given + " given without " + missing + " (give all three sizes or none)");
    return Vec3{required_number("size_x"), required_number("size_y"), required_number("size_z")};
  }

  Vec3 position() const {
    return Vec3{required_number("x"), required_number("y"), required_number("z")};
  }

  Attributes unknown() const {
    Attributes out;
    for (const auto* a = element_.FirstAttribute(); a; a = a->Next()) {
      if (std::find(schema_.begin(), schema_.end(), std::string_view(a->Name())) != schema_.end())
        continue;
      out.emplace_back(a->Name(), a->Value());
    }
    return out;
  }

  // Map elements carry everything in attributes; nothing nests inside them.
  void expect_empty() const {
    for (const XMLNode* n = element_.FirstChild(); n; n = n->NextSibling()) {
      if (const XMLElement* child = n->ToElement()) {
        throw InputError(source_, child->GetLineNum(),
                         who_ + ": unexpected child element <" + std::string(child->Name()) +
                             "> (map elements do not nest; use parent= or on= instead)");
      }
      if (n->ToText() && !blank(n->Value())) {
        throw InputError(source_, n->GetLineNum(),
                         who_ + ": unexpected text " + in_quotes(excerpt(n->Value())));
      }
    }
  }

 private:
  double to_number(const char* name, const std::string& text) const {
    double value = 0;
    const char* begin = text.data();
    const char* end = begin + text.size();
    auto [ptr, ec] = std::from_chars(begin, end, value, std::chars_format::general);
    std::string what = std::string(name) + "=" + in_quotes(text);
    if (ec == std::errc::result_out_of_range) fail(what + " is not a finite number (out of range)");
    if (ec != std::errc() || ptr != end) fail(what + " is not a number");
    if (!std::isfinite(value)) fail(what + " is not a finite number");
    // Positions and sizes in metres: a scene is far smaller than this (1e308 drew "-nan").
    if (std::abs(value) > kLargestMetres)
      fail(what + " is more than " + std::to_string(static_cast<int>(kLargestMetres)) +
           " m from 0 (a map holds one scene)");
    return value;
  }

  // " (found ID=; attribute names are lowercase)" when only the case differs.
  std::string case_hint(std::string_view name) const {
    for (const auto* a = element_.FirstAttribute(); a; a = a->Next()) {
      std::string_view other = a->Name();
      if (other.size() == name.size() &&
          std::equal(other.begin(), other.end(), name.begin(), [](char x, char y) {
            return std::tolower(static_cast<unsigned char>(x)) == y;
          })) {
        return " (found " + std::string(other) + "=; attribute names are lowercase)";
      }
    }
    return "";
  }

  const XMLElement& element_;
  const std::string& source_;
  std::span<const std::string_view> schema_;
  std::string who_;
};

// The `kind` attribute, one of the schema's tokens.
template <class Kind>
Kind read_kind(ElementReader& r, std::optional<Kind> (*from_string)(std::string_view),
               const std::string& allowed) {
  const std::string kind = r.required_text("kind");
  const std::optional<Kind> k = from_string(kind);
  if (!k) r.fail("unknown kind " + in_quotes(kind) + " (allowed: " + allowed + ")");
  return *k;
}

Robot read_robot(const XMLElement& e, const std::string& source) {
  ElementReader r(e, source, kRobotAttributes);
  r.expect_empty();
  Robot robot;
  robot.line = r.line();
  robot.id = r.required_id();
  robot.kind = read_kind(r, robot_kind_from_string, allowed_robot_kinds());
  robot.position = r.position();
  robot.at = r.optional_text("at");
  robot.unknown_attributes = r.unknown();
  return robot;
}

// A true/false attribute; nullopt when absent.
std::optional<bool> read_flag(const ElementReader& r, const char* name) {
  auto value = r.optional_text(name);
  if (!value) return std::nullopt;
  if (*value == "true") return true;
  if (*value != "false")
    r.fail(std::string(name) + "=" + in_quotes(*value) + " must be \"true\" or \"false\"");
  return false;
}

Location read_location(const XMLElement& e, const std::string& source) {
  ElementReader r(e, source, kLocationAttributes);
  r.expect_empty();
  Location l;
  l.line = r.line();
  l.id = r.required_id();
  l.name = r.required_text("name");
  l.kind = read_kind(r, location_kind_from_string, allowed_location_kinds());
  l.parent = r.optional_text("parent");
  l.position = r.position();
  l.size = r.size();
  l.open = read_flag(r, "open");
  l.generated = read_flag(r, "generated").value_or(false);
  l.unknown_attributes = r.unknown();
  return l;
}

// `missing`: the object is one a belief did not see where it believed it (missing="true").
Object read_object(const XMLElement& e, const std::string& source, bool& missing) {
  ElementReader r(e, source, kObjectAttributes);
  r.expect_empty();
  Object o;
  o.line = r.line();
  o.id = r.required_id();
  o.name = r.required_text("name");
  o.color = r.required_text("color");
  o.shape = r.required_text("shape");
  o.category = r.optional_text("category");
  o.position = r.position();
  o.size = r.size();
  o.on = r.optional_text("on");
  o.holder = r.optional_text("holder");
  missing = read_flag(r, "missing").value_or(false);
  o.unknown_attributes = r.unknown();
  return o;
}

void read_root(const XMLElement& root, const std::string& source, SemanticMap& map) {
  ElementReader r(root, source, kRootAttributes);
  map.line = r.line();
  if (!root.Attribute("version"))
    r.fail("missing attribute version (this reader knows version=\"1\")");
  std::string version = r.required_text("version");
  if (version != "1")
    r.fail("version=" + in_quotes(version) + " is not supported (this reader knows version=\"1\")");
  map.scene = r.optional_text("scene").value_or("");
  map.frame = r.optional_text("frame").value_or("world");
  map.unit = r.optional_text("unit").value_or("m");
  map.unknown_attributes = r.unknown();

  int robot_line = 0;
  for (const XMLNode* n = root.FirstChild(); n; n = n->NextSibling()) {
    if (n->ToText()) {
      if (blank(n->Value())) continue;
      throw InputError(source, n->GetLineNum(),
                       "semantic_map: unexpected text " + in_quotes(excerpt(n->Value())));
    }
    const XMLElement* e = n->ToElement();
    if (!e) continue;  // comments
    std::string_view name = e->Name();
    if (name == "robot") {
      if (robot_line > 0) {
        throw InputError(source, e->GetLineNum(),
                         "second <robot> element (the first is on line " +
                             std::to_string(robot_line) + "); a map has exactly one robot");
      }
      robot_line = e->GetLineNum();
      map.robot = read_robot(*e, source);
    } else if (name == "location") {
      map.locations.push_back(read_location(*e, source));
    } else if (name == "object") {
      bool missing = false;
      Object o = read_object(*e, source, missing);
      (missing ? map.missing : map.objects).push_back(std::move(o));
    } else {
      throw InputError(source, e->GetLineNum(),
                       "unknown element <" + std::string(name) +
                           "> in <semantic_map> (allowed: robot, location, object)");
    }
  }
  if (robot_line == 0) r.fail("no <robot> element (a map has exactly one robot)");
}

// --- writing -------------------------------------------------------------------------------

void escape_into(std::string& out, std::string_view value) {
  for (char c : value) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\n':
        out += "&#10;";
        break;
      case '\r':
        out += "&#13;";
        break;
      case '\t':
        out += "&#9;";
        break;
      default:
        out += c;
    }
  }
}

void put(std::string& out, std::string_view name, std::string_view value) {
  out += ' ';
  out += name;
  out += "=\"";
  escape_into(out, value);
  out += '"';
}

void put(std::string& out, std::string_view name, double value) {
  if (value == 0) value = 0;  // no "-0"
  char buf[64];
  auto result = std::to_chars(buf, buf + sizeof buf, value);
  put(out, name, std::string_view(buf, static_cast<std::size_t>(result.ptr - buf)));
}

void put_optional(std::string& out, std::string_view name,
                  const std::optional<std::string>& value) {
  if (value) put(out, name, *value);
}

void put_vec(std::string& out, const Vec3& v, std::string_view prefix) {
  std::string name(prefix);
  put(out, name + "x", v.x);
  put(out, name + "y", v.y);
  put(out, name + "z", v.z);
}

void put_unknown(std::string& out, const Attributes& attributes) {
  for (const auto& [name, value] : attributes) put(out, name, value);
}

}  // namespace

SemanticMap parse_map(std::string_view xml, const std::string& source) {
  if (auto nul = xml.find('\0'); nul != std::string_view::npos) {
    int line = 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + nul, '\n'));
    throw InputError(source, line,
                     "malformed XML: the input contains a NUL byte (UTF-16 or binary file?)");
  }
  if (blank(xml)) throw InputError(source, 1, "empty input (expected a <semantic_map> document)");

  XMLDocument doc;
  doc.Parse(xml.data(), xml.size());
  if (doc.Error()) throw detail::xml_parse_error(doc, source, "semantic_map");

  const XMLElement* root = nullptr;
  for (const XMLNode* n = doc.FirstChild(); n; n = n->NextSibling()) {
    const XMLElement* e = n->ToElement();
    if (!e) continue;
    if (root) {
      throw InputError(source, e->GetLineNum(),
                       "second top-level element <" + std::string(e->Name()) +
                           "> (a map has one <semantic_map> root)");
    }
    root = e;
  }
  if (!root) throw InputError(source, 1, "no root element (expected <semantic_map>)");
  if (std::string_view(root->Name()) != "semantic_map") {
    throw InputError(
        source, root->GetLineNum(),
        "root element is <" + std::string(root->Name()) + ">, expected <semantic_map>");
  }

  SemanticMap map;
  read_root(*root, source, map);
  validate(map, source);
  return map;
}

SemanticMap read_map_file(const std::string& path) {
  return parse_map(detail::read_text_file(path), path);
}

std::string write_map(const SemanticMap& map) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<semantic_map";
  put(out, "version", "1");
  if (!map.scene.empty()) put(out, "scene", map.scene);
  put(out, "frame", map.frame);
  put(out, "unit", map.unit);
  put_unknown(out, map.unknown_attributes);
  out += ">\n";

  const Robot& r = map.robot;
  out += "  <robot";
  put(out, "id", r.id);
  put(out, "kind", to_string(r.kind));
  put_vec(out, r.position, "");
  put_optional(out, "at", r.at);
  put_unknown(out, r.unknown_attributes);
  out += "/>\n";

  for (const Location& l : map.locations) {
    out += "  <location";
    put(out, "id", l.id);
    put(out, "name", l.name);
    put(out, "kind", to_string(l.kind));
    put_optional(out, "parent", l.parent);
    put_vec(out, l.position, "");
    if (l.size) put_vec(out, *l.size, "size_");
    if (l.open) put(out, "open", std::string_view(*l.open ? "true" : "false"));
    if (l.generated) put(out, "generated", std::string_view("true"));
    put_unknown(out, l.unknown_attributes);
    out += "/>\n";
  }

  auto write_object = [&out](const Object& o, bool missing) {
    out += "  <object";
    put(out, "id", o.id);
    put(out, "name", o.name);
    put(out, "color", o.color);
    put(out, "shape", o.shape);
    put_optional(out, "category", o.category);
    put_vec(out, o.position, "");
    if (o.size) put_vec(out, *o.size, "size_");
    put_optional(out, "on", o.on);
    put_optional(out, "holder", o.holder);
    if (missing) put(out, "missing", std::string_view("true"));
    put_unknown(out, o.unknown_attributes);
    out += "/>\n";
  };
  for (const Object& o : map.objects) write_object(o, false);
  for (const Object& o : map.missing) write_object(o, true);

  out += "</semantic_map>\n";
  return out;
}

}  // namespace llmbt::map
