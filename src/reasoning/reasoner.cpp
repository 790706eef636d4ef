#include "llmbt/reasoning/reasoner.hpp"

#include "llmbt/reasoning/json_answer.hpp"

namespace llmbt::reasoning {
namespace {

// The steps or the question of an answer: a JSON answer read as the object, else as text.
FilteredAnswer read(const Answer& answer, const TextFilter& filter,
                    std::vector<std::string>& notes) {
  if (answer.format == AnswerFormat::Json) {
    if (auto read = read_json_answer(answer.text, filter)) return *read;
    notes.push_back("the answer is not the JSON object asked for: read as text");
  }
  return filter.filter(answer.text);
}

}  // namespace

Chat ModelStepWriter::chat(const Conversation& conversation, const map::SemanticMap& map) const {
  Chat chat = prompts_.first_chat(map, conversation.request);
  if (format_ == AnswerFormat::Json) {
    chat.messages.front().content += "\n" + prompts_.json_answer;
    chat.json = steps_format();
  }
  for (const Turn& turn : conversation.turns) {
    chat.messages.push_back({"assistant", turn.answer});
    chat.messages.push_back({"user", turn.kind == Turn::Kind::Repair
                                         ? fill(prompts_.repair, {{"problem", turn.text}})
                                         : fill(prompts_.answer, {{"answer", turn.text}})});
  }
  return chat;
}

Answer ModelStepWriter::answer(const Conversation& conversation, const map::SemanticMap& map) {
  Reply reply = model_.reply(chat(conversation, map));
  return {std::move(reply.content), format_, std::move(reply.note)};
}

Reasoning reason(StepWriter& writer, const TextFilter& filter, const std::string& request,
                 const map::SemanticMap& map, const ReasonHooks& hooks) {
  Reasoning out;
  Conversation conversation{request, {}};
  bool asked = false, repaired = false;
  // One first answer, at most one question and at most one repair.
  for (int round = 0; round < 3; ++round) {
    const Answer written = writer.answer(conversation, map);
    const std::string& answer = written.text;
    out.answers.push_back(answer);
    if (written.note) out.notes.push_back(*written.note);
    const FilteredAnswer filtered = read(written, filter, out.notes);
    if (filtered.question) {
      const auto reply = asked || !hooks.ask ? std::nullopt : hooks.ask(*filtered.question);
      if (!reply) {
        out.failure = "the request is unclear: " + *filtered.question;
        return out;
      }
      asked = true;
      out.notes.push_back("asked: " + *filtered.question + " -> " + *reply);
      conversation.turns.push_back({answer, Turn::Kind::UserAnswer, *reply});
      continue;
    }
    std::optional<std::string> problem;
    if (filtered.steps.empty())
      problem = "the answer has no steps";
    else if (hooks.check)
      problem = hooks.check(numbered(filtered.steps));
    if (!problem) {
      out.steps = filtered.steps;
      return out;
    }
    if (repaired) {
      out.failure = "the steps still cannot be carried out after one repair: " + *problem;
      return out;
    }
    repaired = true;
    out.notes.push_back("re-asked: " + *problem);
    conversation.turns.push_back({answer, Turn::Kind::Repair, *problem});
  }
  out.failure = "no usable steps after a question and a repair";
  return out;
}

}  // namespace llmbt::reasoning
