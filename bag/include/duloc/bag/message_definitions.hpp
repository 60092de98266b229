// What a recorder stores alongside each topic: the ros2msg definition text of the standard
// message types our bags carry, their REP-2011 type hashes and a QoS profile description.
#pragma once

#include <optional>
#include <string>

#include "duloc/bag/bag_types.hpp"

namespace duloc::bag {

/// The definition of `type` ("sensor_msgs/msg/Imu") as rosbag2 records it: the type's .msg
/// fields followed by one "=====...\nMSG: pkg/Type" block per dependency, depth first in
/// sorted order. nullopt for a type this module does not know. Comments of the upstream .msg
/// files are left out; the fields, constants and defaults are those of ROS 2 Jazzy.
std::optional<std::string> messageDefinitionText(const std::string& type);

/// The RIHS01 hash of `type` in ROS 2 Jazzy, "" for a type this module does not know.
std::string typeDescriptionHash(const std::string& type);

/// The offered_qos_profiles text rosbag2 stores for one publisher with this reliability and
/// durability: keep-last history as discovery reports it ("unknown", depth 0), infinite
/// deadline, lifespan and lease. Version 9 spelling ("reliable", "transient_local", ...).
std::string offeredQosProfilesYaml(bool reliable, bool transient_local);

/// A complete TopicInfo for `name` of the standard `type`: cdr, hash, definition and a
/// reliable volatile QoS (transient local for latched topics such as /initialpose).
/// Throws BagError if `type` is not one this module knows.
TopicInfo standardTopicInfo(const std::string& name, const std::string& type,
                            bool transient_local = false);

}  // namespace duloc::bag
