#pragma once
// Who writes a request's steps: the offline step writer (no model, direct requests only) or a
// language model behind the prompts, asked through an OpenAI-compatible server or answered from a
// recorded file, and recorded when asked.

#include <memory>
#include <string>
#include <vector>

#include "llmbt/pipeline/resources.hpp"
#include "llmbt/reasoning/language_model.hpp"
#include "llmbt/reasoning/reasoner.hpp"

namespace llmbt::pipeline {

struct WriterSettings {
  /// "offline", "openai", or "auto" (openai when LLMBT_LLM_URL is set).
  std::string llm = "auto";
  std::string record;        ///< append every exchange with the model to this file
  std::string replay;        ///< answer from a recorded file instead of a server
  bool json_format = false;  ///< ask for a JSON object under a schema instead of numbered steps
  double timeout_seconds = 60;
};

/// A step writer with the models it talks through.
class OwnedStepWriter {
 public:
  OwnedStepWriter(std::vector<std::unique_ptr<reasoning::LanguageModel>> models,
                  std::unique_ptr<reasoning::StepWriter> writer)
      : models_(std::move(models)), writer_(std::move(writer)) {}
  reasoning::StepWriter& operator*() const { return *writer_; }
  reasoning::StepWriter* operator->() const { return writer_.get(); }

 private:
  std::vector<std::unique_ptr<reasoning::LanguageModel>> models_;
  std::unique_ptr<reasoning::StepWriter> writer_;
};

/// The writer `settings` ask for, with the files of `kind`. InputError (naming --record or
/// --llm-format) for what the offline writer cannot do.
OwnedStepWriter make_step_writer(const Resources& resources, map::RobotKind kind,
                                 const WriterSettings& settings, const parser::Parser& parser);

}  // namespace llmbt::pipeline
