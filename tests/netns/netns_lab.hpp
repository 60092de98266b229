// A small network of this test's own: one Linux network namespace per host, each joined by a veth
// pair to a bridge in a hub namespace, private addresses (10.231.0.N/24, seen by nothing else),
// and faults on a host's link made with nftables in its namespace (a share of the packets dropped
// each way; 100 % cuts the link). The test's programs run inside a host with `ip netns exec`
// (argv()), the test's own checks with runIn(). Namespaces are named after the test's pid; the
// destructor removes them, and every new lab first removes those of tests that died (killed,
// crashed) with their processes. Needs root, iproute2 and nftables: unavailableReason() says why
// not, for a GTEST_SKIP.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace duloc::netns_testing {

/// What is done to the packets on one host's link.
struct LinkFault {
  int drop_percent = 0;   ///< [%] of the packets dropped in each direction; 100: the link is cut
  int rate_kbytes_s = 0;  ///< [kB/s] each way; what goes beyond is dropped (0: no limit)
};

/// Packets and bytes on one host's link since its fault was last set: all that came (in) or went
/// (out), and what of it the fault dropped.
struct LinkCounters {
  std::uint64_t in_packets = 0;
  std::uint64_t in_bytes = 0;
  std::uint64_t in_dropped = 0;
  std::uint64_t in_dropped_bytes = 0;
  std::uint64_t out_packets = 0;
  std::uint64_t out_bytes = 0;
  std::uint64_t out_dropped = 0;
  std::uint64_t out_dropped_bytes = 0;

  std::uint64_t inPassedBytes() const { return in_bytes - in_dropped_bytes; }
};

class NetnsLab {
 public:
  /// Why a lab cannot be made on this machine (not root, no `ip` or `nft`, namespaces refused),
  /// or empty when it can.
  static std::string unavailableReason();
  /// Removes the namespaces of labs whose process has ended, killing what still runs in them;
  /// returns how many it removed.
  static int removeStale();

  /// Makes the hub and one namespace per host (names: letters and digits, at most 8), in the
  /// order given (addresses 10.231.0.1, .2, ...); `dir` holds the nft rule files. Throws
  /// std::runtime_error naming the command that failed; what was made is removed first.
  NetnsLab(const std::filesystem::path& dir, const std::vector<std::string>& hosts);
  ~NetnsLab();
  NetnsLab(const NetnsLab&) = delete;
  NetnsLab& operator=(const NetnsLab&) = delete;

  /// The namespace of `host` ("duloc-lab-<pid>-<host>"); throws std::invalid_argument for a
  /// host not in the lab.
  std::string ns(const std::string& host) const;
  /// Its address on the lab's network, e.g. "10.231.0.2".
  std::string address(const std::string& host) const;
  /// `program` run inside `host`: {".../ip", "netns", "exec", NS, program...}.
  std::vector<std::string> argv(const std::string& host, std::vector<std::string> program) const;
  /// Runs `body` on a thread inside `host`'s network namespace (sockets it opens are there) and
  /// waits for it; what it throws is rethrown here.
  void runIn(const std::string& host, const std::function<void()>& body) const;

  /// Sets the fault on `host`'s link (replacing the previous one; drop_percent 0: none) and
  /// zeroes its counters. Throws std::runtime_error with nft's message when nft refuses.
  void setFault(const std::string& host, const LinkFault& fault);
  LinkCounters counters(const std::string& host) const;

 private:
  std::size_t indexOf(const std::string& host) const;
  void remove() noexcept;

  std::filesystem::path dir_;
  std::string prefix_;  ///< "duloc-lab-<pid>-"
  std::vector<std::string> hosts_;
  std::vector<std::string> made_;  ///< namespaces made so far, the hub first
};

}  // namespace duloc::netns_testing
