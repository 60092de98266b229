// Day changes: container slots toggled or stacks moved (exactly the requested count), cranes
// moved along their rails; everything else left as it was.
#include "duloc/sim/world/day_changes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "duloc/common/enum_names.hpp"
#include "seeded_random.hpp"
#include "world_builders.hpp"
#include "world_placement.hpp"

namespace duloc::sim {
namespace {

constexpr double kMoveShare = 0.4;  ///< share of operations that move a stack (when possible)
constexpr double kMinCraneDisplacement =
    5.0;  ///< a crane moved for the day stands at least this far away [m]

/// Slots not yet changed today, split by whether they hold a stack; drawn from in random order.
struct SlotPools {
  std::vector<std::uint32_t> occupied;
  std::vector<std::uint32_t> empty;

  static std::uint32_t take(std::vector<std::uint32_t>& pool, detail::Random& random) {
    const std::size_t i = random.index(pool.size());
    const std::uint32_t slot = pool[i];
    pool[i] = pool.back();
    pool.pop_back();
    return slot;
  }
};

void placeStack(World& world, ContainerSlot& slot, ContainerType type, int tiers,
                std::uint32_t object_id, std::uint64_t seed) {
  slot.container = type;
  slot.tiers = tiers;
  slot.object_id = object_id;
  WorldObject* object = world.find(object_id);
  object->shapes = detail::stackShapes(world.terrain, slot, type, tiers, seed);
  object->changed = true;
}

void clearSlot(ContainerSlot& slot) {
  slot.object_id = 0;
  slot.tiers = 0;
}

void addStack(World& world, ContainerSlot& slot, detail::Random& random, DayChanges& changes) {
  const WorldLayout& layout = world.layout;
  const ContainerType type =
      random.chance(layout.share_40ft) ? ContainerType::k40ft : ContainerType::k20ft;
  const int tiers = random.uniformInt(1, layout.max_tiers);
  const std::uint32_t id = world.addObject(ObjectKind::kContainerStack, {});
  placeStack(world, slot, type, tiers, id, detail::mixSeeds(changes.day_seed, slot.index));
  changes.added_ids.push_back(id);
  changes.slot_changes.push_back(
      {slot.index, SlotChangeType::kAdded, id, 0, Eigen::Vector2d::Zero()});
}

void removeStack(World& world, ContainerSlot& slot, DayChanges& changes) {
  const std::uint32_t id = slot.object_id;
  const int tiers = slot.tiers;
  world.removeObject(id);
  clearSlot(slot);
  changes.removed_ids.push_back(id);
  changes.slot_changes.push_back(
      {slot.index, SlotChangeType::kRemoved, id, tiers, Eigen::Vector2d::Zero()});
}

void moveStack(World& world, ContainerSlot& from, ContainerSlot& to, DayChanges& changes) {
  const std::uint32_t id = from.object_id;
  const int tiers = from.tiers;
  placeStack(world, to, from.container, from.tiers, id,
             detail::mixSeeds(changes.day_seed, to.index));
  clearSlot(from);
  changes.moved_ids.push_back(id);
  changes.slot_changes.push_back(
      {from.index, SlotChangeType::kMovedOut, id, tiers, Eigen::Vector2d::Zero()});
  changes.slot_changes.push_back(
      {to.index, SlotChangeType::kMovedIn, id, 0, Eigen::Vector2d::Zero()});
}

/// The top container set on (below max_tiers, and always on a single one) or lifted off.
void changeTier(World& world, ContainerSlot& slot, detail::Random& random, DayChanges& changes) {
  const int before = slot.tiers;
  const bool add = before == 1 || (before < world.layout.max_tiers && random.chance(0.5));
  placeStack(world, slot, slot.container, before + (add ? 1 : -1), slot.object_id,
             detail::mixSeeds(changes.day_seed, slot.index));
  changes.slot_changes.push_back({slot.index,
                                  add ? SlotChangeType::kTierAdded : SlotChangeType::kTierRemoved,
                                  slot.object_id, before, Eigen::Vector2d::Zero()});
}

/// The stack moved by min..max_shift_m along the slot (either way) and up to max_across_m across.
void shiftStack(World& world, const ContainerSlot& slot, const AgeingMix& mix,
                detail::Random& random, DayChanges& changes) {
  const Eigen::Vector2d along(std::cos(slot.yaw), std::sin(slot.yaw));
  const Eigen::Vector2d across(-along.y(), along.x());
  const double across_m = random.uniform(-mix.max_across_m, mix.max_across_m);
  const double size =
      random.uniform(std::max(mix.min_shift_m, std::abs(across_m)), mix.max_shift_m);
  const double along_m =
      (random.chance(0.5) ? 1.0 : -1.0) * std::sqrt(size * size - across_m * across_m);
  const Eigen::Vector2d shift = along_m * along + across_m * across;
  // The same containers, set down elsewhere (the grade changes their height by a few mm at most).
  WorldObject* object = world.find(slot.object_id);
  for (Shape& shape : object->shapes) shape.centre.head<2>() += shift;
  object->changed = true;
  changes.slot_changes.push_back(
      {slot.index, SlotChangeType::kShifted, slot.object_id, slot.tiers, shift});
}

SlotPools slotPools(const World& world) {
  SlotPools pools;
  for (const ContainerSlot& slot : world.slots)
    (slot.object_id != 0 ? pools.occupied : pools.empty).push_back(slot.index);
  return pools;
}

/// Tier changes and shifts on stacks not yet changed today; returns how many slots it changed.
std::size_t ageStacks(World& world, std::size_t count, const AgeingMix& mix, SlotPools& pools,
                      detail::Random& random, DayChanges& changes) {
  const auto tiers =
      static_cast<std::size_t>(std::llround(mix.tier_share * static_cast<double>(count)));
  const auto shifts =
      static_cast<std::size_t>(std::llround(mix.shift_share * static_cast<double>(count)));
  std::size_t done = 0;
  for (std::size_t i = 0; i < tiers + shifts && !pools.occupied.empty(); ++i, ++done) {
    ContainerSlot& slot = world.slots[SlotPools::take(pools.occupied, random)];
    if (i < tiers) {
      changeTier(world, slot, random, changes);
    } else {
      shiftStack(world, slot, mix, random, changes);
    }
  }
  return done;
}

void changeSlots(World& world, std::size_t count, SlotPools& pools, detail::Random& random,
                 DayChanges& changes) {
  std::size_t remaining = count;
  while (remaining > 0) {
    const bool can_move = remaining >= 2 && !pools.occupied.empty() && !pools.empty.empty();
    if (can_move && random.chance(kMoveShare)) {
      ContainerSlot& from = world.slots[SlotPools::take(pools.occupied, random)];
      ContainerSlot& to = world.slots[SlotPools::take(pools.empty, random)];
      moveStack(world, from, to, changes);
      remaining -= 2;
      continue;
    }
    // Any unchanged slot can be toggled on its own, so the count is always reached exactly.
    const std::size_t total = pools.occupied.size() + pools.empty.size();
    if (random.index(total) < pools.occupied.size()) {
      removeStack(world, world.slots[SlotPools::take(pools.occupied, random)], changes);
    } else {
      addStack(world, world.slots[SlotPools::take(pools.empty, random)], random, changes);
    }
    --remaining;
  }
}

void moveCranes(World& world, detail::Random& random, DayChanges& changes) {
  std::vector<double> quay_placed;
  for (CraneTrack& track : world.cranes) {
    const bool quay = track.kind == ObjectKind::kQuayCrane;
    double best = track.position;
    for (int attempt = 0; attempt < 2000; ++attempt) {
      const double s = random.uniform(0.0, track.length());
      if (quay && !detail::quayCranePositionValid(world, track, s, quay_placed)) continue;
      best = s;
      if (std::abs(s - track.position) >= kMinCraneDisplacement) break;
    }
    track.position = best;
    if (quay) quay_placed.push_back(best);
    WorldObject* object = world.find(track.object_id);
    object->shapes = detail::craneShapes(world, track);
    object->changed = true;
    changes.moved_ids.push_back(track.object_id);
  }
}

/// Ships sail from and arrive at berths, on a stream of their own (the slot changes stay as
/// without ships).
void turnOverShips(World& world, double turnover, detail::Random& random, DayChanges& changes) {
  for (std::size_t i = 0; i < world.berths.size(); ++i) {
    Berth& berth = world.berths[i];
    if (!random.chance(turnover)) continue;
    ShipChange change;
    change.berth = static_cast<int>(i);
    if (berth.ship.object_id != 0) {
      change.object_id = berth.ship.object_id;
      change.footprint = berth.ship.footprint;
      world.removeObject(berth.ship.object_id);
      changes.removed_ids.push_back(berth.ship.object_id);
      berth.ship = Ship{};
    } else {
      berth.ship = detail::drawShip(world, berth, random);
      berth.ship.object_id =
          world.addObject(ObjectKind::kShip, detail::shipShapes(world, berth.ship));
      world.find(berth.ship.object_id)->changed = true;
      change.arrived = true;
      change.object_id = berth.ship.object_id;
      change.footprint = berth.ship.footprint;
      changes.added_ids.push_back(berth.ship.object_id);
    }
    changes.ship_changes.push_back(change);
  }
}

}  // namespace

std::string_view slotChangeName(SlotChangeType type) {
  static constexpr std::array<const char*, 7> kNames = {
      "added", "removed", "moved_out", "moved_in", "tier_added", "tier_removed", "shifted"};
  static_assert(kNames.size() == enumCount(SlotChangeType::kShifted));
  return enumName(type, kNames, "added");
}

std::string_view slotChangeKind(SlotChangeType type) {
  switch (type) {
    case SlotChangeType::kTierAdded:
    case SlotChangeType::kTierRemoved:
      return "tier";
    case SlotChangeType::kShifted:
      return "shift";
    default:
      return "stack";
  }
}

DayChanges applyDayChanges(World& world, double changed_fraction, std::uint64_t day_seed,
                           const AgeingMix& mix) {
  if (!(changed_fraction >= 0.0 && changed_fraction <= 1.0)) {
    throw std::invalid_argument("applyDayChanges: changed_fraction " +
                                std::to_string(changed_fraction) + " is outside [0, 1]");
  }
  if (mix.enabled && !(mix.tier_share >= 0.0 && mix.shift_share >= 0.0 &&
                       mix.tier_share + mix.shift_share <= 1.0 && mix.min_shift_m >= 0.0 &&
                       mix.max_shift_m >= mix.min_shift_m && mix.max_across_m >= 0.0 &&
                       mix.max_across_m <= mix.max_shift_m && mix.ship_turnover >= 0.0 &&
                       mix.ship_turnover <= 1.0)) {
    throw std::invalid_argument(
        "applyDayChanges: AgeingMix tier_share " + std::to_string(mix.tier_share) +
        " + shift_share " + std::to_string(mix.shift_share) +
        " must lie in [0, 1] and 0 <= min_shift_m <= max_shift_m, max_across_m <= max_shift_m");
  }
  DayChanges changes;
  changes.changed_fraction = changed_fraction;
  changes.day_seed = day_seed;
  changes.mix = mix;
  for (WorldObject& object : world.objects) object.changed = false;
  detail::Random random(detail::mixSeeds(world.seed, day_seed));
  const auto count = static_cast<std::size_t>(
      std::llround(changed_fraction * static_cast<double>(world.slots.size())));
  SlotPools pools = slotPools(world);
  const std::size_t aged = mix.enabled ? ageStacks(world, count, mix, pools, random, changes) : 0;
  changeSlots(world, count - aged, pools, random, changes);
  moveCranes(world, random, changes);
  if (mix.enabled) {
    detail::Random ship_random(detail::mixSeeds(detail::mixSeeds(world.seed, day_seed), 0x5417));
    turnOverShips(world, mix.ship_turnover, ship_random, changes);
  }
  for (const WorldObject& object : world.objects) {
    if (object.changed) changes.changed_ids.push_back(object.id);
  }
  return changes;
}

}  // namespace duloc::sim
