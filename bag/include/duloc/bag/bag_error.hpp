// The one exception type of the bag module: its message names the file (and where it helps the
// topic, message or field) at fault, so a user can tell which bag is broken and how.
#pragma once

#include <stdexcept>
#include <string>

namespace duloc::bag {

/// A bag, one of its files or one of its messages cannot be read or written.
class BagError : public std::runtime_error {
 public:
  explicit BagError(const std::string& message) : std::runtime_error(message) {}
};

/// One stored message is unusable (its blob fails to decompress or to decode) while the bag
/// itself is fine: readers may skip it and go on with the next message.
class CorruptMessageError : public BagError {
 public:
  explicit CorruptMessageError(const std::string& message) : BagError(message) {}
};

}  // namespace duloc::bag
