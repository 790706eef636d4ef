// The chat-completion reply reader, then the JSON answer reader, on any body a server may send.
#include "fuzz_target.hpp"
#include "llmbt/parser/keywords.hpp"
#include "llmbt/reasoning/json_answer.hpp"
#include "llmbt/reasoning/openai_client.hpp"
#include "llmbt/reasoning/text_filter.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const llmbt::parser::KeywordParser keywords(llmbt_fuzz::data_path("parser/keywords.yaml"));
  static const llmbt::reasoning::TextFilter filter(
      llmbt_fuzz::data_path("reasoning/filter.yaml"),
      [](const std::string& w) { return keywords.means_an_action(w); });
  const std::string body = llmbt_fuzz::text_of(data, size);
  if (const auto content = llmbt::reasoning::completion_content(body))
    (void)llmbt::reasoning::read_json_answer(*content, filter);
  (void)llmbt::reasoning::read_json_answer(body, filter);
  return 0;
}
