#pragma once
// Scores recognition against ground truth: each true object is matched to the nearest unmatched
// detection within a gate (greedily, closest pairs first); a detection left over is a false
// object. Summed over frames by `llmbt eval-recognition`.

#include <vector>

#include "llmbt/map/semantic_map.hpp"
#include "llmbt/perception/catalog.hpp"
#include "llmbt/perception/recognizer.hpp"

namespace llmbt::perception {

struct RecognitionScore {
  int frames = 0;
  int objects = 0;  ///< true objects (not held)
  int found = 0, right_color = 0, right_shape = 0, right_support = 0, right_name = 0;
  int found_color_and_shape = 0;  ///< found with the right color and the right shape class
  int false_objects = 0;
  std::vector<double> centre_errors;  ///< metres, one per found object
  std::vector<StageTimes> times;      ///< one per frame
  std::vector<std::string> misses;    ///< "frame 3: object_2 (red cube on position_12): not found"
};

/// Adds one frame. `gate` is the largest centre distance of a match, metres.
void score_frame(const map::SemanticMap& truth, const Recognition& seen, const Catalog& catalog,
                 RecognitionScore& into, double gate = 0.03);

}  // namespace llmbt::perception
