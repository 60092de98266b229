// Find-or-create of fleet topics (see fleet_topic.hpp).
#include "duloc/wire/fleet_topic.hpp"

#include <fastdds/dds/topic/TypeSupport.hpp>
#include <stdexcept>
#include <string_view>

namespace duloc::wire {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

std::string wireTypeName(const std::string& generated_name) {
  constexpr std::string_view kOwn = "duloc::";
  constexpr std::string_view kRos2 = "dds_::";
  const std::size_t mangled = generated_name.find(kRos2);
  if (generated_name.rfind(kOwn, 0) != 0 || mangled == std::string::npos ||
      generated_name.back() != '_') {
    return generated_name;
  }
  std::string plain = generated_name;
  plain.pop_back();
  plain.erase(mangled, kRos2.size());
  return plain;
}

dds::Topic* fleetTopic(dds::DomainParticipant* participant, const std::string& name,
                       dds::TopicDataType* type) {
  type->setName(wireTypeName(type->getName()).c_str());
  dds::TypeSupport support(type);  // owns `type` from here on
  const std::string type_name = support.get_type_name();
  if (dds::TopicDescription* found = participant->lookup_topicdescription(name)) {
    auto* topic = dynamic_cast<dds::Topic*>(found);
    if (topic == nullptr || topic->get_type_name() != type_name) {
      throw std::runtime_error("fleet topic " + name + " exists with another type than " +
                               type_name);
    }
    return topic;
  }
  if (support.register_type(participant) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("fleet: cannot register type " + type_name);
  }
  dds::Topic* topic = participant->create_topic(name, type_name, dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw std::runtime_error("fleet: cannot create topic " + name);
  return topic;
}

}  // namespace duloc::wire
