// The prototypes every scenario instances: other IGVs, trucks, loose containers and gantry
// cranes, registered in one call so the scenario gets their ids.
#pragma once

#include "duloc/sim/vehicle_rig.hpp"
#include "duloc/sim/world/port_scene.hpp"

namespace duloc::sim {

/// Frames: IGV and truck at their box centre (the body frame of an IGV, the motion module's
/// `box` frame of a traffic actor), containers at the middle of their bottom face, the gantry
/// crane on the ground at the middle of its span.
struct StandardPrototypes {
  PrototypeId igv = 0;
  PrototypeId truck = 0;
  PrototypeId container_20ft = 0;
  PrototypeId container_40ft = 0;
  PrototypeId gantry_crane = 0;
};

StandardPrototypes registerStandardPrototypes(PortScene& scene, const VehicleBody& body,
                                              const WorldLayout& layout);

}  // namespace duloc::sim
