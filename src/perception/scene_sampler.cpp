#include "llmbt/perception/scene_sampler.hpp"

#include <algorithm>
#include <random>

#include "../common/config_reader.hpp"
#include "../common/yaml_file.hpp"

namespace llmbt::perception {

Sampling load_sampling(const std::string& path) {
  return llmbt::detail::yaml_errors_as_input(path, [&]() -> Sampling {
    const YAML::Node root = llmbt::detail::read_yaml_file(path);
    const llmbt::detail::ConfigReader r(path);
    Sampling s;
    for (const auto& entry : r.mapping(root, "the sampling")) {
      const std::string key = r.key(entry.first);
      const YAML::Node& v = entry.second;
      if (key == "objects") {
        if (!v.IsSequence() || v.size() != 2) r.fail(v, "objects: expected [fewest, most]");
        s.objects = {r.positive_int(v[0], key), r.positive_int(v[1], key)};
        if (s.objects[0] > s.objects[1]) r.fail(v, "objects: the fewest is above the most");
      } else if (key == "kinds") {
        s.kinds.clear();
        for (const auto& k : r.mapping(v, key))
          s.kinds.push_back({r.key(k.first), r.text(k.second, "the name of " + r.key(k.first))});
        if (s.kinds.empty()) r.fail(v, "kinds: expected at least one shape");
      } else if (key == "colors") {
        s.colors.clear();
        if (!v.IsSequence() || v.size() == 0) r.fail(v, "colors: expected a list of names");
        for (const auto& c : v) s.colors.push_back(r.text(c, "color"));
      } else if (key == "size") {
        const std::vector<double> range = r.lengths(v, key, 2);
        s.size = {range[0], range[1]};
        if (s.size[0] > s.size[1]) r.fail(v, "size: the low end is above the high end");
      } else if (key == "category") {
        s.category = r.text(v, key);
      } else {
        r.fail(entry.first, "unknown sampling setting '" + key + "'");
      }
    }
    return s;
  });
}

map::SemanticMap sample_scene(const map::SemanticMap& places, const Sampling& s,
                              std::uint64_t seed) {
  map::SemanticMap m = places;
  m.objects.clear();
  std::vector<const map::Location*> slots;
  for (const map::Location& l : m.locations)
    if (l.kind == map::LocationKind::Slot && l.size) slots.push_back(&l);
  std::mt19937_64 rng(seed);
  const int count = std::uniform_int_distribution<int>(s.objects[0], s.objects[1])(rng);
  if (static_cast<std::size_t>(count) > slots.size())
    throw InputError("sampling", 0,
                     "the places have " + std::to_string(slots.size()) + " slots for " +
                         std::to_string(count) + " objects");
  std::shuffle(slots.begin(), slots.end(), rng);
  std::uniform_real_distribution<double> size(s.size[0], s.size[1]);
  for (int i = 0; i < count; ++i) {
    const map::Location& slot = *slots[static_cast<std::size_t>(i)];
    const Sampling::Kind& kind = s.kinds[rng() % s.kinds.size()];
    map::Object o;
    o.id = "object_" + std::to_string(i + 1);
    o.name = kind.name;
    o.shape = kind.shape;
    o.color = s.colors[rng() % s.colors.size()];
    o.category = s.category;
    const double width = size(rng);
    // a cube and a sphere are as tall as they are wide
    const double height = kind.shape == "cylinder" ? size(rng) : width;
    o.size = map::Vec3{width, width, height};
    o.position = {slot.position.x, slot.position.y, map::support_height(slot) + height / 2};
    o.on = slot.id;
    m.objects.push_back(std::move(o));
  }
  return m;
}

}  // namespace llmbt::perception
