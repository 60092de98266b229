// Reply routing by GUID prefix (see reply_filter.hpp).
#include "duloc/wire/reply_filter.hpp"

#include <cstdio>
#include <cstring>

#include "duloc/wire/map_topics.hpp"

namespace duloc::wire {

using eprosima::fastdds::dds::IContentFilter;
using eprosima::fastrtps::rtps::GuidPrefix_t;
using eprosima::fastrtps::types::ReturnCode_t;

std::string toHex(const GuidPrefix_t& prefix) {
  std::string out;
  char byte[3];
  for (std::size_t i = 0; i < GuidPrefix_t::size; ++i) {
    std::snprintf(byte, sizeof byte, "%02x", prefix.value[i]);
    out += byte;
  }
  return out;
}

bool prefixFromHex(const std::string& hex, GuidPrefix_t& prefix) {
  if (hex.size() != 2 * GuidPrefix_t::size) return false;
  for (std::size_t i = 0; i < GuidPrefix_t::size; ++i) {
    unsigned value = 0;
    for (std::size_t k = 0; k < 2; ++k) {
      const char c = hex[2 * i + k];
      const int digit = (c >= '0' && c <= '9')   ? c - '0'
                        : (c >= 'a' && c <= 'f') ? c - 'a' + 10
                                                 : -1;
      if (digit < 0) return false;
      value = value * 16u + static_cast<unsigned>(digit);
    }
    prefix.value[i] = static_cast<eprosima::fastrtps::rtps::octet>(value);
  }
  return true;
}

bool ReplyRoutingFilter::evaluate(const SerializedPayload& /*payload*/,
                                  const FilterSampleInfo& sample_info,
                                  const GUID_t& /*reader_guid*/) const {
  return sample_info.related_sample_identity.writer_guid().guidPrefix == prefix_;
}

ReturnCode_t ReplyRoutingFilterFactory::create_content_filter(
    const char* filter_class_name, const char* /*type_name*/,
    const eprosima::fastdds::dds::TopicDataType* /*data_type*/, const char* /*filter_expression*/,
    const ParameterSeq& filter_parameters, IContentFilter*& filter_instance) {
  if (filter_class_name == nullptr || std::strcmp(filter_class_name, kReplyFilterClass) != 0) {
    return ReturnCode_t::RETCODE_BAD_PARAMETER;
  }
  GuidPrefix_t prefix;
  if (filter_parameters.length() != 1 || filter_parameters[0] == nullptr ||
      !prefixFromHex(filter_parameters[0], prefix)) {
    return ReturnCode_t::RETCODE_BAD_PARAMETER;
  }
  if (filter_instance == nullptr) {
    filter_instance = new ReplyRoutingFilter(prefix);
  } else {
    static_cast<ReplyRoutingFilter*>(filter_instance)->prefix(prefix);
  }
  return ReturnCode_t::RETCODE_OK;
}

ReturnCode_t ReplyRoutingFilterFactory::delete_content_filter(const char* /*filter_class_name*/,
                                                              IContentFilter* filter_instance) {
  delete static_cast<ReplyRoutingFilter*>(filter_instance);
  return ReturnCode_t::RETCODE_OK;
}

}  // namespace duloc::wire
