#pragma once
// Private to the physics module: the MJCF of a scene (scene_model.cpp). A map's furniture and
// containers become static geoms, its objects free bodies, and the robot files of
// PhysicsConfig are spliced in at the robot's base. The rules are in src/physics/README.md.

#include <string>
#include <vector>

#include "base_route.hpp"
#include "llmbt/map/semantic_map.hpp"
#include "llmbt/physics/mujoco_world.hpp"

namespace llmbt::physics::detail {

// A container's door: a panel on its front face turning about a vertical hinge.
struct Door {
  std::string container;  // the location id; the hinge joint and the panel's body are "door:" + it
  double open_sign = 1;   // the hinge turns this way (+1 or -1) to open outwards
  map::Vec3 handle;       // where the gripper presses to open it, on the outside of the panel
  map::Vec3 outward;      // the front face's normal, away from the container
};

// The open front of furniture with places inside it (a shelf, a fridge): the gripper reaches
// in through it, and the base stands before it.
struct Opening {
  std::string furniture;
  Footprint box;                          // the furniture's
  map::Vec3 outward;                      // the front face's normal, away from it
  bool holds(const map::Vec3& p) const {  // its floor level counts as inside
    return box.over(p) && p.z >= box.z_lo && p.z < box.z_hi;
  }
};

// The geom group of the robot's parts (furniture is in group 1, objects in 0).
constexpr int kRobotGroup = 2;

struct SceneModel {
  std::string xml;
  std::vector<Door> doors;
  std::vector<Opening> openings;
  std::vector<std::string> pool;  // bodies kept aside for obstacles: "obstacle_pool:0", ...
};

// The map must have every size (map::complete_extents). Object bodies and their geoms are named
// by the object ids; each object and pool body has an inactive weld "grasp:" + body to the
// gripper. Throws InputError for robot files that are not MJCF with the parts llmbt reads.
SceneModel build_scene(const map::SemanticMap& m, const PhysicsConfig& c);

// Where a pool body waits until an obstacle needs it: far below the scene, one apart.
map::Vec3 parking_place(std::size_t k);

}  // namespace llmbt::physics::detail
