// DDS side of the tile client (see dds_tile_transport.hpp).
#include "duloc/tile_client/dds_tile_transport.hpp"

#include <duloc/wire/gen/map_service.h>

#include <atomic>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <mutex>
#include <utility>

#include "duloc/tile_client/reply_assembler.hpp"
#include "duloc/wire/catalog_msgs.hpp"
#include "duloc/wire/map_topics.hpp"

namespace duloc::tile_client {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

// Fast DDS listener bases have no virtual destructor; this one is final and held by value.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"

class Listener final : public dds::DataReaderListener, public dds::DataWriterListener {
 public:
  Listener(std::string client_id, const Logger& logger)
      : client_id_(std::move(client_id)), logger_(logger) {}

  void setHandlers(CatalogHandler on_catalog, ResponseHandler on_response) {
    std::lock_guard<std::mutex> lock(mutex_);
    on_catalog_ = std::move(on_catalog);
    on_response_ = std::move(on_response);
  }

  void on_data_available(dds::DataReader* reader) override {
    std::lock_guard<std::mutex> lock(mutex_);
    // By topic, not by reader pointer: the durable manifest can arrive inside create_datareader.
    if (reader->get_topicdescription()->get_name() == wire::kManifestTopic) {
      takeManifests(reader);
    } else {
      takeReplies(reader);
    }
  }

  void on_subscription_matched(dds::DataReader* reader,
                               const dds::SubscriptionMatchedStatus& status) override {
    if (reader->get_topicdescription()->get_name() == wire::kManifestTopic) return;
    reply_writers_matched = status.current_count;
    logger_.debug("reply reader: {} server writer(s) matched", status.current_count);
  }

  void on_publication_matched(dds::DataWriter* /*writer*/,
                              const dds::PublicationMatchedStatus& status) override {
    request_readers_matched = status.current_count;
    logger_.debug("request writer: {} server reader(s) matched", status.current_count);
  }

  std::atomic<int> reply_writers_matched{0};
  std::atomic<int> request_readers_matched{0};
  std::atomic<std::uint64_t> incomplete_replies{0};

 private:
  void takeManifests(dds::DataReader* reader) {
    msg::TileManifest manifest;
    dds::SampleInfo info;
    while (reader->take_next_sample(&manifest, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || !on_catalog_) continue;
      assembler_.onManifestFrom(info.sample_identity.writer_guid().guidPrefix);
      incomplete_replies = assembler_.dropped();
      on_catalog_(wire::fromMsg(manifest));
    }
  }

  void takeReplies(dds::DataReader* reader) {
    msg::TileReply reply;
    dds::SampleInfo info;
    while (reader->take_next_sample(&reply, &info) == ReturnCode_t::RETCODE_OK) {
      // Routing already filtered by participant; the client id guards against a mis-set filter.
      if (!info.valid_data || reply.client_id() != client_id_ || !on_response_) continue;
      auto complete = assembler_.add(reply, info.sample_identity.writer_guid().guidPrefix);
      incomplete_replies = assembler_.dropped();
      if (complete) on_response_(std::move(*complete));
    }
  }

  std::string client_id_;
  Logger logger_;
  std::mutex mutex_;  ///< handlers are (re)set and called under it, so stop() can fence them
  ReplyAssembler assembler_{logger_};  ///< under mutex_
  CatalogHandler on_catalog_;
  ResponseHandler on_response_;
};

#pragma GCC diagnostic pop

/// Fast DDS 2.9 hands out an endpoint's publisher / subscriber as const only, though deleting the
/// endpoint needs it.
template <typename Entity>
Entity* mutable_of(const Entity* entity) {
  return const_cast<Entity*>(entity);
}

}  // namespace

struct DdsTileTransport::Impl {
  Impl(std::shared_ptr<wire::MapParticipant> shared, std::string id, const Logger& log)
      : client_id(std::move(id)),
        logger(log),
        listener(client_id, log),
        participant(std::move(shared)) {
    request_writer = participant->createWriter(wire::Endpoint::kRequestWriter, &listener);
    reply_reader = participant->createReader(wire::Endpoint::kReplyReader, &listener);
    describe = "dds:domain " + std::to_string(participant->participant()->get_domain_id()) + " (" +
               participant->qosSource() + ")";
  }

  ~Impl() {
    // The participant may outlive this transport: its entities must not outlive the listener.
    for (dds::DataReader* reader : {reply_reader, manifest_reader}) {
      if (reader != nullptr) mutable_of(reader->get_subscriber())->delete_datareader(reader);
    }
    mutable_of(request_writer->get_publisher())->delete_datawriter(request_writer);
  }

  std::string client_id;
  Logger logger;
  Listener listener;  // declared before participant: outlives the entities using it
  std::shared_ptr<wire::MapParticipant> participant;
  dds::DataWriter* request_writer = nullptr;
  dds::DataReader* reply_reader = nullptr;
  dds::DataReader* manifest_reader = nullptr;
  std::string describe;
  std::mutex send_mutex;
};

DdsTileTransport::DdsTileTransport(const wire::MapParticipantConfig& participant,
                                   std::string client_id, const Logger& logger)
    : impl_(std::make_unique<Impl>(std::make_shared<wire::MapParticipant>(participant, logger),
                                   std::move(client_id), logger)) {}

DdsTileTransport::DdsTileTransport(std::shared_ptr<wire::MapParticipant> participant,
                                   std::string client_id, const Logger& logger)
    : impl_(std::make_unique<Impl>(std::move(participant), std::move(client_id), logger)) {}

DdsTileTransport::~DdsTileTransport() { stop(); }

void DdsTileTransport::start(CatalogHandler on_catalog, ResponseHandler on_response) {
  impl_->listener.setHandlers(std::move(on_catalog), std::move(on_response));
  if (impl_->manifest_reader == nullptr) {
    // Created after the handlers are set: the durable manifest arrives right at creation.
    impl_->manifest_reader =
        impl_->participant->createReader(wire::Endpoint::kManifestReader, &impl_->listener);
  }
}

void DdsTileTransport::stop() { impl_->listener.setHandlers({}, {}); }

bool DdsTileTransport::ready() const {
  return impl_->listener.request_readers_matched > 0 && impl_->listener.reply_writers_matched > 0;
}

bool DdsTileTransport::send(std::uint64_t request_id, const std::string& map_id,
                            const std::string& name, std::uint64_t version) {
  msg::TileRequest request;
  request.request_id(request_id);
  request.client_id(impl_->client_id);
  request.map_id(map_id);
  request.tile_id(name);
  request.version(version);
  std::lock_guard<std::mutex> lock(impl_->send_mutex);
  return impl_->request_writer->write(&request);
}

std::string DdsTileTransport::describe() const { return impl_->describe; }

std::uint64_t DdsTileTransport::incompleteReplies() const {
  return impl_->listener.incomplete_replies;
}

}  // namespace duloc::tile_client
