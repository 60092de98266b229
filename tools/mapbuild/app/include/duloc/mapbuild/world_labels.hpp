// What the simulator's world.json says about the object ids in /ground_truth/point_labels:
// which ids moved during the recording (the truth for scoring dynamic-point removal) and what
// kind of thing each id is. Scoring only: the map builder itself never sees labels.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace duloc::mapbuild {

class WorldLabels {
 public:
  /// Reads world.json. Moving ids: every entry of "fleet", "traffic" and
  /// "working_cranes_and_loads" (objects that move while the bag records). Parked containers
  /// and idle cranes ("static": false but not listed) stay on the survey day, so they count
  /// as static. Throws std::runtime_error naming the file and field on bad input.
  static WorldLabels read(const std::string& path);

  bool isMoving(std::uint32_t object_id) const { return moving_.count(object_id) != 0; }
  /// "ground", "container_stack", "igv", ...; "none" for id 0, "unknown" for ids not listed.
  std::string kindOf(std::uint32_t object_id) const;
  std::size_t movingCount() const { return moving_.size(); }

  void addObject(std::uint32_t object_id, std::string kind, bool moving);

 private:
  std::unordered_set<std::uint32_t> moving_;
  std::unordered_map<std::uint32_t, std::string> kind_;
};

}  // namespace duloc::mapbuild
