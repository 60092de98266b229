// Precision and recall of dynamic-point removal against the simulator's labels, over the
// accumulated points (every motion-compensated point of every sweep, before interval sampling
// and the voxel filter), with a breakdown by object kind.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "duloc/mapbuild/world_labels.hpp"

namespace duloc::mapbuild {

struct KindCounts {
  std::size_t points = 0;
  std::size_t removed = 0;
};

class RemovalScore {
 public:
  explicit RemovalScore(const WorldLabels& labels) : labels_(labels) {}

  /// One deskewed sweep: `object_ids` of the input sweep, `source_index` of each deskewed point
  /// into it, `removed` per deskewed point (1 = removed as dynamic).
  void add(const std::vector<std::uint32_t>& object_ids,
           const std::vector<std::uint32_t>& source_index,
           const std::vector<std::uint8_t>& removed);

  std::size_t truePositives() const { return true_positive_; }
  std::size_t falsePositives() const { return false_positive_; }
  std::size_t falseNegatives() const { return false_negative_; }
  std::size_t scoredPoints() const { return scored_; }
  std::size_t dynamicPoints() const { return true_positive_ + false_negative_; }
  /// Share of removed points that were dynamic; 1 when nothing was removed.
  double precision() const;
  /// Share of dynamic points that were removed; 1 when there were none.
  double recall() const;
  std::map<std::string, KindCounts> byKind() const;

  nlohmann::json toJson() const;

 private:
  const WorldLabels& labels_;
  std::size_t scored_ = 0;
  std::size_t true_positive_ = 0;
  std::size_t false_positive_ = 0;
  std::size_t false_negative_ = 0;
  std::unordered_map<std::uint32_t, KindCounts> by_id_;
};

}  // namespace duloc::mapbuild
