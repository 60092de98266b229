// The corners a route may take at a node, for route planning: each candidate next node with the
// mildest corner that fits the lanes, and whether the drive can go on from there.
#pragma once

#include <map>
#include <optional>
#include <tuple>
#include <vector>

#include "duloc/sim/lane_graph.hpp"
#include "duloc/sim/motion/corner.hpp"
#include "duloc/sim/motion/motion_params.hpp"

namespace duloc::sim {

struct TurnOption {
  int next = -1;
  CornerShape
      corner;  // the mildest fitting corner that keeps the drive going (else the mildest fitting)
  bool fits = false;     // tangent lengths fit both edges
  bool in_lane = false;  // lane offset within lane_width / 2 - lane_margin
  bool viable = false;   // fits, in lane, and a way on exists for a few more nodes
};

class TurnOptions {
 public:
  TurnOptions(const LaneGraph& graph, const MotionLimits& limits, const RouteParams& params);

  /// Options at `at`, arrived from `from` with `used` metres of that edge taken by the corner at
  /// `from`. U-turns are never options.
  std::vector<TurnOption> at(int from, int at, double used);

  double edgeLength(int a, int b) const;
  double heading(int a, int b) const;

 private:
  const CornerShape& design(int from, int at, int next, std::size_t level);
  bool inLane(const CornerShape& corner) const;
  bool viable(int from, int at, double used, int depth);

  const LaneGraph& graph_;
  MotionLimits limits_;
  double max_offset_ = 0.0;
  std::vector<double> sharpness_levels_;  // preferred first, then sharper up to the maximum
  std::vector<std::vector<int>> neighbours_;
  std::map<std::tuple<int, int, int, std::size_t>, CornerShape> designs_;
};

}  // namespace duloc::sim
