// The fleet writers' DDS liveliness (see liveliness_book.hpp).
#include "liveliness_book.hpp"

namespace duloc::monitor::detail {

std::optional<LivelinessBook::Moved> LivelinessBook::onChange(
    const LivelinessReport& change, const std::map<std::string, VehicleTrack>& vehicles) {
  if (change.endpoint == 0) return std::nullopt;
  const VehicleTrack* owner = nullptr;
  for (const auto& [id, track] : vehicles) {
    if (track.pose_endpoint == change.endpoint || track.health_endpoint == change.endpoint) {
      owner = &track;
    }
  }
  const WriterLiveliness before = owner ? of(*owner) : WriterLiveliness::kUnknown;
  if (change.alive || owner != nullptr) {
    alive_[change.endpoint] = change.alive;
  } else {
    alive_.erase(change.endpoint);  // lost, and no vehicle's: nothing to remember
  }
  if (owner == nullptr || of(*owner) == before) return std::nullopt;
  return Moved{owner->id, of(*owner)};
}

void LivelinessBook::link(std::uint64_t& slot, std::uint64_t endpoint) {
  if (endpoint == 0 || endpoint == slot) return;
  const auto old = alive_.find(slot);
  if (old != alive_.end() && !old->second) alive_.erase(old);
  slot = endpoint;
}

WriterLiveliness LivelinessBook::of(const VehicleTrack& track) const {
  bool known = false;
  for (const std::uint64_t endpoint : {track.pose_endpoint, track.health_endpoint}) {
    const auto it = endpoint == 0 ? alive_.end() : alive_.find(endpoint);
    if (it == alive_.end()) continue;
    if (it->second) return WriterLiveliness::kAlive;
    known = true;
  }
  return known ? WriterLiveliness::kLost : WriterLiveliness::kUnknown;
}

void LivelinessBook::forget(const VehicleTrack& track) {
  alive_.erase(track.pose_endpoint);
  alive_.erase(track.health_endpoint);
}

}  // namespace duloc::monitor::detail
