// Corner designs per node triple and sharpness level (memoised: a grid has few distinct turns),
// and a depth-limited search that avoids turns leading where no corner fits.
#include "turn_options.hpp"

#include <algorithm>
#include <cmath>

namespace duloc::sim {
namespace {

constexpr int kLookahead = 3;           // nodes searched beyond the candidate
constexpr double kSharpnessStep = 1.5;  // ratio between successive sharpness levels
constexpr double kUTurnAngle = M_PI - 1e-3;

}  // namespace

TurnOptions::TurnOptions(const LaneGraph& graph, const MotionLimits& limits,
                         const RouteParams& params)
    : graph_(graph), limits_(limits), max_offset_(0.5 * graph.lane_width - params.lane_margin) {
  for (double c = limits.curvature_rate; c < limits.max_curvature_rate; c *= kSharpnessStep) {
    sharpness_levels_.push_back(c);
  }
  sharpness_levels_.push_back(limits.max_curvature_rate);
  neighbours_.resize(graph.nodes.size());
  for (const auto& [a, b] : graph.edges) {
    neighbours_[static_cast<std::size_t>(a)].push_back(b);
    neighbours_[static_cast<std::size_t>(b)].push_back(a);
  }
}

double TurnOptions::edgeLength(int a, int b) const {
  return (graph_.nodes[static_cast<std::size_t>(b)] - graph_.nodes[static_cast<std::size_t>(a)])
      .norm();
}

double TurnOptions::heading(int a, int b) const {
  const Eigen::Vector2d d =
      graph_.nodes[static_cast<std::size_t>(b)] - graph_.nodes[static_cast<std::size_t>(a)];
  return std::atan2(d.y(), d.x());
}

const CornerShape& TurnOptions::design(int from, int at, int next, std::size_t level) {
  const auto key = std::make_tuple(from, at, next, level);
  auto found = designs_.find(key);
  if (found == designs_.end()) {
    const double turn = std::remainder(heading(at, next) - heading(from, at), 2.0 * M_PI);
    found =
        designs_.emplace(key, designCorner(turn, limits_.min_turn_radius, sharpness_levels_[level]))
            .first;
  }
  return found->second;
}

bool TurnOptions::inLane(const CornerShape& corner) const {
  return corner.lane_offset <= max_offset_;
}

bool TurnOptions::viable(int from, int at, double used, int depth) {
  if (depth == 0) return true;
  for (int next : neighbours_[static_cast<std::size_t>(at)]) {
    if (next == from) continue;
    const double turn = std::remainder(heading(at, next) - heading(from, at), 2.0 * M_PI);
    if (std::abs(turn) > kUTurnAngle) continue;
    for (std::size_t level = 0; level < sharpness_levels_.size(); ++level) {
      const CornerShape& corner = design(from, at, next, level);
      const bool fits = used + corner.tangent_length <= edgeLength(from, at) &&
                        corner.tangent_length <= edgeLength(at, next);
      if (fits && inLane(corner) && viable(at, next, corner.tangent_length, depth - 1)) return true;
    }
  }
  return false;
}

std::vector<TurnOption> TurnOptions::at(int from, int at, double used) {
  std::vector<TurnOption> options;
  for (int next : neighbours_[static_cast<std::size_t>(at)]) {
    if (next == from) continue;
    const double turn = std::remainder(heading(at, next) - heading(from, at), 2.0 * M_PI);
    if (std::abs(turn) > kUTurnAngle) continue;
    TurnOption option;
    option.next = next;
    option.corner =
        design(from, at, next, sharpness_levels_.size() - 1);  // sharpest: reported if nothing fits
    for (std::size_t level = 0; level < sharpness_levels_.size() && !option.viable; ++level) {
      const CornerShape& corner = design(from, at, next, level);
      const bool fits = used + corner.tangent_length <= edgeLength(from, at) &&
                        corner.tangent_length <= edgeLength(at, next);
      if (!fits) continue;
      if (!option.fits) {
        option.fits = true;
        option.corner = corner;
        option.in_lane = inLane(corner);
      }
      if (inLane(corner) && viable(at, next, corner.tangent_length, kLookahead)) {
        option.corner = corner;
        option.in_lane = true;
        option.viable = true;
      }
    }
    options.push_back(option);
  }
  return options;
}

}  // namespace duloc::sim
