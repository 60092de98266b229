// PortScene: Embree device, the static scene (terrain + objects) instanced once into a dynamic
// top-level scene beside the moving instances, so a commit only rebuilds the small top level.
#include "duloc/sim/world/port_scene.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "shape_mesh.hpp"

namespace duloc::sim {
namespace {

/// A committed triangle geometry holding `mesh` (copied into Embree-owned buffers).
embree::Geometry makeTriangleGeometry(RTCDevice device, const detail::TriangleMesh& mesh,
                                      RTCBuildQuality quality) {
  embree::Geometry geometry(rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE));
  if (!geometry) return geometry;
  auto* vertices = static_cast<float*>(
      rtcSetNewGeometryBuffer(geometry.get(), RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                              3 * sizeof(float), mesh.vertexCount()));
  auto* indices = static_cast<std::uint32_t*>(
      rtcSetNewGeometryBuffer(geometry.get(), RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(std::uint32_t), mesh.triangleCount()));
  if (vertices == nullptr || indices == nullptr) return embree::Geometry();
  std::memcpy(vertices, mesh.vertices.data(), mesh.vertices.size() * sizeof(float));
  std::memcpy(indices, mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t));
  rtcSetGeometryBuildQuality(geometry.get(), quality);
  rtcCommitGeometry(geometry.get());
  return geometry;
}

/// Embree's 3x4 column-major affine matrix of a pose.
std::array<float, 12> toEmbree(const Eigen::Isometry3d& T) {
  std::array<float, 12> m{};
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 3; ++r)
      m[static_cast<std::size_t>(c * 3 + r)] = static_cast<float>(T.matrix()(r, c));
  }
  return m;
}

std::string deviceConfig(const SceneParams& params) {
  return params.threads > 0 ? "threads=" + std::to_string(params.threads) : std::string();
}

}  // namespace

PortScene::PortScene(const World& world, const SceneParams& params,
                     const std::vector<std::uint32_t>& excluded_object_ids)
    : params_(params), error_log_(std::make_unique<embree::ErrorLog>()) {
  device_ = embree::makeDevice(deviceConfig(params), *error_log_);
  buildStatic(world, excluded_object_ids);

  top_scene_.reset(rtcNewScene(device_.get()));
  embree::check(device_.get(), *error_log_, "rtcNewScene(top level)");
  rtcSetSceneFlags(top_scene_.get(), RTC_SCENE_FLAG_DYNAMIC);
  rtcSetSceneBuildQuality(top_scene_.get(), RTC_BUILD_QUALITY_LOW);
  static_instance_.reset(rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_INSTANCE));
  embree::check(device_.get(), *error_log_, "rtcNewGeometry(static instance)");
  rtcSetGeometryInstancedScene(static_instance_.get(), static_scene_.get());
  const std::array<float, 12> identity = toEmbree(Eigen::Isometry3d::Identity());
  rtcSetGeometryTransform(static_instance_.get(), 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR,
                          identity.data());
  rtcCommitGeometry(static_instance_.get());
  rtcAttachGeometryByID(top_scene_.get(), static_instance_.get(), kStaticInstance);
  embree::check(device_.get(), *error_log_, "attaching the static instance");
  commit();
}

// Members go in reverse order: instances and scenes before the device, the error log last.
PortScene::~PortScene() = default;

void PortScene::buildStatic(const World& world,
                            const std::vector<std::uint32_t>& excluded_object_ids) {
  static_scene_.reset(rtcNewScene(device_.get()));
  embree::check(device_.get(), *error_log_, "rtcNewScene(static)");
  const RTCBuildQuality quality =
      params_.high_quality_static ? RTC_BUILD_QUALITY_HIGH : RTC_BUILD_QUALITY_MEDIUM;
  rtcSetSceneBuildQuality(static_scene_.get(), quality);

  ground_id_ = world.groundId();
  const detail::TriangleMesh terrain = detail::terrainMesh(
      world.terrain, world.bounds.min(), world.bounds.max(), params_.terrain_cell);
  const embree::Geometry terrain_geometry = makeTriangleGeometry(device_.get(), terrain, quality);
  embree::check(device_.get(), *error_log_, "terrain geometry");
  rtcAttachGeometryByID(static_scene_.get(), terrain_geometry.get(), kTerrainGeometry);

  std::vector<std::uint32_t> excluded = excluded_object_ids;
  std::sort(excluded.begin(), excluded.end());
  detail::TriangleMesh objects;
  for (const WorldObject& object : world.objects) {
    if (std::binary_search(excluded.begin(), excluded.end(), object.id)) continue;
    used_ids_.push_back(object.id);
    for (const Shape& shape : object.shapes) {
      const std::size_t added = detail::appendShape(shape, objects);
      prim_object_ids_.insert(prim_object_ids_.end(), added, object.id);
      prim_kinds_.insert(prim_kinds_.end(), added, object.kind);
    }
  }
  std::sort(used_ids_.begin(), used_ids_.end());
  static_triangles_ = terrain.triangleCount() + objects.triangleCount();
  if (objects.triangleCount() > 0) {
    const embree::Geometry object_geometry = makeTriangleGeometry(device_.get(), objects, quality);
    embree::check(device_.get(), *error_log_, "object geometry");
    rtcAttachGeometryByID(static_scene_.get(), object_geometry.get(), kTerrainGeometry + 1);
  }
  rtcCommitScene(static_scene_.get());
  embree::check(device_.get(), *error_log_, "rtcCommitScene(static)");
}

