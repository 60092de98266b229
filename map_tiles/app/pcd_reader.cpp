// PCD through PCL's reader into the library's point type. The fields are taken straight out of
// PCL's untyped PCLPointCloud2, without a pcl::PointCloud<PointXYZI> in between: that copy
// (32 bytes per point) would double the peak memory of tiling a port-sized map. The header is
// checked before the data: PCL 1.13's read() crashes on a file whose header has no fields (any
// non-PCD text), though readHeader() accepts it.
#include "pcd_reader.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>

namespace duloc::map_tiles {
namespace {

// Reads one scalar field of any PCL numeric type as float.
class FieldReader {
 public:
  explicit FieldReader(const pcl::PCLPointField& field)
      : offset_(field.offset), type_(field.datatype) {}

  float read(const std::uint8_t* point) const {
    const std::uint8_t* at = point + offset_;
    switch (type_) {
      case pcl::PCLPointField::INT8:
        return static_cast<float>(load<std::int8_t>(at));
      case pcl::PCLPointField::UINT8:
        return static_cast<float>(load<std::uint8_t>(at));
      case pcl::PCLPointField::INT16:
        return static_cast<float>(load<std::int16_t>(at));
      case pcl::PCLPointField::UINT16:
        return static_cast<float>(load<std::uint16_t>(at));
      case pcl::PCLPointField::INT32:
        return static_cast<float>(load<std::int32_t>(at));
      case pcl::PCLPointField::UINT32:
        return static_cast<float>(load<std::uint32_t>(at));
      case pcl::PCLPointField::FLOAT64:
        return static_cast<float>(load<double>(at));
      default:
        return load<float>(at);
    }
  }
  static std::size_t sizeOf(std::uint8_t type) {
    switch (type) {
      case pcl::PCLPointField::INT8:
      case pcl::PCLPointField::UINT8:
        return 1;
      case pcl::PCLPointField::INT16:
      case pcl::PCLPointField::UINT16:
        return 2;
      case pcl::PCLPointField::FLOAT64:
        return 8;
      default:
        return 4;
    }
  }

 private:
  template <typename T>
  static T load(const std::uint8_t* at) {
    T value;
    std::memcpy(&value, at, sizeof(T));
    return value;
  }
  std::size_t offset_;
  std::uint8_t type_;
};

std::optional<FieldReader> fieldReader(const pcl::PCLPointCloud2& cloud, const std::string& name,
                                       const std::string& path) {
  const auto it = std::find_if(cloud.fields.begin(), cloud.fields.end(),
                               [&](const pcl::PCLPointField& f) { return f.name == name; });
  if (it == cloud.fields.end()) return std::nullopt;
  if (it->offset + FieldReader::sizeOf(it->datatype) > cloud.point_step) {
    throw std::runtime_error(path + ": PCD field '" + name + "' lies outside the point");
  }
  return FieldReader(*it);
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
  const auto has = [&](const char* name) { return fieldReader(blob, name, path).has_value(); };
  if (!has("x") || !has("y") || !has("z")) {
    throw std::runtime_error(path + ": not a PCD point cloud with x, y, z fields");
  }
  if (static_cast<std::uint64_t>(blob.width) * blob.height == 0) {
    throw std::runtime_error(path + ": the PCD file holds no points");
  }
  if (reader.read(path, blob) < 0) throw std::runtime_error(path + ": cannot read the PCD data");
  if (blob.is_bigendian) throw std::runtime_error(path + ": big-endian PCD data is not supported");
  const std::size_t n = static_cast<std::size_t>(blob.width) * blob.height;
  if (blob.data.size() < static_cast<std::size_t>(blob.row_step) * blob.height ||
      static_cast<std::size_t>(blob.point_step) * blob.width > blob.row_step) {
    throw std::runtime_error(path + ": PCD data is shorter than its header says");
  }
  const FieldReader x = *fieldReader(blob, "x", path), y = *fieldReader(blob, "y", path),
                    z = *fieldReader(blob, "z", path);
  const std::optional<FieldReader> intensity = fieldReader(blob, "intensity", path);
  std::vector<TilePoint> points;
  points.reserve(n);
  for (std::size_t row = 0; row < blob.height; ++row) {
    const std::uint8_t* at = blob.data.data() + row * blob.row_step;
    for (std::size_t col = 0; col < blob.width; ++col, at += blob.point_step) {
      points.push_back(
          TilePoint{x.read(at), y.read(at), z.read(at), intensity ? intensity->read(at) : 0.0f});
    }
  }
  return points;
}

}  // namespace duloc::map_tiles
