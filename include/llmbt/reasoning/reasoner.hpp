#pragma once
// The Reasoning module (paper, section IV.B, plus validation and clarification): a request and
// the semantic map in, descriptive steps out.
//
//   writer answers ─► text filter ─► steps ─► check (parse against map and ATL) ─► done
//        ▲                 │ a QUESTION            │ a problem
//        └── user's answer ┘ (ask once)            └── re-ask once, the problem stated
//
// The writer is a language model behind the prompts (ModelStepWriter) or the offline step
// writer (offline_writer.hpp). Every loop is bounded: at most one question and one repair.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "llmbt/map/semantic_map.hpp"
#include "llmbt/reasoning/language_model.hpp"
#include "llmbt/reasoning/prompts.hpp"
#include "llmbt/reasoning/text_filter.hpp"

namespace llmbt::reasoning {

/// What was said after the first answer: the writer's answer, then the user's turn.
struct Turn {
  enum class Kind { Repair, UserAnswer };
  std::string answer;  ///< the writer's answer this turn follows
  Kind kind;
  std::string text;  ///< the problem with the steps, or the user's answer to the question
};

struct Conversation {
  std::string request;
  std::vector<Turn> turns;
};

/// What a writer is asked to answer in: text (numbered steps or "QUESTION: ..."), or the JSON
/// object of json_answer.hpp (--llm-format json).
enum class AnswerFormat { Text, Json };

struct Answer {
  std::string text;  ///< as the writer gave it
  AnswerFormat format = AnswerFormat::Text;
  std::optional<std::string> note;  ///< how it was got when not as asked (a refused format)
};

/// Writes the answer to a conversation: numbered steps, or a line "QUESTION: ...".
class StepWriter {
 public:
  virtual ~StepWriter() = default;
  virtual Answer answer(const Conversation& conversation, const map::SemanticMap& map) = 0;
  virtual std::string describe() const = 0;
};

/// A language model with the prompts of data/prompts/. In json format the system prompt ends
/// with prompts.json_answer and the chat asks for the JSON object under its schema.
class ModelStepWriter : public StepWriter {
 public:
  ModelStepWriter(LanguageModel& model, Prompts prompts, AnswerFormat format = AnswerFormat::Text)
      : model_(model), prompts_(std::move(prompts)), format_(format) {}
  Answer answer(const Conversation& conversation, const map::SemanticMap& map) override;
  std::string describe() const override { return model_.describe(); }
  /// The chat sent for a conversation (the record/replay key is made from it).
  Chat chat(const Conversation& conversation, const map::SemanticMap& map) const;

 private:
  LanguageModel& model_;
  Prompts prompts_;
  AnswerFormat format_;
};

struct ReasonHooks {
  /// The first problem of the steps (one per line, numbered), or nothing when they are fine.
  std::function<std::optional<std::string>(const std::string& steps)> check;
  /// The user's answer to a question, or nothing when no one can be asked (--no-ask).
  std::function<std::optional<std::string>(const std::string& question)> ask;
};

struct Reasoning {
  std::vector<std::string> steps;    ///< filtered and checked; empty on failure
  std::vector<std::string> answers;  ///< every answer of the writer, in order
  /// "asked: ...", "re-asked: ...", a refused format, a JSON answer read as text: for the record
  std::vector<std::string> notes;
  std::optional<std::string> failure;  ///< why there are no steps
};

/// ModelError from the writer passes through. A JSON answer that is not the object asked for is
/// read as text (a note says so).
Reasoning reason(StepWriter& writer, const TextFilter& filter, const std::string& request,
                 const map::SemanticMap& map, const ReasonHooks& hooks);

}  // namespace llmbt::reasoning
