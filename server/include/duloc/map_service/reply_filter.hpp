// Routes each tile reply to the participant that asked for it. The server writes a reply with
// the request's sample identity as related_sample_identity; a client's reply reader and request
// writer live in one participant and so share a GUID prefix. Registered on both sides so Fast
// DDS filters on the writer side: a multi-megabyte reply is sent to one client, not to all.
#pragma once

#include <fastdds/dds/topic/IContentFilter.hpp>
#include <fastdds/dds/topic/IContentFilterFactory.hpp>

namespace duloc::map_service {

// Fast DDS's filter interfaces have no virtual destructor; these classes are final and always
// deleted through their own type (delete_content_filter), so the warning does not apply.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"

/// Accepts a sample for a reader exactly when the sample answers a request written by a writer of
/// the reader's own participant.
class ReplyRoutingFilter final : public eprosima::fastdds::dds::IContentFilter {
 public:
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo& sample_info,
                const GUID_t& reader_guid) const override;
};

/// Factory for ReplyRoutingFilter; stateless, one instance per participant.
class ReplyRoutingFilterFactory final : public eprosima::fastdds::dds::IContentFilterFactory {
 public:
  ReturnCode_t create_content_filter(const char* filter_class_name, const char* type_name,
                                     const eprosima::fastdds::dds::TopicDataType* data_type,
                                     const char* filter_expression,
                                     const ParameterSeq& filter_parameters,
                                     eprosima::fastdds::dds::IContentFilter*& filter_instance) override;
  ReturnCode_t delete_content_filter(const char* filter_class_name,
                                     eprosima::fastdds::dds::IContentFilter* filter_instance) override;
};

#pragma GCC diagnostic pop

/// The expression a client's filtered reply topic announces (informative: the filter has no
/// parameters, the routing is by GUID prefix).
constexpr const char* kReplyFilterExpression = "related_sample_identity.prefix = reader.prefix";

}  // namespace duloc::map_service
