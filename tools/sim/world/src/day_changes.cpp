// Day changes: container slots toggled or stacks moved (exactly the requested count), cranes
// moved along their rails; everything else left as it was.
#include "duloc/sim/world/day_changes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "seeded_random.hpp"
#include "world_placement.hpp"

namespace duloc::sim {
namespace {

constexpr double kMoveShare = 0.4;          ///< share of operations that move a stack (when possible)
constexpr double kMinCraneDisplacement = 5.0;  ///< a crane moved for the day stands at least this far away [m]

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

void placeStack(World& world, ContainerSlot& slot, ContainerType type, int tiers, std::uint32_t object_id,
                std::uint64_t seed) {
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
  const ContainerType type = random.chance(layout.share_40ft) ? ContainerType::k40ft : ContainerType::k20ft;
  const int tiers = random.uniformInt(1, layout.max_tiers);
  const std::uint32_t id = world.addObject(ObjectKind::kContainerStack, {});
  placeStack(world, slot, type, tiers, id, detail::mixSeeds(changes.day_seed, slot.index));
  changes.added_ids.push_back(id);
  changes.slot_changes.push_back({slot.index, SlotChangeType::kAdded, id});
}

void removeStack(World& world, ContainerSlot& slot, DayChanges& changes) {
  const std::uint32_t id = slot.object_id;
  world.removeObject(id);
  clearSlot(slot);
  changes.removed_ids.push_back(id);
  changes.slot_changes.push_back({slot.index, SlotChangeType::kRemoved, id});
}

void moveStack(World& world, ContainerSlot& from, ContainerSlot& to, DayChanges& changes) {
  const std::uint32_t id = from.object_id;
  placeStack(world, to, from.container, from.tiers, id, detail::mixSeeds(changes.day_seed, to.index));
  clearSlot(from);
  changes.moved_ids.push_back(id);
  changes.slot_changes.push_back({from.index, SlotChangeType::kMovedOut, id});
  changes.slot_changes.push_back({to.index, SlotChangeType::kMovedIn, id});
}

void changeSlots(World& world, std::size_t count, detail::Random& random, DayChanges& changes) {
  SlotPools pools;
  for (const ContainerSlot& slot : world.slots) (slot.object_id != 0 ? pools.occupied : pools.empty).push_back(slot.index);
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

}  // namespace

std::string_view slotChangeName(SlotChangeType type) {
  switch (type) {
    case SlotChangeType::kAdded:
      return "added";
    case SlotChangeType::kRemoved:
      return "removed";
    case SlotChangeType::kMovedOut:
      return "moved_out";
    case SlotChangeType::kMovedIn:
      return "moved_in";
  }
  return "added";
}

DayChanges applyDayChanges(World& world, double changed_fraction, std::uint64_t day_seed) {
  if (!(changed_fraction >= 0.0 && changed_fraction <= 1.0)) {
    throw std::invalid_argument("applyDayChanges: changed_fraction " + std::to_string(changed_fraction) +
                                " is outside [0, 1]");
  }
  DayChanges changes;
  changes.changed_fraction = changed_fraction;
  changes.day_seed = day_seed;
  for (WorldObject& object : world.objects) object.changed = false;
  detail::Random random(detail::mixSeeds(world.seed, day_seed));
  const auto count = static_cast<std::size_t>(std::llround(changed_fraction * static_cast<double>(world.slots.size())));
  changeSlots(world, count, random, changes);
  moveCranes(world, random, changes);
  for (const WorldObject& object : world.objects) {
    if (object.changed) changes.changed_ids.push_back(object.id);
  }
  return changes;
}

}  // namespace duloc::sim
