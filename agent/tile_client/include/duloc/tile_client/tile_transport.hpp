// How a tile client talks to a tile source: the DDS map server (DdsTileTransport) or a local
// tile directory (DirTileTransport). Handlers run on the transport's own threads, never inside
// send(), so a client may hold its lock while sending.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "duloc/map_tiles/tile_catalog.hpp"

namespace duloc::tile_client {

/// The wire's TileStatus, same values (src/reply_status.cpp checks them).
enum class ReplyStatus { kOk, kNotFound, kBadRequest, kUnavailable };

/// "OK", "NOT_FOUND", ...: the wire's names (wire::toString of the TileStatus).
const char* toString(ReplyStatus status);

struct TileResponse {
  std::uint64_t request_id = 0;
  ReplyStatus status = ReplyStatus::kOk;
  std::string map_id;
  std::string name;
  std::uint64_t version = 0;
  std::string sha256;  ///< what the source says the file hashes to
  std::string message;
  std::string source;  ///< "dds:<server id>" or "dir:<path>"
  std::vector<std::uint8_t> data;
};

using CatalogHandler = std::function<void(map_tiles::TileCatalog)>;
using ResponseHandler = std::function<void(TileResponse)>;

class TileTransport {
 public:
  virtual ~TileTransport() = default;
  /// Starts delivering manifests and responses to the handlers (which must outlive stop()).
  virtual void start(CatalogHandler on_catalog, ResponseHandler on_response) = 0;
  /// Stops delivery; no handler runs after it returns.
  virtual void stop() = 0;
  /// True when a request sent now can reach a server.
  virtual bool ready() const = 0;
  /// Sends one request (version 0: the latest); false when it could not be sent.
  virtual bool send(std::uint64_t request_id, const std::string& map_id, const std::string& name,
                    std::uint64_t version) = 0;
  virtual std::string describe() const = 0;
  /// Replies dropped half received, never handed on (a server gone mid-reply, a lost chunk);
  /// 0 for a transport whose replies always arrive whole.
  virtual std::uint64_t incompleteReplies() const { return 0; }
};

}  // namespace duloc::tile_client
