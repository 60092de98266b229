// Reply routing by GUID prefix (see reply_filter.hpp).
#include "duloc/map_service/reply_filter.hpp"

#include <cstring>

#include "duloc/map_service/topics.hpp"

namespace duloc::map_service {

using eprosima::fastdds::dds::IContentFilter;
using eprosima::fastrtps::types::ReturnCode_t;

bool ReplyRoutingFilter::evaluate(const SerializedPayload& /*payload*/,
                                  const FilterSampleInfo& sample_info,
                                  const GUID_t& reader_guid) const {
  return sample_info.related_sample_identity.writer_guid().guidPrefix == reader_guid.guidPrefix;
}

ReturnCode_t ReplyRoutingFilterFactory::create_content_filter(
    const char* filter_class_name, const char* /*type_name*/,
    const eprosima::fastdds::dds::TopicDataType* /*data_type*/, const char* /*filter_expression*/,
    const ParameterSeq& /*filter_parameters*/, IContentFilter*& filter_instance) {
  if (filter_class_name == nullptr || std::strcmp(filter_class_name, kReplyFilterClass) != 0) {
    return ReturnCode_t::RETCODE_BAD_PARAMETER;
  }
  if (filter_instance == nullptr) filter_instance = new ReplyRoutingFilter();
  return ReturnCode_t::RETCODE_OK;
}

ReturnCode_t ReplyRoutingFilterFactory::delete_content_filter(const char* /*filter_class_name*/,
                                                              IContentFilter* filter_instance) {
  delete static_cast<ReplyRoutingFilter*>(filter_instance);
  return ReturnCode_t::RETCODE_OK;
}

}  // namespace duloc::map_service
