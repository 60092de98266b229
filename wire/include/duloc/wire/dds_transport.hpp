// Which Fast DDS transports a participant uses. Shared memory is the fast path between processes
// of one host, but it follows /dev/shm, not the network: processes in separate network namespaces
// or containers that share /dev/shm would reach each other through it even when their network
// is cut. `udp` makes every participant of a program UDPv4 only, so only the network carries it.
#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <string>

namespace duloc::wire {

enum class DdsTransport {
  kSharedMemoryAndUdp,  ///< shared memory on the host, UDPv4 between hosts (the default)
  kUdp,                 ///< UDPv4 only
};

/// The environment variable a program's transport is read from.
constexpr const char* kTransportEnv = "DULOC_DDS_TRANSPORT";

/// "shm+udp" or "udp".
const char* toString(DdsTransport transport);

/// "shm+udp" or "udp"; throws std::invalid_argument naming `what` (the option or variable) for
/// anything else.
DdsTransport parseTransport(const std::string& text, const std::string& what);

/// $DULOC_DDS_TRANSPORT; unset or empty: kSharedMemoryAndUdp. Throws as parseTransport().
DdsTransport transportFromEnvironment();

/// Makes `qos` use only `transport`: for kUdp, drops the shared-memory descriptors from its user
/// transports, and replaces Fast DDS's built-in transports (which include shared memory) by one
/// UDPv4 descriptor with `udp_buffer_bytes` socket buffers. kSharedMemoryAndUdp leaves it as is.
void applyTransport(eprosima::fastdds::dds::DomainParticipantQos& qos, DdsTransport transport,
                    std::uint32_t udp_buffer_bytes);

}  // namespace duloc::wire
