// generateWorld: the yard grid and lanes first, then quay, yard, lamp posts and land side.
#include "duloc/sim/world/world_generator.hpp"

#include "world_builders.hpp"

namespace duloc::sim {

World generateWorld(WorldPreset preset, std::uint64_t seed) {
  return generateWorld(presetLayout(preset), preset, seed);
}

World generateWorld(WorldPreset preset, std::uint64_t seed, const PortFeatures& features) {
  World world = generateWorld(presetLayout(preset), preset, seed);
  // Streams of their own: the rest of the world is drawn as without the features.
  if (features.open_areas) {
    detail::Random open_random(detail::mixSeeds(seed, 4));
    detail::openBlocks(world, features.open_block_share, open_random);
  }
  if (features.ships) {
    detail::Random ship_random(detail::mixSeeds(seed, 5));
    detail::addBerths(world, features.berth_length, features.berth_occupancy, ship_random);
  }
  return world;
}

World generateWorld(const WorldLayout& layout, WorldPreset preset, std::uint64_t seed) {
  const detail::YardGrid grid = detail::makeYardGrid(layout);
  const Eigen::AlignedBox2d bounds(Eigen::Vector2d::Zero(),
                                   Eigen::Vector2d(layout.size_x, layout.size_y));
  World world(preset, seed, layout, bounds, TerrainParams{}, detail::mixSeeds(seed, 0x7E44A1));
  world.lanes = detail::makeLanes(grid);
  // One stream per part: changing how one part draws leaves the others as they were.
  detail::Random quay_random(detail::mixSeeds(seed, 1));
  detail::Random yard_random(detail::mixSeeds(seed, 2));
  detail::Random land_random(detail::mixSeeds(seed, 3));
  detail::addQuay(world, quay_random);
  detail::addYard(world, grid, yard_random);
  detail::addLampPosts(world, grid);
  detail::addLandSide(world, grid, land_random);
  return world;
}

}  // namespace duloc::sim
