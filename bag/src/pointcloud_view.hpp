// A sensor_msgs/msg/PointCloud2 read in place: header, geometry and fields deserialized, the
// point data left where it lies in the message bytes (a sweep's ~1 MB is not copied).
#pragma once

#include <duloc/wire/gen/ros2_msgs.h>

#include <cstdint>
#include <vector>

#include "duloc/bag/bag_types.hpp"

namespace duloc::bag::detail {

/// Every PointCloud2 member but `data`, which is a view into the parsed bytes.
struct CloudView {
  std_msgs::msg::Header header;
  std::uint32_t height = 0;
  std::uint32_t width = 0;
  std::vector<sensor_msgs::msg::PointField> fields;
  bool is_bigendian = false;
  std::uint32_t point_step = 0;  ///< [bytes]
  std::uint32_t row_step = 0;    ///< [bytes]
  ByteView data;                 ///< valid as long as the bytes given to parseCloud
  bool is_dense = false;
};

/// Parses CDR (either encapsulation endianness) exactly as the generated
/// PointCloud2::deserialize would, without materialising `data`. Throws BagError naming
/// `what` ("malformed CDR") when the bytes are short or invalid; geometry is not checked here.
CloudView parseCloud(ByteView cdr, const char* what);

}  // namespace duloc::bag::detail
