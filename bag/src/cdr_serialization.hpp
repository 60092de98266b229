// Serialization of the fastddsgen types exactly as rmw_fastrtps does it: a 4-byte
// encapsulation header (00 01 00 00 = CDR little endian) followed by the CDR body, with
// alignment counted from the end of the header.
#pragma once

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>
#include <fmt/format.h>

#include <cstdint>
#include <vector>

#include "duloc/bag/bag_error.hpp"
#include "duloc/bag/bag_types.hpp"

namespace duloc::bag::detail {

template <typename Message>
std::vector<std::uint8_t> serializeCdr(const Message& message) {
  std::vector<std::uint8_t> out(4 + Message::getCdrSerializedSize(message));
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(out.data()), out.size());
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::LITTLE_ENDIANNESS,
                             eprosima::fastcdr::Cdr::DDS_CDR);
  cdr.serialize_encapsulation();
  message.serialize(cdr);
  out.resize(cdr.getSerializedDataLength());
  return out;
}

/// Runs `read(cdr)` on a Fast CDR reader over `bytes` past their encapsulation header (either
/// endianness); throws BagError naming `type` when the bytes are short or not valid CDR.
template <typename Read>
void readCdr(ByteView bytes, const char* type, Read&& read) {
  if (bytes.size < 4) {
    throw BagError(fmt::format("{}: {} bytes are too short for a CDR message", type, bytes.size));
  }
  // Fast CDR only reads through this pointer; its API takes a mutable buffer.
  eprosima::fastcdr::FastBuffer buffer(
      reinterpret_cast<char*>(const_cast<std::uint8_t*>(bytes.data)), bytes.size);
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                             eprosima::fastcdr::Cdr::DDS_CDR);
  try {
    cdr.read_encapsulation();
    read(cdr);
  } catch (const eprosima::fastcdr::exception::Exception& e) {
    throw BagError(fmt::format("{}: malformed CDR ({} bytes): {}", type, bytes.size, e.what()));
  }
}

/// Throws BagError naming `type` when the bytes are not a valid CDR `Message`.
template <typename Message>
Message deserializeCdr(ByteView bytes, const char* type) {
  Message message;
  readCdr(bytes, type, [&](eprosima::fastcdr::Cdr& cdr) { message.deserialize(cdr); });
  return message;
}

}  // namespace duloc::bag::detail
