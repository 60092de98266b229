// The Fast DDS /dev/shm files on stand-ins made by the test (on domain 231, which no test uses):
// which names are Fast DDS's and a domain's port files, which files a process maps, and what each
// cleanup removes and keeps.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "duloc/common/dds_shm_cleanup.hpp"

namespace duloc::process {
namespace {

namespace fs = std::filesystem;

constexpr int kDomain = 231;  // ports 65150..65399
const std::string kOwnPort = "fastrtps_port65160";
const std::string kOtherPort = "fastrtps_port65149";  // domain 230's last port

class DdsShmFiles : public ::testing::Test {
 protected:
  void TearDown() override {
    for (const std::string& name : made_) fs::remove(fs::path("/dev/shm") / name);
  }
  void make(const std::string& name) {
    std::ofstream(fs::path("/dev/shm") / name) << "x";
    made_.push_back(name);
  }
  static bool exists(const std::string& name) { return fs::exists(fs::path("/dev/shm") / name); }
  /// A segment name of this test process.
  static std::string segment() { return "fastrtps_duloctest" + std::to_string(::getpid()); }

  std::vector<std::string> made_;
};

TEST(DdsShmNames, KnowsTheFastDdsFilesAndTheDomainsPortFiles) {
  EXPECT_TRUE(isDdsShmFile("fastrtps_0a1b2c"));
  EXPECT_TRUE(isDdsShmFile("sem.fastrtps_port7411_mutex"));
  EXPECT_TRUE(isDdsShmFile("fast_datasharing_01.0f.aa"));
  EXPECT_FALSE(isDdsShmFile("sem.other_mutex"));
  EXPECT_TRUE(isDdsPortFileOf("fastrtps_port7411", 0));
  EXPECT_TRUE(isDdsPortFileOf("fastrtps_port7649_el", 0));
  EXPECT_TRUE(isDdsPortFileOf("sem.fastrtps_port7650_mutex", 1));
  EXPECT_FALSE(isDdsPortFileOf("fastrtps_port7650", 0));
  EXPECT_FALSE(isDdsPortFileOf("fastrtps_0a1b2c", 0));
}

TEST_F(DdsShmFiles, TeardownRemovesTheGivenSegmentsTheirCompanionsAndTheDomainsPorts) {
  for (const std::string& name :
       {segment(), segment() + "_el", "sem." + segment() + "_mutex", kOwnPort, kOwnPort + "_el",
        "sem." + kOwnPort + "_mutex", kOtherPort}) {
    make(name);
  }
  EXPECT_EQ(removeDdsFiles({segment()}, kDomain), 6u);
  EXPECT_FALSE(exists(segment() + "_el"));
  EXPECT_FALSE(exists("sem." + kOwnPort + "_mutex"));
  EXPECT_TRUE(exists(kOtherPort)) << "another domain's port file";
}

TEST_F(DdsShmFiles, SeesTheFilesAProcessMapsAndKeepsThemAfterARun) {
  // A run that starts in an hour: only the stand-ins, dated then, count as created since, never
  // the files of the Fast DDS processes that may run beside this test.
  const auto run_start = std::chrono::system_clock::now() + std::chrono::hours(1);
  for (const std::string& name : {segment(), segment() + "_el", kOwnPort}) {
    make(name);
    fs::last_write_time(fs::path("/dev/shm") / name,
                        fs::file_time_type::clock::now() + std::chrono::hours(1));
  }
  const int fd = ::open(("/dev/shm/" + segment()).c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  void* mapping = ::mmap(nullptr, 1, PROT_READ, MAP_SHARED, fd, 0);
  ::close(fd);
  ASSERT_NE(mapping, MAP_FAILED);
  EXPECT_EQ(ddsFilesMappedBy(::getpid()).count(segment()), 1u);
  EXPECT_EQ(removeStaleDdsFiles(kDomain, run_start), 1u);  // the port file: nobody maps it
  EXPECT_TRUE(exists(segment()));
  EXPECT_TRUE(exists(segment() + "_el")) << "its segment is in use";
  ::munmap(mapping, 1);
  EXPECT_EQ(removeStaleDdsFiles(kDomain, run_start), 2u);
  EXPECT_FALSE(exists(segment()));
}

}  // namespace
}  // namespace duloc::process
