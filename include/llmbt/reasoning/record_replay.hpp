#pragma once
// Record and replay of language-model exchanges, so a run with a real model can be repeated
// offline, in CI, byte for byte.
//
//   RecordingModel model(client, "run.jsonl");   // every exchange appended as it happens
//   ReplayModel model("run.jsonl");              // answers from the file; ModelError on a miss
//
// The file is JSON lines, one exchange each:
//   {"key":"9f86d081884c7d65","chat":{"model":...,"messages":[...],"temperature":0},"reply":"..."}
// `key` is a hash of the chat (model, messages, temperature and, for a JSON answer, its
// "json_schema"), not of where it was sent: the server's URL and the API key are never written.
// A reply's `note` (a refused response_format) is kept as "note" and replayed with it.

#include <map>
#include <string>

#include "llmbt/reasoning/language_model.hpp"

namespace llmbt::reasoning {

/// 16 hex digits naming the chat: the same chat always gives the same key.
std::string chat_key(const Chat& chat);

class RecordingModel : public LanguageModel {
 public:
  /// Appends to `path` (created if missing); ModelError when it cannot be written.
  RecordingModel(LanguageModel& inner, std::string path);
  Reply reply(const Chat& chat) override;
  std::string describe() const override;

 private:
  LanguageModel& inner_;
  std::string path_;
};

class ReplayModel : public LanguageModel {
 public:
  /// InputError (file:line) for a missing file or a line that is no exchange.
  explicit ReplayModel(const std::string& path);
  Reply reply(const Chat& chat) override;
  std::string describe() const override;

 private:
  std::string path_;
  std::map<std::string, Reply> replies_;  ///< key -> reply; a later record wins
};

}  // namespace llmbt::reasoning
