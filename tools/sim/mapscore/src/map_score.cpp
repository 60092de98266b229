// Summary statistics of map-point-to-surface distances.
#include "duloc/sim/mapscore/map_score.hpp"

#include <algorithm>
#include <stdexcept>

#include "duloc/common/statistics.hpp"

namespace duloc::sim {

nlohmann::json MapScore::toJson() const {
  return {{"points", points},
          {"mean_m", mean_m},
          {"p50_m", p50_m},
          {"p95_m", p95_m},
          {"p99_m", p99_m},
          {"within_5cm", within_5cm},
          {"within_10cm", within_10cm}};
}

MapScore scoreMap(const std::vector<Eigen::Vector3d>& p_map, const SurfaceDistance& surfaces) {
  if (p_map.empty()) throw std::invalid_argument("scoreMap: the map has no points");
  std::vector<double> distance;
  distance.reserve(p_map.size());
  for (const Eigen::Vector3d& p : p_map) distance.push_back(surfaces.distance(p));
  const auto share = [&](double limit_m) {
    const auto n =
        std::count_if(distance.begin(), distance.end(), [&](double d) { return d <= limit_m; });
    return static_cast<double>(n) / static_cast<double>(distance.size());
  };
  MapScore score;
  score.points = distance.size();
  score.mean_m = mean(distance);
  score.within_5cm = share(0.05);
  score.within_10cm = share(0.10);
  score.p50_m = percentile(distance, 0.50);
  score.p95_m = percentile(distance, 0.95);
  score.p99_m = percentile(distance, 0.99);
  return score;
}

}  // namespace duloc::sim
