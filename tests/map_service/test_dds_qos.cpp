// The Fast DDS XML profiles in deploy/fastdds and the built-in fallback QoS say the same thing,
// and a participant reports which of the two it runs on.
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <filesystem>

#include "duloc/common/dds_shm_cleanup.hpp"
#include "duloc/wire/dds_qos.hpp"
#include "duloc/wire/domain.hpp"
#include "duloc/wire/map_participant.hpp"
#include "map_service_support.hpp"

namespace duloc::wire {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

const std::string kProfiles = std::string(DULOC_SOURCE_DIR) + "/deploy/fastdds/duloc_profiles.xml";

class DdsQos : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(loadProfilesFile(kProfiles));
    participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(
        map_service::testing::testDomain(), builtinParticipantQos("qos-test"));
    ASSERT_NE(participant_, nullptr);
    publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  }
  void TearDown() override {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    process::removeDdsFiles({}, map_service::testing::testDomain());
  }
  dds::DomainParticipant* participant_ = nullptr;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
};

TEST_F(DdsQos, WriterProfilesMatchBuiltIn) {
  for (const auto endpoint :
       {Endpoint::kManifestWriter, Endpoint::kRequestWriter, Endpoint::kReplyWriter}) {
    dds::DataWriterQos xml;
    ASSERT_EQ(publisher_->get_datawriter_qos_from_profile(profileName(endpoint), xml),
              ReturnCode_t::RETCODE_OK)
        << profileName(endpoint);
    const dds::DataWriterQos built = builtinWriterQos(endpoint);
    SCOPED_TRACE(profileName(endpoint));
    EXPECT_EQ(xml.reliability().kind, built.reliability().kind);
    EXPECT_EQ(xml.durability().kind, built.durability().kind);
    EXPECT_EQ(xml.history().kind, built.history().kind);
    if (built.history().kind == dds::KEEP_LAST_HISTORY_QOS) {
      EXPECT_EQ(xml.history().depth, built.history().depth);
    }
    EXPECT_EQ(xml.resource_limits().max_samples, built.resource_limits().max_samples);
    EXPECT_EQ(xml.publish_mode().kind, built.publish_mode().kind);
    EXPECT_EQ(xml.lifespan().duration, built.lifespan().duration);
    EXPECT_EQ(xml.reliable_writer_qos().times.heartbeatPeriod,
              built.reliable_writer_qos().times.heartbeatPeriod);
    EXPECT_EQ(xml.reliability().max_blocking_time, built.reliability().max_blocking_time);
  }
}

TEST_F(DdsQos, ReaderProfilesMatchBuiltIn) {
  for (const auto endpoint :
       {Endpoint::kManifestReader, Endpoint::kRequestReader, Endpoint::kReplyReader}) {
    dds::DataReaderQos xml;
    ASSERT_EQ(subscriber_->get_datareader_qos_from_profile(profileName(endpoint), xml),
              ReturnCode_t::RETCODE_OK)
        << profileName(endpoint);
    const dds::DataReaderQos built = builtinReaderQos(endpoint);
    SCOPED_TRACE(profileName(endpoint));
    EXPECT_EQ(xml.reliability().kind, built.reliability().kind);
    EXPECT_EQ(xml.durability().kind, built.durability().kind);
    EXPECT_EQ(xml.history().kind, built.history().kind);
    EXPECT_EQ(xml.resource_limits().max_samples, built.resource_limits().max_samples);
    EXPECT_EQ(xml.lifespan().duration, built.lifespan().duration);
  }
}

TEST_F(DdsQos, ParticipantProfileUsesSharedMemoryAndBigUdpBuffers) {
  dds::DomainParticipantQos xml;
  ASSERT_EQ(dds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(
                "duloc_map_participant", xml),
            ReturnCode_t::RETCODE_OK);
  EXPECT_FALSE(xml.transport().use_builtin_transports);
  ASSERT_EQ(xml.transport().user_transports.size(), 2u);
  EXPECT_EQ(xml.transport().send_socket_buffer_size, BuiltinTransportParams{}.udp_buffer_bytes);
  EXPECT_EQ(xml.transport().listen_socket_buffer_size, BuiltinTransportParams{}.udp_buffer_bytes);
  EXPECT_EQ(xml.wire_protocol().builtin.discovery_config.leaseDuration,
            builtinParticipantQos("x").wire_protocol().builtin.discovery_config.leaseDuration);
}

TEST(MapParticipantQos, SaysWhichQosItRunsOn) {
  MapParticipantConfig config;
  config.domain_id = map_service::testing::testDomain();
  config.name = "qos-source";
  config.profiles_file = kProfiles;
  {
    MapParticipant with_xml(config);
    EXPECT_EQ(with_xml.qosSource(), kProfiles);
  }
  config.profiles_file = "/nonexistent/profiles.xml";
  std::vector<std::string> warnings;
  Logger logger(
      [&](LogLevel level, std::string_view, std::string_view message) {
        if (level == LogLevel::kWarn) warnings.emplace_back(message);
      },
      "test", LogLevel::kDebug);
  {
    MapParticipant builtin(config, logger);
    EXPECT_EQ(builtin.qosSource(), "built-in QoS");
  }
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings.front().find("/nonexistent/profiles.xml"), std::string::npos);
  config.domain_id = kMaxDomainId + 1;
  EXPECT_THROW(MapParticipant bad(config), std::invalid_argument);
  process::removeDdsFiles({}, map_service::testing::testDomain());
}

}  // namespace
}  // namespace duloc::wire
