// Kind names, reflectivities and the shape helpers of world objects.
#include "duloc/sim/world/world_objects.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace duloc::sim {
namespace {

constexpr std::array<std::string_view, kObjectKindCount> kKindNames = {
    "ground",    "container_stack", "quay_crane", "gantry_crane", "crane_rail",
    "lamp_post", "building",        "fence",      "curb",         "bollard",
    "igv",       "truck",           "container",  "ship"};

}  // namespace

std::string_view kindName(ObjectKind kind) { return kKindNames.at(static_cast<std::size_t>(kind)); }

ObjectKind parseKind(std::string_view name) {
  for (std::size_t i = 0; i < kKindNames.size(); ++i) {
    if (kKindNames[i] == name) return static_cast<ObjectKind>(i);
  }
  throw std::invalid_argument("unknown object kind '" + std::string(name) + "'");
}

bool isStaticKind(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::kGround:
    case ObjectKind::kCraneRail:
    case ObjectKind::kLampPost:
    case ObjectKind::kBuilding:
    case ObjectKind::kFence:
    case ObjectKind::kCurb:
    case ObjectKind::kBollard:
      return true;
    default:
      return false;
  }
}

Reflectivity defaultReflectivity() {
  Reflectivity r{};
  r[static_cast<std::size_t>(ObjectKind::kGround)] = 0.15F;  // weathered asphalt / concrete
  r[static_cast<std::size_t>(ObjectKind::kContainerStack)] = 0.35F;
  r[static_cast<std::size_t>(ObjectKind::kQuayCrane)] = 0.5F;
  r[static_cast<std::size_t>(ObjectKind::kGantryCrane)] = 0.5F;
  r[static_cast<std::size_t>(ObjectKind::kCraneRail)] = 0.6F;
  r[static_cast<std::size_t>(ObjectKind::kLampPost)] = 0.45F;
  r[static_cast<std::size_t>(ObjectKind::kBuilding)] = 0.3F;
  r[static_cast<std::size_t>(ObjectKind::kFence)] = 0.25F;
  r[static_cast<std::size_t>(ObjectKind::kCurb)] = 0.7F;  // painted
  r[static_cast<std::size_t>(ObjectKind::kBollard)] = 0.6F;
  r[static_cast<std::size_t>(ObjectKind::kIgv)] = 0.55F;
  r[static_cast<std::size_t>(ObjectKind::kTruck)] = 0.4F;
  r[static_cast<std::size_t>(ObjectKind::kContainer)] = 0.35F;
  r[static_cast<std::size_t>(ObjectKind::kShip)] = 0.3F;  // painted steel hull
  return r;
}

Shape boxShape(const Eigen::Vector3d& centre, const Eigen::Vector3d& size, double yaw) {
  return Shape{ShapeType::kBox, centre, size, yaw};
}

Shape cylinderShape(const Eigen::Vector3d& centre, double diameter, double height) {
  return Shape{ShapeType::kCylinder, centre, Eigen::Vector3d(diameter, diameter, height), 0.0};
}

std::vector<Shape> placeShapes(const std::vector<Shape>& shapes_in_object,
                               const Eigen::Vector3d& position, double yaw) {
  const Eigen::Rotation2Dd rotation(yaw);
  std::vector<Shape> placed;
  placed.reserve(shapes_in_object.size());
  for (const Shape& shape : shapes_in_object) {
    Shape moved = shape;
    const Eigen::Vector2d xy = rotation * shape.centre.head<2>();
    moved.centre = position + Eigen::Vector3d(xy.x(), xy.y(), shape.centre.z());
    moved.yaw = shape.type == ShapeType::kBox ? std::remainder(shape.yaw + yaw, 2.0 * M_PI) : 0.0;
    placed.push_back(moved);
  }
  return placed;
}

Eigen::Vector3d containerSize(ContainerType type) {
  return type == ContainerType::k20ft ? Eigen::Vector3d(6.06, 2.44, 2.59)
                                      : Eigen::Vector3d(12.19, 2.44, 2.59);
}

std::string_view containerTypeName(ContainerType type) {
  return type == ContainerType::k20ft ? "20ft" : "40ft";
}

}  // namespace duloc::sim
