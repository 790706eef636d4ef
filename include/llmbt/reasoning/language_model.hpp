#pragma once
// A chat language model: messages in, the assistant's reply out. Implemented by the
// OpenAI-compatible HTTP client (openai_client.hpp) and by record/replay (record_replay.hpp).

#include <stdexcept>
#include <string>
#include <vector>

namespace llmbt::reasoning {

struct Message {
  std::string role;  // "system", "user" or "assistant"
  std::string content;
};

struct Chat {
  std::string model;  // what the server calls the model; "" for the client's own
  std::vector<Message> messages;
  double temperature = 0;  // 0: the most reproducible answer a server gives
};

// The model could not answer: unreachable, refused, timed out, or replied with something that
// is no chat completion. what() is one line for a person, and never holds an API key.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class LanguageModel {
 public:
  virtual ~LanguageModel() = default;
  // The assistant's reply to the chat; ModelError when there is none.
  virtual std::string reply(const Chat& chat) = 0;
  // "openai-compatible at http://127.0.0.1:8080/v1 (llama3)", for the run's report.
  virtual std::string describe() const = 0;
};

}  // namespace llmbt::reasoning
