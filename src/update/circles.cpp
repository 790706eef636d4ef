#include "circles.hpp"

#include <cmath>
#include <functional>

namespace llmbt::update {
namespace {

void add_position(std::string& key, const map::Vec3& p) {
  for (double v : {p.x, p.y, p.z}) key += std::to_string(std::llround(v * 1000)) + ",";
}

}  // namespace

std::string world_key(const map::SemanticMap& world) {
  std::string key = world.robot.at.value_or("") + "@";
  add_position(key, world.robot.position);
  for (const map::Object& o : world.objects) {
    key += ";" + o.id + ":" + (o.holder ? "held by " + *o.holder : o.on.value_or("")) + "@";
    if (!o.holder) add_position(key, o.position);
  }
  for (const map::Location& l : world.locations)
    if (l.open) key += ";" + l.id + (*l.open ? " open" : " closed");
  return key;
}

std::optional<std::uint64_t> Circles::visit(const atl::Atom& condition,
                                            const map::SemanticMap& world,
                                            const std::vector<int>& order, std::uint64_t tick) {
  std::string key = condition.text() + "|";
  for (int goal : order) key += std::to_string(goal) + ",";
  // The world's part is kept hashed: it grows with the map, and a run keeps one per expansion.
  key += "|" + std::to_string(std::hash<std::string>{}(world_key(world)));
  std::vector<std::uint64_t>& ticks = visits_[key];
  ticks.push_back(tick);
  if (ticks.size() < static_cast<std::size_t>(kMaxVisits)) return std::nullopt;
  return ticks[ticks.size() - 2];
}

}  // namespace llmbt::update
