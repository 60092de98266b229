// The things a simulated port is made of: object kinds, the primitive shapes (oriented boxes and
// upright cylinders) that describe their geometry in the `map` frame, and one world object.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

namespace duloc::sim {

enum class ObjectKind : std::uint8_t {
  kGround = 0,
  kContainerStack,  ///< a stack of 1-5 containers in one yard slot
  kQuayCrane,       ///< ship-to-shore gantry crane on the quay rails
  kGantryCrane,     ///< rubber-tyred gantry crane straddling a yard block
  kCraneRail,
  kLampPost,
  kBuilding,
  kFence,
  kCurb,
  kBollard,
  kIgv,        ///< another vehicle of the fleet (instanced, moving)
  kTruck,      ///< external truck with a container (instanced, moving)
  kContainer,  ///< one container hanging from a crane (instanced, moving)
  kShip,       ///< a ship moored at the quay (may sail or arrive between days)
};
inline constexpr std::size_t kObjectKindCount = 14;

/// "ground", "container_stack", ... as written in world.json.
std::string_view kindName(ObjectKind kind);
/// Inverse of kindName; throws std::invalid_argument naming the text.
ObjectKind parseKind(std::string_view name);
/// Static structure survives every day: ground, rails, posts, buildings, fences, curbs, bollards.
bool isStaticKind(ObjectKind kind);

/// Diffuse reflectivity per kind, 0..1, indexed by ObjectKind.
using Reflectivity = std::array<float, kObjectKindCount>;
/// Typical values: dark asphalt ground, painted steel containers and cranes, bright curbs.
Reflectivity defaultReflectivity();

enum class ShapeType : std::uint8_t { kBox, kCylinder };

/// An upright primitive: an oriented box (yaw about z) or a vertical cylinder.
struct Shape {
  ShapeType type = ShapeType::kBox;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box: length x, width y, height z; cylinder:
                                                   ///< diameter, diameter, height [m]
  double yaw = 0.0;                                ///< [rad] about z (boxes)
};

Shape boxShape(const Eigen::Vector3d& centre, const Eigen::Vector3d& size, double yaw = 0.0);
Shape cylinderShape(const Eigen::Vector3d& centre, double diameter, double height);

/// Shapes given in an object frame (x forward, z up), moved to `position` and turned by `yaw`.
std::vector<Shape> placeShapes(const std::vector<Shape>& shapes_in_object,
                               const Eigen::Vector3d& position, double yaw);

enum class ContainerType : std::uint8_t { k20ft, k40ft };
/// Outer size [m]: 20 ft 6.06 x 2.44 x 2.59, 40 ft 12.19 x 2.44 x 2.59.
Eigen::Vector3d containerSize(ContainerType type);
std::string_view containerTypeName(ContainerType type);

struct WorldObject {
  std::uint32_t id = 0;  ///< unique, 0 is "no object"
  ObjectKind kind = ObjectKind::kGround;
  bool is_static = true;      ///< static structure: survives days
  bool changed = false;       ///< set by the last applyDayChanges
  std::vector<Shape> shapes;  ///< in `map` (empty for the ground: the terrain is its shape)
};

}  // namespace duloc::sim
