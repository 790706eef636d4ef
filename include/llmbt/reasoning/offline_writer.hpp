#pragma once
// The offline step writer: no language model. It writes the steps of direct requests against
// the map, so the pipeline runs on a machine with no model and no network:
//
//   "put the red block and the blue block on layer 2"
//       -> "1. Pick up the red block.\n2. Place it on layer 2.\n3. Pick up the blue block.\n..."
//   "bring me the milk, please"            -> ... "Place it on the top of the desk."
//   "I'm at the table, bring me the milk"  -> ... "Place it on the table."
//   "open the fridge and bring me the milk", "grab the green block and put it on layer 2"
//
// Politeness is dropped wherever it stands, unless it is part of a name the map has ("the toy
// robot"). Anything else ("I am hungry"), a name the map lacks or one that fits several things,
// two objects for one slot, gets a "QUESTION: ..." answer, as a model would give; the user's
// answer to it is read as the request (an answer that only says where the user is completes
// the request before it). It reasons about nothing: a problem stated after its steps cannot
// make it write better ones. Its words, step templates and questions are
// data/reasoning/offline.yaml; where the user is by default, data/scenes/users.yaml. What it
// reads and writes, with examples: src/reasoning/README.md.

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
