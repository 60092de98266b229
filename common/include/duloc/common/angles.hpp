// Degrees at the edge (configuration files, command lines, reports and logs), radians inside:
// the one conversion every layer uses.
#pragma once

namespace duloc {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kRadPerDeg = kPi / 180.0;
inline constexpr double kDegPerRad = 180.0 / kPi;

constexpr double degToRad(double deg) { return deg * kRadPerDeg; }
constexpr double radToDeg(double rad) { return rad * kDegPerRad; }

}  // namespace duloc
