// The test network of namespaces, veth pairs, a bridge and nft rules (see netns_lab.hpp).
#include "netns_lab.hpp"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "duloc/common/run_command.hpp"

namespace duloc::netns_testing {

namespace fs = std::filesystem;

namespace {

constexpr const char* kPrefix = "duloc-lab-";
constexpr const char* kTable = "duloc_fault";
constexpr std::size_t kMaxHostName = 8;

/// `name` on PATH or in the sbin folders (not on a non-root PATH); empty when nowhere.
std::string findProgram(const std::string& name) {
  std::string path = std::getenv("PATH") != nullptr ? std::getenv("PATH") : "";
  path += ":/usr/sbin:/sbin:/usr/bin:/bin";
  std::stringstream folders(path);
  for (std::string folder; std::getline(folders, folder, ':');) {
    const fs::path candidate = fs::path(folder) / name;
    if (!folder.empty() && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return {};
}

process::CommandResult run(std::vector<std::string> argv) {
  process::CommandOptions options;
  options.timeout_s = 20.0;
  return process::runCommand(argv, options);
}

std::string describe(const std::vector<std::string>& argv) {
  std::string text;
  for (const auto& a : argv) text += (text.empty() ? "" : " ") + a;
  return text;
}

/// Runs `argv`; throws std::runtime_error with the command and its stderr when it fails.
std::string check(const std::vector<std::string>& argv) {
  const auto result = run(argv);
  if (result.exit_code != 0) {
    throw std::runtime_error("netns lab: '" + describe(argv) + "' failed (exit " +
                             std::to_string(result.exit_code) + "): " + result.err);
  }
  return result.out;
}

std::vector<std::string> ip(std::vector<std::string> args) {
  args.insert(args.begin(), findProgram("ip"));
  return args;
}

std::vector<std::string> labNamespaces() {
  std::vector<std::string> names;
  std::stringstream lines(run(ip({"netns", "list"})).out);
  for (std::string line; std::getline(lines, line);) {
    const std::string name = line.substr(0, line.find(' '));
    if (name.rfind(kPrefix, 0) == 0) names.push_back(name);
  }
  return names;
}

/// Kills what runs in `ns` and removes it; never throws.
void removeNamespace(const std::string& ns) noexcept {
  try {
    std::stringstream pids(run(ip({"netns", "pids", ns})).out);
    for (pid_t pid = 0; pids >> pid;) ::kill(pid, SIGKILL);
    run(ip({"netns", "delete", ns}));
  } catch (const std::exception&) {
    // A lab that cannot be removed now is a stale one for the next lab.
  }
}

/// The pid in "duloc-lab-<pid>-<host>", 0 when there is none.
pid_t ownerOf(const std::string& ns) {
  const std::string rest = ns.substr(std::string(kPrefix).size());
  return static_cast<pid_t>(std::atol(rest.substr(0, rest.find('-')).c_str()));
}

/// The rules that drop the fault's share of packets and what exceeds its rate, counted in
/// `counter`.
std::vector<std::string> dropRules(const LinkFault& fault, const std::string& counter) {
  std::vector<std::string> rules;
  const std::string drop = "counter name " + counter + " drop";
  if (fault.drop_percent >= 100) {
    rules.push_back(drop);
  } else if (fault.drop_percent > 0) {
    rules.push_back("numgen random mod 100 < " + std::to_string(fault.drop_percent) + " " + drop);
  }
  if (fault.rate_kbytes_s > 0) {
    rules.push_back("limit rate over " + std::to_string(fault.rate_kbytes_s) +
                    " kbytes/second burst 128 kbytes " + drop);
  }
  return rules;
}

/// One direction of eth0: every packet counted in `<way>_all`, the dropped in `<way>_dropped`.
std::string chain(const LinkFault& fault, const std::string& way) {
  const bool in = way == "in";
  const std::string match = std::string(in ? "iifname" : "oifname") + " \"eth0\" ";
  std::string text = "  chain " + way + " {\n    type filter hook " + (in ? "input" : "output") +
                     " priority 0; policy accept;\n    " + match + "counter name " + way + "_all\n";
  for (const auto& rule : dropRules(fault, way + "_dropped")) text += "    " + match + rule + "\n";
  return text + "  }\n";
}

/// The nft rule file of one fault. Declared, deleted and made again: one atomic replacement
/// whether or not the table existed.
std::string ruleset(const LinkFault& fault) {
  const std::string table = std::string("table inet ") + kTable;
  return table + "\ndelete " + table + "\n" + table + " {\n" +
         "  counter in_all {}\n  counter in_dropped {}\n  counter out_all {}\n"
         "  counter out_dropped {}\n" +
         chain(fault, "in") + chain(fault, "out") + "}\n";
}

void readCounter(const std::string& listing, const std::string& name, std::uint64_t& packets,
                 std::uint64_t& bytes) {
  std::smatch match;
  const std::regex pattern("counter " + name + " \\{\\s*packets ([0-9]+) bytes ([0-9]+)");
  if (!std::regex_search(listing, match, pattern)) {
    throw std::runtime_error("netns lab: no counter " + name + " in\n" + listing);
  }
  packets = std::stoull(match[1]);
  bytes = std::stoull(match[2]);
}

}  // namespace

std::string NetnsLab::unavailableReason() {
  if (::geteuid() != 0)
    return "network namespaces need root (this test runs as uid " + std::to_string(::geteuid()) +
           ")";
  if (findProgram("ip").empty()) return "no 'ip' program (Debian package iproute2)";
  if (findProgram("nft").empty()) return "no 'nft' program (Debian package nftables)";
  const std::string probe = std::string(kPrefix) + std::to_string(::getpid()) + "-probe";
  const auto made = run(ip({"netns", "add", probe}));
  if (made.exit_code != 0) return "'ip netns add' refused: " + made.err;
  removeNamespace(probe);
  return {};
}

int NetnsLab::removeStale() {
  int removed = 0;
  for (const auto& ns : labNamespaces()) {
    const pid_t owner = ownerOf(ns);
    if (owner <= 0 || (::kill(owner, 0) != 0 && errno == ESRCH)) {
      removeNamespace(ns);
      ++removed;
    }
  }
  return removed;
}

NetnsLab::NetnsLab(const fs::path& dir, const std::vector<std::string>& hosts)
    : dir_(dir), prefix_(std::string(kPrefix) + std::to_string(::getpid()) + "-"), hosts_(hosts) {
  for (const auto& host : hosts_) {
    if (host.empty() || host.size() > kMaxHostName || host == "hub" ||
        host.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789") != std::string::npos) {
      throw std::invalid_argument("netns lab: bad host name '" + host + "'");
    }
  }
  removeStale();
  const std::string hub = prefix_ + "hub";
  try {
    check(ip({"netns", "add", hub}));
    made_.push_back(hub);
    // No multicast snooping: without a querier it would hold back the DDS discovery groups.
    check(ip({"-n", hub, "link", "add", "br0", "type", "bridge", "mcast_snooping", "0"}));
    check(ip({"-n", hub, "link", "set", "br0", "addrgenmode", "none"}));
    check(ip({"-n", hub, "link", "set", "br0", "up"}));
    for (std::size_t i = 0; i < hosts_.size(); ++i) {
      const std::string host_ns = ns(hosts_[i]);
      const std::string port = "p" + std::to_string(i);
      check(ip({"netns", "add", host_ns}));
      made_.push_back(host_ns);
      check(ip({"-n", host_ns, "link", "set", "lo", "up"}));
      check(ip({"-n", hub, "link", "add", port, "type", "veth", "peer", "name", "eth0", "netns",
                host_ns}));
      // IPv4 only: no IPv6 link-local addresses, so nothing but the tests' traffic is counted.
      check(ip({"-n", hub, "link", "set", port, "addrgenmode", "none"}));
      check(ip({"-n", host_ns, "link", "set", "eth0", "addrgenmode", "none"}));
      check(ip({"-n", hub, "link", "set", port, "master", "br0", "up"}));
      check(ip({"-n", host_ns, "addr", "add", address(hosts_[i]) + "/24", "dev", "eth0"}));
      check(ip({"-n", host_ns, "link", "set", "eth0", "up"}));
    }
    for (const auto& host : hosts_) setFault(host, {});
  } catch (...) {
    remove();
    throw;
  }
}

NetnsLab::~NetnsLab() { remove(); }

void NetnsLab::remove() noexcept {
  for (auto it = made_.rbegin(); it != made_.rend(); ++it) removeNamespace(*it);
  made_.clear();
}

std::size_t NetnsLab::indexOf(const std::string& host) const {
  for (std::size_t i = 0; i < hosts_.size(); ++i) {
    if (hosts_[i] == host) return i;
  }
  throw std::invalid_argument("netns lab: no host '" + host + "'");
}

std::string NetnsLab::ns(const std::string& host) const { return prefix_ + hosts_[indexOf(host)]; }

std::string NetnsLab::address(const std::string& host) const {
  return "10.231.0." + std::to_string(indexOf(host) + 1);
}

std::vector<std::string> NetnsLab::argv(const std::string& host,
                                        std::vector<std::string> program) const {
  std::vector<std::string> out = ip({"netns", "exec", ns(host)});
  out.insert(out.end(), program.begin(), program.end());
  return out;
}

void NetnsLab::runIn(const std::string& host, const std::function<void()>& body) const {
  const std::string path = "/var/run/netns/" + ns(host);
  std::exception_ptr error;
  std::thread thread([&] {
    try {
      const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
      if (fd < 0) throw std::runtime_error("netns lab: cannot open " + path);
      // Only this thread moves: a network namespace is a per-thread attribute.
      const int rc = ::setns(fd, CLONE_NEWNET);
      ::close(fd);
      if (rc != 0) throw std::runtime_error("netns lab: setns into " + path + " failed");
      body();
    } catch (...) {
      error = std::current_exception();
    }
  });
  thread.join();
  if (error) std::rethrow_exception(error);
}

void NetnsLab::setFault(const std::string& host, const LinkFault& fault) {
  const fs::path file = dir_ / ("nft_" + hosts_[indexOf(host)] + ".rules");
  std::ofstream(file) << ruleset(fault);
  check(argv(host, {findProgram("nft"), "-f", file.string()}));
}

LinkCounters NetnsLab::counters(const std::string& host) const {
  const std::string listing =
      check(argv(host, {findProgram("nft"), "list", "table", "inet", kTable}));
  LinkCounters c;
  readCounter(listing, "in_all", c.in_packets, c.in_bytes);
  readCounter(listing, "in_dropped", c.in_dropped, c.in_dropped_bytes);
  readCounter(listing, "out_all", c.out_packets, c.out_bytes);
  readCounter(listing, "out_dropped", c.out_dropped, c.out_dropped_bytes);
  return c;
}

}  // namespace duloc::netns_testing
