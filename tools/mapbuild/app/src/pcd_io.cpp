// PCD reading and writing through PCL.
#include "duloc/mapbuild/pcd_io.hpp"

#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace duloc::mapbuild {
namespace fs = std::filesystem;

namespace {

template <typename Point>
void saveAtomically(const std::string& path, const pcl::PointCloud<Point>& cloud) {
  const fs::path target(path);
  if (target.has_parent_path()) {
    std::error_code error;
    fs::create_directories(target.parent_path(), error);
    if (error)
      throw std::runtime_error("cannot create the directory of '" + path + "': " + error.message());
  }
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  if (pcl::io::savePCDFileBinary(temp, cloud) != 0) {
    fs::remove(temp);
    throw std::runtime_error("cannot write the point cloud '" + path + "'");
  }
  std::error_code error;
  fs::rename(temp, target, error);
  if (error) {
    fs::remove(temp);
    throw std::runtime_error("cannot move the point cloud into place at '" + path +
                             "': " + error.message());
  }
}

}  // namespace

void writeMapPcd(const std::string& path, const PointMap& map) {
  pcl::PointCloud<pcl::PointXYZI> cloud;
  cloud.resize(map.size());
  for (std::size_t i = 0; i < map.size(); ++i) {
    pcl::PointXYZI& point = cloud[i];
    point.x = map.points[i].x();
    point.y = map.points[i].y();
    point.z = map.points[i].z();
    point.intensity = map.intensity[i];
  }
  cloud.width = static_cast<std::uint32_t>(map.size());
  cloud.height = 1;
  cloud.is_dense = true;
  saveAtomically(path, cloud);
}

void writeLabelledPcd(const std::string& path, const std::vector<Eigen::Vector3f>& points,
                      const std::vector<std::uint32_t>& labels) {
  if (labels.size() != points.size())
    throw std::invalid_argument("writeLabelledPcd: labels and points differ in size");
  pcl::PointCloud<pcl::PointXYZL> cloud;
  cloud.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    cloud[i].x = points[i].x();
    cloud[i].y = points[i].y();
    cloud[i].z = points[i].z();
    cloud[i].label = labels[i];
  }
  cloud.width = static_cast<std::uint32_t>(points.size());
  cloud.height = 1;
  cloud.is_dense = true;
  saveAtomically(path, cloud);
}

PointMap readMapPcd(const std::string& path) {
  if (!fs::is_regular_file(path)) throw std::runtime_error("map '" + path + "' does not exist");
  pcl::PointCloud<pcl::PointXYZI> cloud;
  if (pcl::io::loadPCDFile(path, cloud) != 0)
    throw std::runtime_error("cannot read the map '" + path + "'");
  PointMap map;
  map.reserve(cloud.size());
  for (const pcl::PointXYZI& point : cloud)
    map.push_back({point.x, point.y, point.z}, point.intensity);
  return map;
}

}  // namespace duloc::mapbuild
