#pragma once
// The offline step writer: no language model. It writes the steps of a direct request
// against the map, so the pipeline runs on a machine with no model and no network:
//
//   "put the red block on layer 2"  -> "1. Pick up the red block.\n2. Place it on layer 2.\n"
//   "bring me the milk"             -> ... "Place it on top of the desk." (the scene's user place)
//   "open the fridge", "go to the kitchen"
//
// Anything else ("I am hungry"), a name the map lacks or one that fits several things gets a
// "QUESTION: ..." answer, as a model would give; the user's answer to it is read as the request.
// It reasons about nothing: a problem stated after its steps cannot make it write better ones.
// Its words, step templates and questions are data/reasoning/offline.yaml; where the user is,
// data/scenes/users.yaml.

#include <memory>
#include <string>

#include "llmbt/map/grounding.hpp"
#include "llmbt/reasoning/prompts.hpp"
#include "llmbt/reasoning/reasoner.hpp"

namespace llmbt::reasoning {

struct OfflineWords;

class OfflineStepWriter : public StepWriter {
 public:
  OfflineStepWriter(const std::string& words_path, map::GroundingWords grounding,
                    UserPlaces user_places);
  ~OfflineStepWriter() override;
  Answer answer(const Conversation& conversation, const map::SemanticMap& map) override {
    return {write(conversation, map), AnswerFormat::Text, std::nullopt};
  }
  std::string describe() const override {
    return "offline step writer (no language model: direct requests only)";
  }

 private:
  std::string write(const Conversation& conversation, const map::SemanticMap& map) const;
  std::unique_ptr<OfflineWords> words_;
  map::GroundingWords grounding_;
  UserPlaces user_places_;
};

}  // namespace llmbt::reasoning
