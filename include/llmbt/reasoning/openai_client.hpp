#pragma once
// An OpenAI-compatible chat-completions client (OpenAI, Ollama, llama.cpp server, vLLM) over
// HTTP(S) with libcurl.
//
//   ClientSettings s = settings_from_environment();   // LLMBT_LLM_URL, LLMBT_LLM_MODEL, key
//   OpenAIClient model(s);
//   std::string answer = model.reply(chat);            // POST {url}/chat/completions
//
// Faults: 429 and 5xx are retried with exponential backoff (a Retry-After in seconds wins),
// up to `attempts` tries and never past `deadline_seconds` in all; 401/403 (the key), 404 (the
// URL or model), other 4xx, a timeout, a refused connection and a reply that is no chat
// completion end in one ModelError line. The key is sent as a bearer token and never appears
// in a message.
//
// A chat with `json` (a JSON answer under a schema) is sent with OpenAI's `response_format`
// {"type": "json_schema", "json_schema": {"name", "strict": true, "schema"}}. A server that
// refuses it (400/422 naming a format or "not supported", a 5xx naming response_format) is
// asked once more without it, and the reply's `note` says so.

#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include "llmbt/reasoning/language_model.hpp"

namespace llmbt::reasoning {

struct ClientSettings {
  std::string base_url;  ///< "http://127.0.0.1:11434/v1": the part before /chat/completions
  std::string model;
  std::string key;                ///< empty: no Authorization header (local servers)
  double timeout_seconds = 60;    ///< one request
  double deadline_seconds = 300;  ///< all attempts and waits together
  int attempts = 4;               ///< tries of one chat, on 429 and 5xx
  double backoff_seconds = 1;     ///< the first wait; doubled each retry
  double max_wait_seconds = 30;   ///< longest wait between tries, Retry-After included
  /// How the client waits between tries; tests record the waits instead of sleeping.
  std::function<void(std::chrono::milliseconds)> sleep;
};

/// The answer in a chat-completion body (`choices[0].message.content`), nullopt when the body
/// is no chat completion: whatever a server sends, this never throws.
std::optional<std::string> completion_content(const std::string& body);

/// LLMBT_LLM_URL (required), LLMBT_LLM_MODEL (required), OPENAI_API_KEY or LLMBT_LLM_KEY
/// (optional). ModelError naming the missing variable.
ClientSettings settings_from_environment();

class OpenAIClient : public LanguageModel {
 public:
  explicit OpenAIClient(ClientSettings settings);
  Reply reply(const Chat& chat) override;
  std::string describe() const override;

 private:
  ClientSettings settings_;
};

}  // namespace llmbt::reasoning
