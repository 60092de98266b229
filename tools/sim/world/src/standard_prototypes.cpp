// Registers the shared prototypes with their kinds.
#include "duloc/sim/world/standard_prototypes.hpp"

#include "duloc/sim/world/structure_shapes.hpp"
#include "world_placement.hpp"

namespace duloc::sim {

StandardPrototypes registerStandardPrototypes(PortScene& scene, const VehicleBody& body, const WorldLayout& layout) {
  StandardPrototypes prototypes;
  prototypes.igv = scene.registerPrototype(igvShapes(body), ObjectKind::kIgv);
  prototypes.truck = scene.registerPrototype(truckShapes(), ObjectKind::kTruck);
  prototypes.container_20ft = scene.registerPrototype(containerShapes(ContainerType::k20ft), ObjectKind::kContainer);
  prototypes.container_40ft = scene.registerPrototype(containerShapes(ContainerType::k40ft), ObjectKind::kContainer);
  prototypes.gantry_crane =
      scene.registerPrototype(gantryCraneShapes(detail::gantryCraneSpec(layout)), ObjectKind::kGantryCrane);
  return prototypes;
}

}  // namespace duloc::sim
