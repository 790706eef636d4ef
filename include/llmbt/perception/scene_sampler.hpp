#pragma once
// Random scenes for measuring recognition: the places of a scene with objects of random shape,
// color and size set down on random free slots. The numbers are data
// (data/perception/eval_cargo.yaml); the same places, sampling and seed give the same scene.
//
//   Sampling s = load_sampling("data/perception/eval_cargo.yaml");
//   map::SemanticMap scene = sample_scene(places, s, seed);

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "llmbt/map/semantic_map.hpp"

namespace llmbt::perception {

struct Sampling {
  struct Kind {
    std::string shape, name;  ///< "cube", "block"
  };
  std::array<int, 2> objects{6, 12};  ///< how many, inclusive
  std::vector<Kind> kinds{{"cube", "block"}, {"cylinder", "cylinder"}, {"sphere", "ball"}};
  std::vector<std::string> colors{"red", "green", "blue", "yellow"};
  std::array<double, 2> size{0.04, 0.06};  ///< width and height, metres, uniform
  std::string category = "cargo";
};

Sampling load_sampling(const std::string& path);

/// Throws InputError when the places have fewer free slots than objects to set down.
map::SemanticMap sample_scene(const map::SemanticMap& places, const Sampling& s,
                              std::uint64_t seed);

}  // namespace llmbt::perception
