// Routes each tile reply to the participant that asked for it. The server writes a reply with
// the request's sample identity as related_sample_identity; a client's reply reader and request
// writer live in one participant and so share a GUID prefix, which the reader passes as the
// filter's one parameter. Registered on both sides so Fast DDS filters on the writer side: a
// reply is sent to one client, not to all. The parameter also makes each reader's filter
// signature unique: Fast DDS readers look up the writer's verdict in the ContentFilterInfo by
// signature, and with identical signatures a reader would take another reader's verdict.
#pragma once

#include <fastdds/dds/topic/IContentFilter.hpp>
#include <fastdds/dds/topic/IContentFilterFactory.hpp>
#include <string>

namespace duloc::wire {

// Fast DDS's filter interfaces have no virtual destructor; these classes are final and always
// deleted through their own type (delete_content_filter), so the warning does not apply.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"

/// Accepts a sample exactly when it answers a request written by a participant with this prefix.
class ReplyRoutingFilter final : public eprosima::fastdds::dds::IContentFilter {
 public:
  explicit ReplyRoutingFilter(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix)
      : prefix_(prefix) {}
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo& sample_info,
                const GUID_t& reader_guid) const override;
  void prefix(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) { prefix_ = prefix; }

 private:
  eprosima::fastrtps::rtps::GuidPrefix_t prefix_;
};

/// Factory for ReplyRoutingFilter; stateless, one instance per participant.
class ReplyRoutingFilterFactory final : public eprosima::fastdds::dds::IContentFilterFactory {
 public:
  ReturnCode_t create_content_filter(
      const char* filter_class_name, const char* type_name,
      const eprosima::fastdds::dds::TopicDataType* data_type, const char* filter_expression,
      const ParameterSeq& filter_parameters,
      eprosima::fastdds::dds::IContentFilter*& filter_instance) override;
  ReturnCode_t delete_content_filter(
      const char* filter_class_name,
      eprosima::fastdds::dds::IContentFilter* filter_instance) override;
};

#pragma GCC diagnostic pop

/// The expression a client's filtered reply topic announces; %0 is its participant's GUID prefix.
constexpr const char* kReplyFilterExpression = "related_sample_identity.writer_guid.prefix = %0";

/// 24 lower-case hex digits of a GUID prefix (the filter parameter).
std::string toHex(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix);
/// Inverse of toHex(); false for anything else.
bool prefixFromHex(const std::string& hex, eprosima::fastrtps::rtps::GuidPrefix_t& prefix);

}  // namespace duloc::wire