PrototypeId PortScene::registerPrototype(const std::vector<Shape>& shapes_in_object,
                                         ObjectKind kind) {
  if (shapes_in_object.empty())
    throw std::invalid_argument("PortScene::registerPrototype: no shapes");
  detail::TriangleMesh mesh;
  for (const Shape& shape : shapes_in_object) detail::appendShape(shape, mesh);
  Prototype prototype;
  prototype.kind = kind;
  prototype.scene.reset(rtcNewScene(device_.get()));
  // Lets a LiDAR ignore its own vehicle's instance through the context filter, with no commit.
  rtcSetSceneFlags(prototype.scene.get(), RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  const embree::Geometry geometry =
      makeTriangleGeometry(device_.get(), mesh, RTC_BUILD_QUALITY_HIGH);
  embree::check(device_.get(), *error_log_, "prototype geometry");
  rtcAttachGeometryByID(prototype.scene.get(), geometry.get(), 0);
  rtcCommitScene(prototype.scene.get());
  embree::check(device_.get(), *error_log_, "rtcCommitScene(prototype)");
  prototypes_.push_back(std::move(prototype));
  return static_cast<PrototypeId>(prototypes_.size() - 1);
}

InstanceId PortScene::createInstance(PrototypeId prototype, std::uint32_t object_id,
                                     const Eigen::Isometry3d& T_map_object) {
  if (prototype >= prototypes_.size()) {
    throw std::invalid_argument("PortScene::createInstance: unknown prototype " +
                                std::to_string(prototype));
  }
  const bool used = std::binary_search(used_ids_.begin(), used_ids_.end(), object_id) ||
                    std::any_of(instances_.begin(), instances_.end(), [&](const Instance& other) {
                      return other.object_id == object_id;
                    });
  if (object_id == 0 || used) {
    throw std::invalid_argument("PortScene::createInstance: object id " +
                                std::to_string(object_id) +
                                (object_id == 0 ? " is reserved" : " is already used"));
  }
  Instance instance;
  instance.prototype = prototype;
  instance.object_id = object_id;
  instance.geometry.reset(rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_INSTANCE));
  embree::check(device_.get(), *error_log_, "rtcNewGeometry(instance)");
  rtcSetGeometryInstancedScene(instance.geometry.get(), prototypes_[prototype].scene.get());
  const auto id = static_cast<InstanceId>(instances_.size());
  instances_.push_back(std::move(instance));
  rtcAttachGeometryByID(top_scene_.get(), instances_.back().geometry.get(), id + 1);
  embree::check(device_.get(), *error_log_, "attaching an instance");
  setPose(id, T_map_object);
  return id;
}

PortScene::Instance& PortScene::instanceAt(InstanceId instance, const char* what) {
  if (instance >= instances_.size()) {
    throw std::out_of_range(std::string("PortScene::") + what + ": no instance " +
                            std::to_string(instance));
  }
  return instances_[instance];
}

void PortScene::setPose(InstanceId instance, const Eigen::Isometry3d& T_map_object) {
  Instance& target = instanceAt(instance, "setPose");
  const std::array<float, 12> m = toEmbree(T_map_object);
  rtcSetGeometryTransform(target.geometry.get(), 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, m.data());
  rtcCommitGeometry(target.geometry.get());
  target.R_map_object = T_map_object.rotation().cast<float>();
  committed_ = false;
}

void PortScene::setEnabled(InstanceId instance, bool enabled) {
  Instance& target = instanceAt(instance, "setEnabled");
  if (target.enabled == enabled) return;
  if (enabled) {
    rtcEnableGeometry(target.geometry.get());
  } else {
    rtcDisableGeometry(target.geometry.get());
  }
  target.enabled = enabled;
  committed_ = false;
}

void PortScene::commit() {
  rtcCommitScene(top_scene_.get());
  embree::check(device_.get(), *error_log_, "rtcCommitScene(top level)");
  committed_ = true;
}

RTCScene PortScene::rtcScene() const {
  if (!committed_)
    throw std::logic_error("PortScene: instances changed; call commit() before casting rays");
  return top_scene_.get();
}

std::uint32_t PortScene::instanceObjectId(InstanceId instance) const {
  if (instance >= instances_.size()) {
    throw std::out_of_range("PortScene::instanceObjectId: no instance " + std::to_string(instance));
  }
  return instances_[instance].object_id;
}

unsigned PortScene::embreeInstanceId(InstanceId instance) const {
  if (instance >= instances_.size()) {
    throw std::out_of_range("PortScene::embreeInstanceId: no instance " + std::to_string(instance));
  }
  return instance + 1;
}

std::optional<RayHit> PortScene::castRay(const Eigen::Vector3d& origin_map,
                                         const Eigen::Vector3d& direction_map,
                                         double max_range) const {
  const Eigen::Vector3d d = direction_map.normalized();
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rayhit{};
  rayhit.ray.org_x = static_cast<float>(origin_map.x());
  rayhit.ray.org_y = static_cast<float>(origin_map.y());
  rayhit.ray.org_z = static_cast<float>(origin_map.z());
  rayhit.ray.dir_x = static_cast<float>(d.x());
  rayhit.ray.dir_y = static_cast<float>(d.y());
  rayhit.ray.dir_z = static_cast<float>(d.z());
  rayhit.ray.tnear = 0.0F;
  rayhit.ray.tfar = static_cast<float>(max_range);
  rayhit.ray.mask = 0xFFFFFFFFU;
  rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rayhit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(rtcScene(), &context, &rayhit);
  if (rayhit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  RayHit hit;
  hit.range = rayhit.ray.tfar;
  const Eigen::Vector3f normal = normalToMap(
      rayhit.hit.instID[0], Eigen::Vector3f(rayhit.hit.Ng_x, rayhit.hit.Ng_y, rayhit.hit.Ng_z));
  hit.normal_map = normal.cast<double>().normalized();
  hit.label = label(rayhit.hit.instID[0], rayhit.hit.geomID, rayhit.hit.primID);
  return hit;
}

}  // namespace duloc::sim
