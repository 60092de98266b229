// Field lookup and value conversion for PointCloud2 decoding.
#include "point_field_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "duloc/bag/bag_error.hpp"

namespace duloc::bag::detail {
namespace {

template <typename T>
double load(const std::uint8_t* bytes, bool swap) {
  std::uint8_t raw[sizeof(T)];
  std::memcpy(raw, bytes, sizeof(T));
  if (swap) std::reverse(raw, raw + sizeof(T));
  T value;
  std::memcpy(&value, raw, sizeof(T));
  return static_cast<double>(value);
}

}  // namespace

bool hostIsBigEndian() {
  const std::uint16_t probe = 1;
  std::uint8_t first = 0;
  std::memcpy(&first, &probe, 1);
  return first == 0;
}

std::size_t pointFieldSize(std::uint8_t datatype) {
  switch (datatype) {
    case kInt8:
    case kUint8:
      return 1;
    case kInt16:
    case kUint16:
      return 2;
    case kInt32:
    case kUint32:
    case kFloat32:
      return 4;
    case kFloat64:
      return 8;
    default:
      return 0;
  }
}

std::optional<FieldReader> FieldReader::find(const CloudView& cloud, const std::string& name,
                                             const char* what) {
  for (const auto& field : cloud.fields) {
    if (field.name() != name) continue;
    const std::size_t size = pointFieldSize(field.datatype());
    if (size == 0) {
      throw BagError(fmt::format("{}: field '{}' has unknown datatype {}", what, name,
                                 static_cast<int>(field.datatype())));
    }
    if (static_cast<std::uint64_t>(field.offset()) + size > cloud.point_step) {
      throw BagError(
          fmt::format("{}: field '{}' at offset {} ({} bytes) does not fit in "
                      "point_step {}",
                      what, name, field.offset(), size, cloud.point_step));
    }
    FieldReader reader;
    reader.offset_ = field.offset();
    reader.datatype_ = field.datatype();
    reader.swap_ = cloud.is_bigendian != hostIsBigEndian();
    return reader;
  }
  return std::nullopt;
}

double FieldReader::readAny(const std::uint8_t* point) const {
  const std::uint8_t* bytes = point + offset_;
  switch (datatype_) {
    case kInt8:
      return load<std::int8_t>(bytes, false);
    case kUint8:
      return load<std::uint8_t>(bytes, false);
    case kInt16:
      return load<std::int16_t>(bytes, swap_);
    case kUint16:
      return load<std::uint16_t>(bytes, swap_);
    case kInt32:
      return load<std::int32_t>(bytes, swap_);
    case kUint32:
      return load<std::uint32_t>(bytes, swap_);
    case kFloat32:
      return load<float>(bytes, swap_);
    default:
      return load<double>(bytes, swap_);
  }
}

void checkCloudGeometry(const CloudView& cloud, const char* what) {
  const std::uint64_t width = cloud.width;
  const std::uint64_t height = cloud.height;
  const std::uint64_t point_step = cloud.point_step;
  const std::uint64_t row_step = cloud.row_step;
  if (width * height == 0) return;
  if (point_step == 0) throw BagError(fmt::format("{}: point_step is 0", what));
  if (row_step < width * point_step) {
    throw BagError(fmt::format("{}: row_step {} is smaller than width {} x point_step {}", what,
                               row_step, width, point_step));
  }
  const std::uint64_t needed = (height - 1) * row_step + width * point_step;
  if (cloud.data.size < needed) {
    throw BagError(
        fmt::format("{}: data has {} bytes but {} x {} points of {} bytes (row_step "
                    "{}) need {}",
                    what, cloud.data.size, width, height, point_step, row_step, needed));
  }
}

}  // namespace duloc::bag::detail
