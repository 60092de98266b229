// The two world presets and their names.
#include "duloc/sim/world/world_layout.hpp"

#include <stdexcept>
#include <string>

namespace duloc::sim {

std::string_view presetName(WorldPreset preset) {
  switch (preset) {
    case WorldPreset::kPort:
      return "port";
    case WorldPreset::kYard:
      return "yard";
    case WorldPreset::kCustom:
      return "custom";
  }
  return "custom";
}

WorldPreset parsePreset(std::string_view name) {
  if (name == "port") return WorldPreset::kPort;
  if (name == "yard") return WorldPreset::kYard;
  if (name == "custom") return WorldPreset::kCustom;
  throw std::invalid_argument("unknown world preset '" + std::string(name) +
                              "' (expected port or yard)");
}

WorldLayout presetLayout(WorldPreset preset) {
  WorldLayout layout;  // the defaults are the yard
  if (preset == WorldPreset::kPort) {
    // The paper's port is 1538 m x 596 m; 7 x 10 blocks of 6 x 14 slots fill it with 24 m cross
    // aisles and 20 m aisles, quay and apron in front, offices and workshops behind.
    layout.size_x = 1540.0;
    layout.size_y = 600.0;
    layout.quay_cranes = 10;
    layout.block_columns = 7;
    layout.block_rows = 10;
    layout.bays = 14;
  }
  return layout;
}

}  // namespace duloc::sim
