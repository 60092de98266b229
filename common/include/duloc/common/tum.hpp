// TUM trajectory files: "timestamp tx ty tz qx qy qz qw" per line, '#' comments allowed.
#pragma once

#include <string>

#include "duloc/common/trajectory.hpp"

namespace duloc {

/// Reads a TUM file; throws std::runtime_error naming the file and line on malformed input,
/// non-finite values or stamps that do not increase.
Trajectory readTum(const std::string& path);

/// Writes a TUM file (nine-decimal stamps); throws std::runtime_error if the file cannot be
/// written.
void writeTum(const std::string& path, const Trajectory& trajectory);

/// Appends one TUM line for `pose` (no newline) to `line`.
std::string formatTumLine(const StampedPose& pose);

}  // namespace duloc
