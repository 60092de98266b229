// What differs on a drive day from the survey: container stacks added, removed or moved, and
// cranes standing elsewhere on their rails. Static structure never changes.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "duloc/sim/world/world.hpp"

namespace duloc::sim {

enum class SlotChangeType : std::uint8_t { kAdded, kRemoved, kMovedOut, kMovedIn };
std::string_view slotChangeName(SlotChangeType type);

struct SlotChange {
  std::uint32_t slot = 0;
  SlotChangeType type = SlotChangeType::kAdded;
  std::uint32_t object_id = 0;  ///< the stack added, removed or moved
};

struct DayChanges {
  double changed_fraction = 0.0;
  std::uint64_t day_seed = 0;
  std::vector<SlotChange> slot_changes;         ///< one per changed slot (a move changes two)
  std::vector<std::uint32_t> added_ids;         ///< new stacks
  std::vector<std::uint32_t> removed_ids;       ///< stacks gone from the world
  std::vector<std::uint32_t> moved_ids;         ///< stacks in another slot, cranes elsewhere on their rail
  std::vector<std::uint32_t> changed_ids;       ///< every object now flagged `changed` (sorted)
};

/// Changes exactly round(changed_fraction * slots) slots (a move counts its two slots) and moves
/// every crane along its rail; resets `changed` flags first, so changes are relative to `world`
/// as given. Deterministic in (world seed, day_seed). Throws std::invalid_argument if the
/// fraction is outside [0, 1].
DayChanges applyDayChanges(World& world, double changed_fraction, std::uint64_t day_seed);

}  // namespace duloc::sim
