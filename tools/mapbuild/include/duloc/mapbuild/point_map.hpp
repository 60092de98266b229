// The prior map as the builder hands it out: points with intensity in the `map` frame.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace duloc::mapbuild {

struct PointMap {
  std::vector<Eigen::Vector3f> points;  ///< `map` frame [m]
  std::vector<float> intensity;         ///< parallel to points, 0..255

  std::size_t size() const { return points.size(); }
  void reserve(std::size_t n) {
    points.reserve(n);
    intensity.reserve(n);
  }
  void push_back(const Eigen::Vector3f& p, float i) {
    points.push_back(p);
    intensity.push_back(i);
  }
};

}  // namespace duloc::mapbuild
