#pragma once
// A chat language model: messages in, the assistant's reply out. Implemented by the
// OpenAI-compatible HTTP client (openai_client.hpp) and by record/replay (record_replay.hpp).

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace llmbt::reasoning {

struct Message {
  std::string role;  ///< "system", "user" or "assistant"
  std::string content;
};

/// An answer asked for as a JSON object under a schema (--llm-format json): sent as OpenAI's
/// `response_format` {"type": "json_schema", ...} to the servers that take it.
struct JsonFormat {
  std::string name;    ///< "descriptive_steps": the schema's name for the server
  std::string schema;  ///< the JSON schema, as JSON text
};

struct Chat {
  std::string model;  ///< what the server calls the model; "" for the client's own
  std::vector<Message> messages;
  double temperature = 0;          ///< 0: the most reproducible answer a server gives
  std::optional<JsonFormat> json;  ///< none: a text answer
};

struct Reply {
  std::string content;
  /// How the reply was got when not as asked, for the run's record: "the server refused
  /// response_format (400: ...): asked again without it".
  std::optional<std::string> note;
};

/// The model could not answer: unreachable, refused, timed out, or replied with something that
/// is no chat completion. what() is one line for a person, and never holds an API key.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class LanguageModel {
 public:
  virtual ~LanguageModel() = default;
  /// The assistant's reply to the chat; ModelError when there is none.
  virtual Reply reply(const Chat& chat) = 0;
  /// "openai-compatible at http://127.0.0.1:8080/v1 (llama3)", for the run's report.
  virtual std::string describe() const = 0;
};

}  // namespace llmbt::reasoning
