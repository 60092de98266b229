// The checks the parameter structs' validate() share: an error that names the struct and field.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace duloc::mapbuild {

/// Throws std::invalid_argument "Params.field must be > 0, got v" unless `value` is finite and > 0.
inline void requirePositive(double value, const char* params, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(std::string(params) + "." + field + " must be > 0, got " +
                                std::to_string(value));
  }
}

}  // namespace duloc::mapbuild
