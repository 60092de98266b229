// TileTransport over DDS: reads the map server's durable manifest, writes tile requests and
// receives the replies routed to this participant (map_service/reply_filter.hpp). Run the map
// server in another process, or turn Fast DDS's intra-process delivery off: with 2.9's
// intra-process delivery a client in the server's process now and then missed its replies.
#pragma once

#include <memory>
#include <string>

#include "duloc/common/logger.hpp"
#include "duloc/tile_client/tile_transport.hpp"
#include "duloc/wire/map_participant.hpp"

namespace duloc::tile_client {

class DdsTileTransport final : public TileTransport {
 public:
  /// `client_id` goes into every request (e.g. "IGV07"); throws naming the DDS entity at fault.
  DdsTileTransport(const wire::MapParticipantConfig& participant, std::string client_id,
                   const Logger& logger = {});
  /// On a participant shared with other topics (the agent's fleet topics): one participant per
  /// vehicle, one discovery. The transport deletes its own entities, the last owner the
  /// participant.
  DdsTileTransport(std::shared_ptr<wire::MapParticipant> participant, std::string client_id,
                   const Logger& logger = {});
  ~DdsTileTransport() override;

  void start(CatalogHandler on_catalog, ResponseHandler on_response) override;
  void stop() override;
  bool ready() const override;
  bool send(std::uint64_t request_id, const std::string& map_id, const std::string& name,
            std::uint64_t version) override;
  std::string describe() const override;
  std::uint64_t incompleteReplies() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace duloc::tile_client
