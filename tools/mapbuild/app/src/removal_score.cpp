// Removal scoring against labels.
#include "duloc/mapbuild/removal_score.hpp"

#include <stdexcept>

namespace duloc::mapbuild {

void RemovalScore::add(const std::vector<std::uint32_t>& object_ids,
                       const std::vector<std::uint32_t>& source_index,
                       const std::vector<std::uint8_t>& removed) {
  if (source_index.size() != removed.size()) {
    throw std::invalid_argument("RemovalScore::add: source_index and removed differ in size");
  }
  if (object_ids.empty()) return;
  // Consecutive points mostly hit the same object: look each id up once per run.
  std::uint32_t last_id = 0;
  bool last_moving = false;
  KindCounts* last_counts = nullptr;
  for (std::size_t i = 0; i < removed.size(); ++i) {
    if (source_index[i] >= object_ids.size()) {
      throw std::out_of_range("RemovalScore::add: source index beyond the labels");
    }
    const std::uint32_t id = object_ids[source_index[i]];
    if (last_counts == nullptr || id != last_id) {
      last_id = id;
      last_moving = labels_.isMoving(id);
      last_counts = &by_id_[id];
    }
    const bool was_removed = removed[i] != 0;
    ++last_counts->points;
    if (was_removed) ++last_counts->removed;
    if (last_moving && was_removed) ++true_positive_;
    if (!last_moving && was_removed) ++false_positive_;
    if (last_moving && !was_removed) ++false_negative_;
    ++scored_;
  }
}

double RemovalScore::precision() const {
  const std::size_t removed = true_positive_ + false_positive_;
  return removed == 0 ? 1.0 : static_cast<double>(true_positive_) / static_cast<double>(removed);
}

double RemovalScore::recall() const {
  const std::size_t dynamic = true_positive_ + false_negative_;
  return dynamic == 0 ? 1.0 : static_cast<double>(true_positive_) / static_cast<double>(dynamic);
}

std::map<std::string, KindCounts> RemovalScore::byKind() const {
  std::map<std::string, KindCounts> kinds;
  for (const auto& [id, counts] : by_id_) {
    const std::string key = (labels_.isMoving(id) ? "moving " : "static ") + labels_.kindOf(id);
    KindCounts& total = kinds[key];
    total.points += counts.points;
    total.removed += counts.removed;
  }
  return kinds;
}

nlohmann::json RemovalScore::toJson() const {
  nlohmann::json kinds = nlohmann::json::object();
  for (const auto& [kind, counts] : byKind()) {
    kinds[kind] = {{"points", counts.points}, {"removed", counts.removed}};
  }
  return {
      {"definition",
       "over every motion-compensated point of every sweep, before interval sampling and the voxel "
       "filter; dynamic = object id listed in world.json fleet, traffic or "
       "working_cranes_and_loads"},
      {"scored_points", scored_},
      {"dynamic_points", dynamicPoints()},
      {"removed_points", true_positive_ + false_positive_},
      {"true_positives", true_positive_},
      {"false_positives", false_positive_},
      {"false_negatives", false_negative_},
      {"precision", precision()},
      {"recall", recall()},
      {"by_kind", kinds}};
}

}  // namespace duloc::mapbuild
