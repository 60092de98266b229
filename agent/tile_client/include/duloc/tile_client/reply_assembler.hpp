// A tile reply's chunks put back together: the map server sends each tile as ~60 KB TileReply
// samples of one request, in order, from one participant. Only a whole reply is handed on; a run
// that cannot complete is dropped and counted: a chunk lost (a full writer history), the request
// answered again from chunk 0 (a restarted server answering the durable request), too many runs
// open, or its server replaced mid-reply (a manifest from another participant: one map server
// per domain). Not thread-safe: the transport's listener calls it under its lock.
#pragma once

#include <duloc/wire/gen/map_service.h>

#include <cstdint>
#include <fastdds/rtps/common/GuidPrefix_t.hpp>
#include <map>
#include <optional>
#include <string>

#include "duloc/common/logger.hpp"
#include "duloc/tile_client/tile_transport.hpp"

namespace duloc::tile_client {

using ServerPrefix = eprosima::fastrtps::rtps::GuidPrefix_t;  ///< a server's participant

class ReplyAssembler {
 public:
  static constexpr std::size_t kMaxOpen = 64;  ///< runs in progress at once
  static constexpr std::uint64_t kMaxTileBytes = 1ull
                                                 << 30;  ///< a larger announced tile is refused

  explicit ReplyAssembler(const Logger& logger = {}) : logger_(logger) {}

  /// One chunk from `server`'s reply writer; the response once its last chunk is in.
  std::optional<TileResponse> add(const msg::TileReply& chunk, const ServerPrefix& server);
  /// A manifest from `server`: the runs of any other server are dropped.
  void onManifestFrom(const ServerPrefix& server);

  std::size_t open() const { return open_.size(); }
  /// Runs dropped incomplete since the start.
  std::uint64_t dropped() const { return dropped_; }

 private:
  struct Run {
    TileResponse response;
    std::uint32_t next_chunk = 0;
    std::uint32_t chunk_count = 0;
    std::uint64_t total_bytes = 0;
    ServerPrefix server;
  };
  using Runs = std::map<std::uint64_t, Run>;  ///< by request id; ids grow: begin() is the oldest

  static Run start(const msg::TileReply& chunk, const ServerPrefix& server);
  void drop(Runs::iterator it, const std::string& why);

  Runs open_;
  std::uint64_t dropped_ = 0;
  Logger logger_;
};

}  // namespace duloc::tile_client
