// Ships at the quay: a hull seaward of the quay edge (y < 0) with containers on deck and a tall
// deckhouse near one end. Dimensions span feeder to post-Panamax container ships (length
// 150-300 m, beam ~ length / 7, 20-48 m); the deck stands 4-9 m above the quay, the deckhouse
// 20-30 m above the deck.
#include <algorithm>
#include <cmath>

#include "world_builders.hpp"

namespace duloc::sim::detail {
namespace {

constexpr double kFenderGap = 2.5;      ///< hull side to the quay edge [m]
constexpr double kDraughtBelow = 12.0;  ///< hull modelled this far below the quay's ground [m]
constexpr double kTierHeight = 2.6;     ///< one container tier [m]
constexpr double kHouseLength = 14.0;   ///< deckhouse along the ship [m]
constexpr double kQuayEndMargin = 6.0;  ///< berths stop this far inside the fences [m]

}  // namespace

Ship drawShip(const World& world, const Berth& berth, Random& random) {
  const double room = berth.x_end - berth.x_start;
  Ship ship;
  ship.length = std::min(random.uniform(150.0, 300.0), 0.92 * room);
  ship.beam = std::clamp(ship.length / 7.0, 20.0, 48.0);
  ship.x_start = berth.x_start + random.uniform(0.0, room - ship.length);
  ship.hull_top = random.uniform(4.0, 9.0);
  ship.deck_load = kTierHeight * random.uniformInt(0, 6);
  ship.house_height = random.uniform(20.0, 30.0);
  ship.house_at_start = random.chance(0.5);
  ship.footprint = Eigen::AlignedBox2d(Eigen::Vector2d(ship.x_start, -kFenderGap - ship.beam),
                                       Eigen::Vector2d(ship.x_start + ship.length, -kFenderGap));
  (void)world;
  return ship;
}

std::vector<Shape> shipShapes(const World& world, const Ship& ship) {
  const Eigen::Vector2d centre = ship.footprint.center();
  const double ground = world.terrain.height(centre.x(), 0.0);
  const double deck = ground + ship.hull_top;
  std::vector<Shape> shapes;
  const double hull_height = ship.hull_top + kDraughtBelow;
  shapes.push_back(boxShape(Eigen::Vector3d(centre.x(), centre.y(), deck - 0.5 * hull_height),
                            Eigen::Vector3d(ship.length, ship.beam, hull_height)));
  const double house_x =
      ship.house_at_start ? ship.x_start + 0.12 * ship.length : ship.x_start + 0.88 * ship.length;
  shapes.push_back(boxShape(Eigen::Vector3d(house_x, centre.y(), deck + 0.5 * ship.house_height),
                            Eigen::Vector3d(kHouseLength, 0.8 * ship.beam, ship.house_height)));
  if (ship.deck_load > 0.0) {
    // Containers on deck between the forecastle and the deckhouse.
    const double from = ship.x_start + (ship.house_at_start ? 0.2 : 0.08) * ship.length;
    const double to = ship.x_start + (ship.house_at_start ? 0.92 : 0.8) * ship.length;
    shapes.push_back(
        boxShape(Eigen::Vector3d(0.5 * (from + to), centre.y(), deck + 0.5 * ship.deck_load),
                 Eigen::Vector3d(to - from, 0.9 * ship.beam, ship.deck_load)));
  }
  return shapes;
}

void addBerths(World& world, double berth_length, double occupancy, Random& random) {
  const double x0 = world.layout.fence_inset + kQuayEndMargin;
  const double x1 = world.layout.size_x - world.layout.fence_inset - kQuayEndMargin;
  const int count = std::max(1, static_cast<int>(std::floor((x1 - x0) / berth_length)));
  const double length = (x1 - x0) / count;
  std::vector<bool> occupied;
  for (int i = 0; i < count; ++i) occupied.push_back(random.chance(occupancy));
  if (count >= 2 && std::all_of(occupied.begin(), occupied.end(), [](bool b) { return b; })) {
    occupied[random.index(occupied.size())] = false;  // a quay stretch with nothing moored
  }
  for (int i = 0; i < count; ++i) {
    Berth berth{x0 + i * length, x0 + (i + 1) * length, {}};
    if (occupied[static_cast<std::size_t>(i)]) {
      berth.ship = drawShip(world, berth, random);
      berth.ship.object_id = world.addObject(ObjectKind::kShip, shipShapes(world, berth.ship));
    }
    world.berths.push_back(berth);
  }
}

}  // namespace duloc::sim::detail
