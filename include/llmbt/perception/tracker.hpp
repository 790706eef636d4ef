#pragma once
// Keeps a belief (a semantic map) across camera frames, so that object ids stay the same while
// objects move, and the tree's `Pick(object_3)` still means the thing it meant.
//
// update() matches each believed object to the nearest detection of the same color and shape
// class within a gate (greedily, closest pairs first; an object whose place is unknown, because
// the hand let it go, matches at any distance). A match moves the object to where it was seen
// and keeps its id, name and category. A detection left over is a new object (a fresh id). A
// believed object left over stays where it was believed when the camera could not have seen it
// (out of view, or something nearer stands in the line of sight), and is dropped when the
// camera saw past the place it should be.
//
// Re-identification: a dropped object is kept aside as missing. A detection no believed object
// matched is first compared with the missing ones: the one that fits it (same color, shape
// class, height and shorter side within 30% or 1 cm and the longer side no longer, and name when
// both have one) comes back under its id, wherever it is now. When two or more fit it equally (two
// milk cartons, one gone), none is taken to be it: it gets a fresh id, the candidates stay missing,
// and the update says so
// (`report().ambiguous`), so nothing is asked and the trace shows the choice not made.
//
// A detection matched to an id the tracker gave out, that fits one missing object of the scene's
// (or of an older id), is that one: the fresh id came from a look that saw it in part.
//
// A named detection no one matched, when the one believed object of that name that fits it
// stands out of view (its place not seen), is that object moved there, not a second one.
//
// Held objects are not seen (the camera leaves the hand out): the gripper says which object is
// held (set_held), and where the hand is.

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "llmbt/map/semantic_map.hpp"
#include "llmbt/perception/catalog.hpp"
#include "llmbt/perception/point_cloud.hpp"
#include "llmbt/perception/recognizer.hpp"

namespace llmbt::perception {

/// What one update changed in whom the belief holds, for the run's trace.
struct TrackerReport {
  std::vector<std::string> missing;      ///< dropped from the belief in this update
  std::vector<std::string> found_again;  ///< missing ones seen again, under their ids
  struct Ambiguity {
    std::string id;                       ///< the fresh id the detection was given
    std::vector<std::string> candidates;  ///< the missing objects that fit it equally
  };
  std::vector<Ambiguity> ambiguous;
};

class Tracker {
 public:
  /// `prior`: what the robot believes before the first frame (a scene file, or a former map).
  Tracker(map::SemanticMap prior, Catalog catalog, double gate = 0.3);

  /// Folds one look into the belief: the frames of the views taken at one moment, as one (an
  /// object seen in any of them is seen; a place seen through in any is seen empty), so the
  /// order of the views does not decide which object keeps its id.
  void update(const std::vector<Recognition>& frames, const std::vector<PointCloud>& clouds);
  /// One frame.
  void update(const Recognition& seen, const PointCloud& cloud);
  /// The gripper holds `id` (a believed object) at `position`, or nothing (nullopt). An object
  /// the hand lets go is at an unknown place until a frame shows it.
  void set_held(const std::optional<std::string>& id, const map::Vec3& position = {});
  /// The arm set `id` down at `position` on `on` within one skill (picked and set down, the
  /// gripper never felt in between): the arm knows where it let go.
  void set_down(const std::string& id, const map::Vec3& position,
                const std::optional<std::string>& on);

  /// The arm is taking up or setting down these believed objects (a skill on them runs): until
  /// it ends they stay as believed, seen elsewhere (in the fingers, on the way) or not at all.
  void set_handling(std::set<std::string> ids) { handling_ = std::move(ids); }

  /// The robot (its base: odometry) and the locations (doors: their sensors) as the world
  /// reports them; the camera tells only where the objects are.
  void set_places(const map::SemanticMap& world);

  const map::SemanticMap& belief() const { return belief_; }
  /// Believed objects dropped and not seen since (at their last known place), oldest first;
  /// the belief's `missing`.
  const std::vector<map::Object>& missing() const { return belief_.missing; }
  /// The latest update's changes.
  const TrackerReport& report() const { return report_; }

 private:
  struct Matches {
    std::vector<std::optional<std::size_t>> of;  ///< detection -> the believed object it is
    std::vector<bool> used;                      ///< believed object -> matched
    std::vector<bool> through;                   ///< believed, unmatched, its place seen empty
  };
  Matches match(const Recognition& seen, const std::vector<PointCloud>& clouds) const;
  std::vector<map::Object>::iterator missing_one(const Detection& d, bool older_only);
  std::optional<map::Object> taken_back(const map::Object& made, const Detection& d,
                                        const std::vector<Detection>& seen);
  bool seen_through(const map::Object& o, const PointCloud& cloud) const;
  bool seen_through(const map::Object& o, const std::vector<PointCloud>& clouds) const;
  bool fits(const map::Object& o, const Detection& d) const;
  std::optional<std::size_t> moved_out_of_view(const std::vector<Detection>& seen, std::size_t s,
                                               const std::vector<bool>& seen_used,
                                               const std::vector<bool>& unseen) const;
  map::Object identified(const Detection& d, const std::vector<const Detection*>& fresh,
                         const map::SemanticMap& next);
  void set_missing(const map::Object& o);

  map::SemanticMap belief_;
  Catalog catalog_;
  double gate_;
  std::set<std::string> lost_;  ///< released by the hand, not seen since
  std::set<std::string> made_;  ///< the fresh ids given out (one a detection no one was)
  std::set<std::string> handling_;
  TrackerReport report_;
};

}  // namespace llmbt::perception
