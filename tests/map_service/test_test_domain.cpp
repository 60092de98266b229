// The DDS test domains: a process's reservations differ from each other and lock their files, so
// that no other process on the machine can take the same domain while this one runs.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <set>
#include <string>

#include "map_service_support.hpp"

namespace duloc::map_service::testing {
namespace {

bool lockedByAnother(int domain) {
  const std::string path = "/tmp/duloc-test-domain-" + std::to_string(domain) + ".lock";
  const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return false;
  const bool locked = ::flock(fd, LOCK_EX | LOCK_NB) != 0;  // another open file holds it
  ::close(fd);
  return locked;
}

TEST(TestDomain, ReservationsAreDistinctLockedAndInTheTestRange) {
  std::set<int> domains = {testDomain()};
  for (int i = 0; i < 5; ++i) domains.insert(reserveTestDomain());
  EXPECT_EQ(domains.size(), 6u);
  for (int d : domains) {
    EXPECT_GE(d, 10);
    EXPECT_LE(d, 229);
    EXPECT_TRUE(lockedByAnother(d)) << "domain " << d << " is not reserved";
  }
  EXPECT_EQ(testDomain(), testDomain());  // one domain per process
}

}  // namespace
}  // namespace duloc::map_service::testing
