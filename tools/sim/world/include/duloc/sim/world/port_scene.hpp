// The Embree scene of one day's world: a static BVH (terrain mesh and every static-scene object)
// and a two-level part for moving things (prototypes instanced with a pose each). Geometry ids
// map back to world object ids, so every LiDAR point can carry the id of what it hit.
#pragma once

#include <embree3/rtcore.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

#include "duloc/sim/world/embree_handles.hpp"
#include "duloc/sim/world/world.hpp"

namespace duloc::sim {

struct SceneParams {
  double terrain_cell = 2.0;  ///< terrain mesh cell [m]
  int threads = 0;            ///< Embree build threads, 0: Embree's default (all cores)
  bool high_quality_static =
      true;  ///< RTC_BUILD_QUALITY_HIGH for the static BVH: slower build, faster rays
};

using PrototypeId = std::uint32_t;
using InstanceId = std::uint32_t;

/// What a ray hit: the world object id and its kind.
struct HitLabel {
  std::uint32_t object_id = 0;
  ObjectKind kind = ObjectKind::kGround;
};

struct RayHit {
  double range = 0.0;                                     ///< [m] along the unit direction
  Eigen::Vector3d normal_map = Eigen::Vector3d::UnitZ();  ///< unit geometric normal in `map`
  HitLabel label;
};

class PortScene {
 public:
  /// Builds the static part from `world` (objects with ids in `excluded_object_ids` are left out,
  /// e.g. cranes that move as instances) and commits. Throws std::runtime_error on Embree errors.
  explicit PortScene(const World& world, const SceneParams& params = {},
                     const std::vector<std::uint32_t>& excluded_object_ids = {});
  ~PortScene();
  PortScene(const PortScene&) = delete;
  PortScene& operator=(const PortScene&) = delete;

  /// A shape set in its object frame that instances can show; `kind` labels their points.
  PrototypeId registerPrototype(const std::vector<Shape>& shapes_in_object, ObjectKind kind);
  /// An enabled instance at `T_map_object`; `object_id` must be non-zero and used by no world
  /// object or other instance (std::invalid_argument otherwise). Visible after commit().
  InstanceId createInstance(PrototypeId prototype, std::uint32_t object_id,
                            const Eigen::Isometry3d& T_map_object);
  void setPose(InstanceId instance, const Eigen::Isometry3d& T_map_object);
  void setEnabled(InstanceId instance, bool enabled);
  /// Rebuilds the top level over the instances; cheap (the static BVH is not touched).
  void commit();

  bool committed() const { return committed_; }
  /// The committed top-level scene for ray queries; std::logic_error if changes wait for commit().
  RTCScene rtcScene() const;
  /// The first hit within max_range [m] of a ray from `origin_map` along `direction_map`.
  std::optional<RayHit> castRay(const Eigen::Vector3d& origin_map,
                                const Eigen::Vector3d& direction_map, double max_range) const;

  /// Label of an Embree hit (instID[0], geomID, primID as Embree returns them).
  HitLabel label(unsigned inst_id, unsigned geom_id, unsigned prim_id) const {
    if (inst_id == kStaticInstance) {
      if (geom_id == kTerrainGeometry) return {ground_id_, ObjectKind::kGround};
      return {prim_object_ids_[prim_id], prim_kinds_[prim_id]};
    }
    const Instance& instance = instances_[inst_id - 1];
    return {instance.object_id, prototypes_[instance.prototype].kind};
  }
  /// Embree's Ng (object space of the instance) turned into `map` (not normalised).
  Eigen::Vector3f normalToMap(unsigned inst_id, const Eigen::Vector3f& normal_object) const {
    if (inst_id == kStaticInstance) return normal_object;
    return instances_[inst_id - 1].R_map_object * normal_object;
  }

  std::size_t staticTriangleCount() const { return static_triangles_; }
  std::size_t instanceCount() const { return instances_.size(); }
  std::uint32_t instanceObjectId(InstanceId instance) const;
  /// Embree's instID[0] of an instance's hits (std::out_of_range for an unknown instance).
  unsigned embreeInstanceId(InstanceId instance) const;

 private:
  static constexpr unsigned kStaticInstance = 0;
  static constexpr unsigned kTerrainGeometry = 0;
  struct Prototype {
    embree::Scene scene;
    ObjectKind kind = ObjectKind::kGround;
  };
  struct Instance {
    embree::Geometry geometry;
    PrototypeId prototype = 0;
    std::uint32_t object_id = 0;
    Eigen::Matrix3f R_map_object = Eigen::Matrix3f::Identity();
    bool enabled = true;
  };

  void buildStatic(const World& world, const std::vector<std::uint32_t>& excluded_object_ids);
  Instance& instanceAt(InstanceId instance, const char* what);

  SceneParams params_;
  std::unique_ptr<embree::ErrorLog> error_log_;
  embree::Device device_;
  embree::Scene static_scene_;
  embree::Scene top_scene_;
  embree::Geometry static_instance_;
  std::vector<Prototype> prototypes_;
  std::vector<Instance> instances_;
  std::vector<std::uint32_t> prim_object_ids_;  ///< per static object triangle
  std::vector<ObjectKind> prim_kinds_;
  std::vector<std::uint32_t> used_ids_;  ///< sorted ids of world objects
  std::uint32_t ground_id_ = 0;
  std::size_t static_triangles_ = 0;
  bool committed_ = false;
};

}  // namespace duloc::sim
