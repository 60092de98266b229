// TUM trajectory reading and writing.
#include "duloc/common/tum.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace duloc {
namespace {

/// Parses "sec.fraction" into nanoseconds without going through a double (keeps all nine decimals).
StampNs parseStamp(const std::string& text) {
  const auto dot = text.find('.');
  const std::string whole = text.substr(0, dot);
  std::string fraction = dot == std::string::npos ? "" : text.substr(dot + 1);
  if (whole.empty() && fraction.empty()) throw std::invalid_argument("empty stamp");
  if (fraction.size() > 9) fraction.resize(9);
  fraction.append(9 - fraction.size(), '0');
  std::size_t used = 0;
  const bool negative = !whole.empty() && whole[0] == '-';
  const long long seconds = whole.empty() || whole == "-" ? 0 : std::stoll(whole, &used);
  if (!whole.empty() && whole != "-" && used != whole.size()) {
    throw std::invalid_argument("bad stamp");
  }
  const long long nanos = std::stoll(fraction, &used);
  if (used != fraction.size()) throw std::invalid_argument("bad stamp");
  const long long magnitude = (negative ? -seconds : seconds) * kNsPerSecond + nanos;
  return negative ? -magnitude : magnitude;
}

}  // namespace

Trajectory readTum(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open trajectory file '" + path + "'");
  std::vector<StampedPose> poses;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    std::string stamp_text;
    double v[7];
    fields >> stamp_text;
    for (double& value : v) fields >> value;
    if (!fields) {
      throw std::runtime_error(
          fmt::format("{}:{}: expected 'timestamp tx ty tz qx qy qz qw'", path, line_number));
    }
    StampedPose pose;
    try {
      pose.stamp = parseStamp(stamp_text);
    } catch (const std::exception&) {
      throw std::runtime_error(
          fmt::format("{}:{}: bad timestamp '{}'", path, line_number, stamp_text));
    }
    for (double value : v) {
      if (!std::isfinite(value)) {
        throw std::runtime_error(fmt::format("{}:{}: non-finite value", path, line_number));
      }
    }
    pose.position = Eigen::Vector3d(v[0], v[1], v[2]);
    pose.orientation = Eigen::Quaterniond(v[6], v[3], v[4], v[5]);
    const double norm = pose.orientation.norm();
    if (norm < 0.5 || norm > 1.5) {
      throw std::runtime_error(
          fmt::format("{}:{}: quaternion norm {:.3f} is far from 1", path, line_number, norm));
    }
    pose.orientation.normalize();
    if (!poses.empty() && pose.stamp <= poses.back().stamp) {
      throw std::runtime_error(
          fmt::format("{}:{}: timestamp {} does not increase", path, line_number, stamp_text));
    }
    poses.push_back(pose);
  }
  return Trajectory(std::move(poses));
}

std::string formatTumLine(const StampedPose& pose) {
  const Eigen::Quaterniond& q = pose.orientation;
  return fmt::format("{} {:.6f} {:.6f} {:.6f} {:.9f} {:.9f} {:.9f} {:.9f}",
                     formatSeconds(pose.stamp), pose.position.x(), pose.position.y(),
                     pose.position.z(), q.x(), q.y(), q.z(), q.w());
}

void writeTum(const std::string& path, const Trajectory& trajectory) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write trajectory file '" + path + "'");
  out << "# timestamp tx ty tz qx qy qz qw (T_map_imu; s, m)\n";
  for (const StampedPose& pose : trajectory.poses()) out << formatTumLine(pose) << '\n';
  if (!out) throw std::runtime_error("error while writing trajectory file '" + path + "'");
}

}  // namespace duloc
