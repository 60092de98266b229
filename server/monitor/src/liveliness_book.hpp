// The DDS liveliness of the fleet's writers as the model knows it (internal to the monitor core):
// per writer endpoint whether it is alive, whichever vehicle it turns out to publish. A change may
// come before the writer's first sample; an entry no vehicle uses is dropped once it is lost, and
// a vehicle's entries when it is forgotten or moves to another writer, so the book holds the live
// writers and the vehicles' own.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "duloc/monitor/reports.hpp"
#include "vehicle_track.hpp"

namespace duloc::monitor::detail {

class LivelinessBook {
 public:
  /// A vehicle whose liveliness a change moved, and where to.
  struct Moved {
    std::string vehicle_id;
    WriterLiveliness liveliness = WriterLiveliness::kUnknown;
  };
  /// Records the change of a writer, which may be one of `vehicles`' or no one's yet.
  std::optional<Moved> onChange(const LivelinessReport& change,
                                const std::map<std::string, VehicleTrack>& vehicles);
  /// Makes `endpoint` (0: unknown, nothing changes) the writer behind `slot` (a track's
  /// pose_endpoint or health_endpoint), dropping the entry of the writer it replaces.
  void link(std::uint64_t& slot, std::uint64_t endpoint);
  /// Alive when one of the track's writers is, lost when they are all known and none is.
  WriterLiveliness of(const VehicleTrack& track) const;
  /// The track's vehicle is gone: its writers' entries too.
  void forget(const VehicleTrack& track);
  std::size_t size() const { return alive_.size(); }

 private:
  std::map<std::uint64_t, bool> alive_;  ///< endpoint -> alive
};

}  // namespace duloc::monitor::detail
