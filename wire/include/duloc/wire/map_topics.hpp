// Names shared by the map server and its clients: DDS topics, the reply-routing content filter
// class, and the XML profile names of deploy/fastdds/duloc_profiles.xml.
#pragma once

namespace duloc::wire {

constexpr const char* kManifestTopic = "duloc/map/manifest";
constexpr const char* kRequestTopic = "duloc/map/tile_request";
constexpr const char* kReplyTopic = "duloc/map/tile_reply";

/// Class name under which both sides register ReplyRoutingFilterFactory; the server's
/// participant needs it too, or Fast DDS cannot filter on the writer side and every client would
/// receive every multi-megabyte reply only to drop it.
constexpr const char* kReplyFilterClass = "DULOC_REPLY_ROUTING";

/// Profile names in the XML file; a missing file or profile falls back to built-in QoS.
namespace profile {
constexpr const char* kParticipant = "duloc_map_participant";
constexpr const char* kManifestWriter = "duloc_manifest_writer";
constexpr const char* kManifestReader = "duloc_manifest_reader";
constexpr const char* kRequestWriter = "duloc_tile_request_writer";
constexpr const char* kRequestReader = "duloc_tile_request_reader";
constexpr const char* kReplyWriter = "duloc_tile_reply_writer";
constexpr const char* kReplyReader = "duloc_tile_reply_reader";
}  // namespace profile

}  // namespace duloc::wire
