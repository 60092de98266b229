// Topic lookup for the fleet types on a participant that other code may share (the agent's
// map-service participant, the monitor's): a topic is created once and found again by name.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <string>

namespace duloc::fleet {

/// The participant's topic `name` of `type` (owned by the call, registered if needed), created
/// when it does not exist yet. Throws std::runtime_error naming the topic or type at fault.
eprosima::fastdds::dds::Topic* fleetTopic(eprosima::fastdds::dds::DomainParticipant* participant,
                                          const std::string& name,
                                          eprosima::fastdds::dds::TopicDataType* type);

}  // namespace duloc::fleet
