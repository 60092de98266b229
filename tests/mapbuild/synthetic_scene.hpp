// A tiny ray-cast world for the map-builder tests: a flat ground and axis-aligned boxes, seen
// by a scanning sensor, giving DeskewedSweeps (already in `map`) with known truth per point.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "duloc/mapbuild/deskew.hpp"

namespace duloc::mapbuild::testing {

struct Box {
  Eigen::Vector3f min;
  Eigen::Vector3f max;
  std::uint32_t id = 0;
};

struct Scene {
  float ground_z = 0.0F;
  std::vector<Box> boxes;
};

struct ScanPattern {
  int azimuth_steps = 720;  ///< over 360 deg
  std::vector<float> elevations_deg = {-15, -13, -11, -9, -7, -5, -3, -1,
                                       1,   3,   5,   7,  9,  11, 13, 15};
  float max_range = 60.0F;  ///< [m]
};

/// Distance along the unit ray `dir` from `origin` to the first surface within `max_range`, or
/// max_range when none; `id` receives the box hit (0: ground, 0xffffffff: none).
float castRay(const Scene& scene, const Eigen::Vector3f& origin, const Eigen::Vector3f& dir,
              float max_range, std::uint32_t* id = nullptr);

/// The pattern's ray directions in the sensor's own frame (x forward, z up), ring by ring per
/// azimuth.
std::vector<Eigen::Vector3f> rayDirections(const ScanPattern& pattern);

/// One sweep from `origin`; `ids` receives per point the id of the box hit (0: ground).
DeskewedSweep scan(const Scene& scene, const Eigen::Vector3f& origin, const ScanPattern& pattern,
                   std::vector<std::uint32_t>* ids = nullptr);

}  // namespace duloc::mapbuild::testing
