// The quay: crane rails along the edge, bollards, and the ship-to-shore cranes standing on the
// rails.
#include <stdexcept>
#include <string>

#include "world_builders.hpp"
#include "world_placement.hpp"

namespace duloc::sim::detail {
namespace {

constexpr double kRailEndMargin = 5.0;  ///< rails stop this far inside the fences [m]

void addRails(World& world) {
  const WorldLayout& layout = world.layout;
  const double x_start = layout.fence_inset + kRailEndMargin;
  const double x_end = layout.size_x - layout.fence_inset - kRailEndMargin;
  for (const double y : {layout.quay_rail_sea_y, layout.quay_rail_sea_y + layout.quay_rail_gauge}) {
    // Rails stand 5 cm proud of the concrete: a faint but repeatable line for the LiDAR.
    constexpr double kWidth = 0.3;
    constexpr double kHeight = 0.05;
    const Eigen::Vector2d start(x_start, y);
    const Eigen::Vector2d end(x_end, y);
    const std::uint32_t id =
        world.addObject(ObjectKind::kCraneRail,
                        segmentedLine(world.terrain, start, end, 4.0, kWidth, kHeight, 0.2));
    world.rails.push_back({id, start, end, kWidth, kHeight});
  }
}

void addBollards(World& world) {
  const WorldLayout& layout = world.layout;
  for (double x = layout.fence_inset + 10.0; x < layout.size_x - layout.fence_inset - 5.0;
       x += layout.bollard_spacing) {
    const double y = 1.2;
    const double ground = world.terrain.height(x, y);
    world.addObject(ObjectKind::kBollard,
                    {cylinderShape(Eigen::Vector3d(x, y, ground + 0.5 * (0.7 - kFoundationDepth)),
                                   0.5, 0.7 + kFoundationDepth)});
  }
}

void addQuayCranes(World& world, Random& random) {
  const WorldLayout& layout = world.layout;
  const double y_mid = layout.quay_rail_sea_y + 0.5 * layout.quay_rail_gauge;
  CraneTrack track;
  track.kind = ObjectKind::kQuayCrane;
  track.start = Eigen::Vector2d(layout.fence_inset + kRailEndMargin, y_mid);
  track.end = Eigen::Vector2d(layout.size_x - layout.fence_inset - kRailEndMargin, y_mid);
  std::vector<double> placed;
  for (int i = 0; i < layout.quay_cranes; ++i) {
    bool found = false;
    for (int attempt = 0; attempt < 2000 && !found; ++attempt) {
      const double s = random.uniform(0.0, track.length());
      if (quayCranePositionValid(world, track, s, placed)) {
        placed.push_back(s);
        found = true;
      }
    }
    if (!found) {
      throw std::invalid_argument("world layout: quay_cranes " +
                                  std::to_string(layout.quay_cranes) + " do not fit on a " +
                                  std::to_string(track.length()) + " m rail");
    }
  }
  for (const double s : placed) {
    track.position = s;
    track.object_id = world.addObject(ObjectKind::kQuayCrane, craneShapes(world, track));
    world.cranes.push_back(track);
  }
}

}  // namespace

void addQuay(World& world, Random& random) {
  addRails(world);
  addBollards(world);
  addQuayCranes(world, random);
}

}  // namespace duloc::sim::detail
