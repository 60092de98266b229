// PCD through PCL's loader into the library's point type. Loading into the untyped
// PCLPointCloud2 first lets us see whether intensity exists instead of PCL warning about it.
// The header is checked before the data: PCL 1.13's read() crashes on a file whose header has
// no fields (any non-PCD text), though readHeader() accepts it.
#include "pcd_reader.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>

namespace duloc::map_tiles {
namespace {

bool hasField(const pcl::PCLPointCloud2& cloud, const std::string& name) {
  return std::any_of(cloud.fields.begin(), cloud.fields.end(),
                     [&](const pcl::PCLPointField& f) { return f.name == name; });
}

}  // namespace

std::vector<TilePoint> readPcdMap(const std::string& path) {
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int pcd_version = 0, data_type = 0;
  unsigned int data_offset = 0;
  if (reader.readHeader(path, blob, origin, orientation, pcd_version, data_type, data_offset) < 0) {
    throw std::runtime_error(path + ": not a readable PCD file");
  }
  if (!hasField(blob, "x") || !hasField(blob, "y") || !hasField(blob, "z")) {
    throw std::runtime_error(path + ": not a PCD point cloud with x, y, z fields");
  }
  if (static_cast<std::uint64_t>(blob.width) * blob.height == 0) {
    throw std::runtime_error(path + ": the PCD file holds no points");
  }
  if (reader.read(path, blob) < 0) throw std::runtime_error(path + ": cannot read the PCD data");
  std::vector<TilePoint> points;
  if (hasField(blob, "intensity")) {
    pcl::PointCloud<pcl::PointXYZI> cloud;
    pcl::fromPCLPointCloud2(blob, cloud);
    points.reserve(cloud.size());
    for (const auto& p : cloud) points.push_back(TilePoint{p.x, p.y, p.z, p.intensity});
  } else {
    pcl::PointCloud<pcl::PointXYZ> cloud;
    pcl::fromPCLPointCloud2(blob, cloud);
    points.reserve(cloud.size());
    for (const auto& p : cloud) points.push_back(TilePoint{p.x, p.y, p.z, 0.0f});
  }
  return points;
}

}  // namespace duloc::map_tiles
