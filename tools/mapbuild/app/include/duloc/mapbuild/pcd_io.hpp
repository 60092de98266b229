// The prior map on disk: binary PCD (PCL), fields x y z intensity, `map` frame.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "duloc/mapbuild/point_map.hpp"

namespace duloc::mapbuild {

/// Writes `path` atomically (a temporary file in the same directory, then rename), creating
/// the parent directory. Throws std::runtime_error naming the path on failure.
void writeMapPcd(const std::string& path, const PointMap& map);

/// Writes points with a uint32 `label` each (pcl::PointXYZL), atomically like writeMapPcd.
void writeLabelledPcd(const std::string& path, const std::vector<Eigen::Vector3f>& points,
                      const std::vector<std::uint32_t>& labels);

/// Reads a PCD with x y z (intensity 0 when absent). Throws std::runtime_error naming the path.
PointMap readMapPcd(const std::string& path);

}  // namespace duloc::mapbuild
