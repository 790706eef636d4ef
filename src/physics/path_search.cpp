#include "path_search.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace llmbt::physics::detail {

namespace {

double widest(const Joints& a, const Joints& b) {
  double w = 0;
  for (std::size_t j = 0; j < a.size(); ++j) w = std::max(w, std::abs(b[j] - a[j]));
  return w;
}

Joints toward(const Joints& a, const Joints& b, double k) {
  Joints q{};
  for (std::size_t j = 0; j < q.size(); ++j) q[j] = a[j] + k * (b[j] - a[j]);
  return q;
}

struct Tree {
  std::vector<Joints> poses;
  std::vector<int> parent;

  int nearest(const Joints& q) const {
    int best = 0;
    double best_d = widest(poses[0], q);
    for (std::size_t i = 1; i < poses.size(); ++i)
      if (double d = widest(poses[i], q); d < best_d) best = static_cast<int>(i), best_d = d;
    return best;
  }
  int add(const Joints& q, int from) {
    poses.push_back(q);
    parent.push_back(from);
    return static_cast<int>(poses.size()) - 1;
  }
  std::vector<Joints> to_root(int i) const {
    std::vector<Joints> out;
    for (; i >= 0; i = parent[static_cast<std::size_t>(i)])
      out.push_back(poses[static_cast<std::size_t>(i)]);
    return out;
  }
};

enum class Grow { Trapped, Advanced, Reached };

// One step of the tree from its nearest pose towards q.
Grow extend(Tree& t, const Joints& q, const std::function<bool(const Joints&)>& clear,
            const SearchLimits& l, int& added) {
  const int near = t.nearest(q);
  const Joints& from = t.poses[static_cast<std::size_t>(near)];
  const double w = widest(from, q);
  const Joints next = w <= l.step ? q : toward(from, q, l.step / w);
  if (!edge_clear(from, next, clear, l.check_step)) return Grow::Trapped;
  added = t.add(next, near);
  return w <= l.step ? Grow::Reached : Grow::Advanced;
}

// Tries to cut corners: any two points of the path with a clear edge between them.
void shorten(std::vector<Joints>& path, const std::function<bool(const Joints&)>& clear,
             std::mt19937_64& rng, double check_step) {
  for (int attempt = 0; attempt < 40 && path.size() > 2; ++attempt) {
    std::uniform_int_distribution<std::size_t> pick(0, path.size() - 1);
    std::size_t a = pick(rng), b = pick(rng);
    if (a > b) std::swap(a, b);
    if (b - a < 2 || !edge_clear(path[a], path[b], clear, check_step)) continue;
    path.erase(path.begin() + static_cast<std::ptrdiff_t>(a) + 1,
               path.begin() + static_cast<std::ptrdiff_t>(b));
  }
}

}  // namespace

bool edge_clear(const Joints& a, const Joints& b, const std::function<bool(const Joints&)>& clear,
                double check_step) {
  const int steps = std::max(1, static_cast<int>(std::ceil(widest(a, b) / check_step)));
  for (int i = 1; i <= steps; ++i)
    if (!clear(toward(a, b, static_cast<double>(i) / steps))) return false;
  return true;
}

std::optional<std::vector<Joints>> connect(const Joints& from, const Joints& to,
                                           const std::function<bool(const Joints&)>& clear,
                                           std::uint64_t seed, const SearchLimits& l) {
  if (edge_clear(from, to, clear, l.check_step)) return std::vector<Joints>{from, to};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> any(l.lo, l.hi);
  Tree a{{from}, {-1}}, b{{to}, {-1}};
  bool a_is_start = true;
  for (int sample = 0;
       sample < l.most_samples && a.poses.size() < static_cast<std::size_t>(l.most_nodes);
       ++sample) {
    Joints q{};
    for (double& v : q) v = any(rng);
    int added = -1;
    if (extend(a, q, clear, l, added) != Grow::Trapped) {
      // The other tree reaches for the new pose until it gets there or is stopped.
      const Joints target = a.poses[static_cast<std::size_t>(added)];
      int reached = -1;
      Grow g = Grow::Advanced;
      while (g == Grow::Advanced) g = extend(b, target, clear, l, reached);
      if (g == Grow::Reached) {
        std::vector<Joints> half_a = a.to_root(added), half_b = b.to_root(reached);
        std::reverse(half_a.begin(), half_a.end());
        half_a.insert(half_a.end(), half_b.begin() + 1, half_b.end());
        if (!a_is_start) std::reverse(half_a.begin(), half_a.end());
        shorten(half_a, clear, rng, l.check_step);
        return half_a;
      }
    }
    std::swap(a, b);
    a_is_start = !a_is_start;
  }
  return std::nullopt;
}

}  // namespace llmbt::physics::detail
