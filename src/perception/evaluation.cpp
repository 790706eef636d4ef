#include "llmbt/perception/evaluation.hpp"

#include <algorithm>
#include <tuple>

#include "geometry.hpp"

namespace llmbt::perception {

void score_frame(const map::SemanticMap& truth, const Recognition& seen, const Catalog& catalog,
                 RecognitionScore& into, double gate) {
  const int frame = into.frames++;
  into.times.push_back(seen.times);
  std::vector<const map::Object*> objects;
  for (const map::Object& o : truth.objects)
    if (!o.holder) objects.push_back(&o);
  into.objects += static_cast<int>(objects.size());

  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;  // distance, truth, seen
  for (std::size_t t = 0; t < objects.size(); ++t)
    for (std::size_t s = 0; s < seen.objects.size(); ++s) {
      const double d = detail::distance(objects[t]->position, seen.objects[s].centre);
      if (d <= gate) pairs.emplace_back(d, t, s);
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> truth_used(objects.size()), seen_used(seen.objects.size());
  for (const auto& [d, t, s] : pairs) {
    if (truth_used[t] || seen_used[s]) continue;
    truth_used[t] = seen_used[s] = true;
    const map::Object& o = *objects[t];
    const Detection& x = seen.objects[s];
    ++into.found;
    into.centre_errors.push_back(d);
    const bool color = x.color == o.color;
    const bool shape = catalog.shape_class(o.shape) == x.shape_class;
    into.right_color += color;
    into.right_shape += shape;
    into.found_color_and_shape += color && shape;
    into.right_support += o.on && *o.on == x.support;
    into.right_name += x.name == o.name;
    if (!color || !shape)
      into.misses.push_back("frame " + std::to_string(frame) + ": " + o.id + " (" + o.color + " " +
                            o.shape + ") seen as " + x.color + " " + to_string(x.shape_class));
  }
  for (std::size_t t = 0; t < objects.size(); ++t)
    if (!truth_used[t])
      into.misses.push_back("frame " + std::to_string(frame) + ": " + objects[t]->id + " (" +
                            objects[t]->color + " " + objects[t]->shape + " on " +
                            objects[t]->on.value_or("?") + "): not found");
  for (std::size_t s = 0; s < seen.objects.size(); ++s)
    if (!seen_used[s]) {
      ++into.false_objects;
      const Detection& x = seen.objects[s];
      into.misses.push_back("frame " + std::to_string(frame) + ": false object " + x.color + " " +
                            to_string(x.shape_class) + " on " + x.support);
    }
}

}  // namespace llmbt::perception
