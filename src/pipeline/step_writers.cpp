#include "llmbt/pipeline/step_writers.hpp"

#include <algorithm>
#include <cstdlib>

#include "llmbt/error.hpp"
#include "llmbt/reasoning/offline_writer.hpp"
#include "llmbt/reasoning/openai_client.hpp"
#include "llmbt/reasoning/record_replay.hpp"

namespace llmbt::pipeline {
using namespace reasoning;

namespace {

bool is_offline(const WriterSettings& settings) {
  const char* url = std::getenv("LLMBT_LLM_URL");  // set but empty: as good as unset
  return settings.replay.empty() &&
         (settings.llm == "offline" || (settings.llm == "auto" && (!url || !*url)));
}

// The model the settings name: a replay file or a server, recorded when asked. The last of
// `models` is the one to talk to.
void add_models(const WriterSettings& settings,
                std::vector<std::unique_ptr<LanguageModel>>& models) {
  if (!settings.replay.empty()) {
    models.push_back(std::make_unique<ReplayModel>(settings.replay));
  } else {
    ClientSettings client = settings_from_environment();
    client.timeout_seconds = settings.timeout_seconds;
    client.deadline_seconds = std::max(client.deadline_seconds, 3 * settings.timeout_seconds);
    models.push_back(std::make_unique<OpenAIClient>(std::move(client)));
  }
  if (!settings.record.empty())
    models.push_back(std::make_unique<RecordingModel>(*models.back(), settings.record));
}

}  // namespace

OwnedStepWriter make_step_writer(const Resources& resources, map::RobotKind kind,
                                 const WriterSettings& settings, const parser::Parser& parser) {
  std::vector<std::unique_ptr<LanguageModel>> models;
  if (is_offline(settings)) {
    if (!settings.record.empty())
      throw InputError("--record", 0, "the offline step writer uses no language model to record");
    if (settings.json_format)
      throw InputError("--llm-format", 0, "the offline step writer answers in text only");
    return {std::move(models), std::make_unique<OfflineStepWriter>(
                                   resources.defaults(kind).offline_writer,
                                   parser.keywords().grounding_words(), resources.user_places())};
  }
  add_models(settings, models);
  LanguageModel& model = *models.back();
  return {std::move(models), std::make_unique<ModelStepWriter>(
                                 model, resources.prompts(kind),
                                 settings.json_format ? AnswerFormat::Json : AnswerFormat::Text)};
}

}  // namespace llmbt::pipeline
