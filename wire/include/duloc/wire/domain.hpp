// The DDS domain ids every program accepts.
#pragma once

#include <string>

namespace duloc::wire {

/// Fast DDS computes UDP ports as 7400 + 250 * domain; beyond 232 they leave the 16-bit range.
constexpr int kMaxDomainId = 232;

/// "0..232", for help texts and errors.
inline std::string domainRangeText() { return "0.." + std::to_string(kMaxDomainId); }

}  // namespace duloc::wire
