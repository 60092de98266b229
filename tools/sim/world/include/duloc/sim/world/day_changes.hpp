// What differs on a drive day from the survey: container stacks added, removed or moved, and
// cranes standing elsewhere on their rails. Static structure never changes. With the port's
// ageing mix on, a share of the changed slots instead gets a tier more or less (the top container
// lifted off or set on) or has its stack shifted by decimetres, as straddle carriers leave them.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string_view>
#include <vector>

#include "duloc/sim/world/world.hpp"

namespace duloc::sim {

enum class SlotChangeType : std::uint8_t {
  kAdded,
  kRemoved,
  kMovedOut,
  kMovedIn,
  kTierAdded,
  kTierRemoved,
  kShifted
};
std::string_view slotChangeName(SlotChangeType type);
/// "stack" (added, removed, moved out or in), "tier" (tier added or removed) or "shift".
std::string_view slotChangeKind(SlotChangeType type);

struct SlotChange {
  std::uint32_t slot = 0;
  SlotChangeType type = SlotChangeType::kAdded;
  std::uint32_t object_id = 0;  ///< the stack added, removed, moved, re-tiered or shifted
  int tiers_before = 0;         ///< containers in the slot before the change
  Eigen::Vector2d shift =
      Eigen::Vector2d::Zero();  ///< kShifted: the stack's displacement in `map` [m]
};

/// How a port ages its yard between survey and drive day: shares of the changed slots by kind.
/// Off (the ideal world): every changed slot is a whole stack added, removed or moved.
struct AgeingMix {
  bool enabled = false;
  double tier_share = 0.3;   ///< slots whose stack gets a top container more or less [0..1]
  double shift_share = 0.2;  ///< slots whose stack is shifted [0..1]; the rest: whole stacks
  double min_shift_m = 0.1;  ///< [m]
  double max_shift_m = 0.5;  ///< [m]
  double max_across_m =
      0.1;  ///< across the slot, |shift| at most this (neighbours stand 0.4 m off) [m]
  /// Chance per berth that its ship has sailed, or that a ship has arrived at an empty one [0..1].
  double ship_turnover = 0.4;
};

/// A ship that sailed from or arrived at its berth since the survey: a large map change.
struct ShipChange {
  int berth = 0;
  bool arrived = false;           ///< false: sailed
  std::uint32_t object_id = 0;    ///< the ship
  Eigen::AlignedBox2d footprint;  ///< its hull [m]
};

struct DayChanges {
  double changed_fraction = 0.0;
  std::uint64_t day_seed = 0;
  AgeingMix mix;                           ///< as applied
  std::vector<SlotChange> slot_changes;    ///< one per changed slot (a move changes two)
  std::vector<ShipChange> ship_changes;    ///< with mix.enabled and berths in the world
  std::vector<std::uint32_t> added_ids;    ///< new stacks
  std::vector<std::uint32_t> removed_ids;  ///< stacks gone from the world
  std::vector<std::uint32_t> moved_ids;  ///< stacks in another slot, cranes elsewhere on their rail
  std::vector<std::uint32_t> changed_ids;  ///< every object now flagged `changed` (sorted)
};

/// Changes exactly round(changed_fraction * slots) slots (a move counts its two slots) and moves
/// every crane along its rail; resets `changed` flags first, so changes are relative to `world`
/// as given. With mix.enabled, round(tier_share * count) of them are tier changes and
/// round(shift_share * count) shifts (fewer only when too few stacks stand; whole-stack changes
/// make up the count). Deterministic in (world seed, day_seed). Throws std::invalid_argument if
/// the fraction or a share is outside [0, 1].
DayChanges applyDayChanges(World& world, double changed_fraction, std::uint64_t day_seed,
                           const AgeingMix& mix = AgeingMix{});

}  // namespace duloc::sim
