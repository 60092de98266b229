// PointCloud2 CDR parsing through Fast CDR member by member, stopping short of copying the
// point data: its length is read and the cursor jumps over it.
#include "pointcloud_view.hpp"

#include <fastcdr/exceptions/NotEnoughMemoryException.h>

#include "cdr_serialization.hpp"

namespace duloc::bag::detail {
namespace {

namespace fcdr = eprosima::fastcdr;

/// The `data` sequence<uint8>: its length, then a view of that many bytes (checked, as Fast
/// CDR checks before it resizes a vector).
ByteView viewSequence(fcdr::Cdr& cdr) {
  std::uint32_t length = 0;
  cdr >> length;
  const auto* start = reinterpret_cast<const std::uint8_t*>(cdr.getCurrentPosition());
  if (!cdr.jump(length)) {
    throw fcdr::exception::NotEnoughMemoryException(
        fcdr::exception::NotEnoughMemoryException::NOT_ENOUGH_MEMORY_MESSAGE_DEFAULT);
  }
  return ByteView(start, length);
}

}  // namespace

CloudView parseCloud(ByteView bytes, const char* what) {
  CloudView cloud;
  readCdr(bytes, what, [&](fcdr::Cdr& cdr) {
    cdr >> cloud.header >> cloud.height >> cloud.width >> cloud.fields >> cloud.is_bigendian >>
        cloud.point_step >> cloud.row_step;
    cloud.data = viewSequence(cdr);
    cdr >> cloud.is_dense;
  });
  return cloud;
}

}  // namespace duloc::bag::detail
