// Registers the shared prototypes with their kinds.
#include "duloc/sim/world/standard_prototypes.hpp"

#include "duloc/sim/world/structure_shapes.hpp"
#include "world_placement.hpp"

namespace duloc::sim {

StandardPrototypes registerStandardPrototypes(PortScene& scene, const VehicleBody& body,
                                              const WorldLayout& layout) {
  StandardPrototypes prototypes;
  prototypes.igv = scene.registerPrototype(igvShapes(body), ObjectKind::kIgv);
  // Traffic actors are posed at their box centre, the truck's shapes stand on the ground.
  prototypes.truck = scene.registerPrototype(
      placeShapes(truckShapes(), Eigen::Vector3d(0.0, 0.0, -0.5 * kTruckHeight), 0.0),
      ObjectKind::kTruck);
  prototypes.container_20ft =
      scene.registerPrototype(containerShapes(ContainerType::k20ft), ObjectKind::kContainer);
  prototypes.container_40ft =
      scene.registerPrototype(containerShapes(ContainerType::k40ft), ObjectKind::kContainer);
  prototypes.gantry_crane = scene.registerPrototype(
      gantryCraneShapes(detail::gantryCraneSpec(layout)), ObjectKind::kGantryCrane);
  return prototypes;
}

}  // namespace duloc::sim
