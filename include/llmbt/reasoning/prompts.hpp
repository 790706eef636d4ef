#pragma once
// The prompts of the Reasoning module, read from data/prompts/ (never strings in code):
//
//   system.md      what the model is and how it must answer (numbered steps, or "QUESTION:")
//   json.md        added to it with --llm-format json: answer with the JSON object instead
//   map.yaml       how the semantic map is shown to it: one line per place and object
//   examples.yaml  few-shot user/assistant turns put before the real request
//   turns.yaml     the user's turns: the request with the map, a repair after bad steps, the
//                  user's answer to a question
//
//   Prompts prompts = load_prompts(data + "/prompts");
//   prompts.user_places = load_user_places(data + "/scenes/users.yaml");
//   Chat chat = prompts.first_chat(map, "put the red block on layer 2");

#include <map>
#include <string>
#include <vector>

#include "llmbt/map/semantic_map.hpp"
#include "llmbt/reasoning/language_model.hpp"

namespace llmbt::reasoning {

/// Where the user is, by scene: scene name -> location id (data/scenes/users.yaml).
using UserPlaces = std::map<std::string, std::string>;

/// InputError (file:line) for a file that is not a mapping of texts.
UserPlaces load_user_places(const std::string& path);

struct Prompts {
  std::string system;
  std::string json_answer;  ///< json.md
  std::vector<Message> examples;
  std::map<std::string, std::string> map_text;  ///< the keys of map.yaml (location_open flattened)
  std::string request, repair, answer;          ///< turns.yaml
  UserPlaces user_places;  ///< told with the map of their scene; none by default

  /// The semantic map as the model reads it.
  std::string render_map(const map::SemanticMap& map) const;
  /// System prompt, examples, then the map and the request.
  Chat first_chat(const map::SemanticMap& map, const std::string& request) const;
};

/// InputError (file:line) for a missing file, a missing key or a placeholder no template knows.
Prompts load_prompts(const std::string& dir);

/// "{name} on {on}" with {{"name","milk"},{"on","bar"}} -> "milk on bar". A placeholder without a
/// value is left as written.
std::string fill(const std::string& text, const std::map<std::string, std::string>& values);

}  // namespace llmbt::reasoning
