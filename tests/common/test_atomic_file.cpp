// files::writeFileAtomic on real files: the content is replaced whole, no temp file is left after
// a success or a failure, the mode is 0644, and a failure names the path and the step.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "duloc/common/atomic_file.hpp"
#include "scratch_dir.hpp"

namespace duloc::files {
namespace {

namespace fs = std::filesystem;

class AtomicFile : public ::testing::Test {
 protected:
  std::vector<std::string> names() const {
    std::vector<std::string> all;
    for (const auto& entry : fs::directory_iterator(dir_))
      all.push_back(entry.path().filename().string());
    std::sort(all.begin(), all.end());
    return all;
  }
  static std::string read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  testing::ScratchDir scratch_{"duloc_atomic_file"};
  const fs::path& dir_ = scratch_.path();
};

TEST_F(AtomicFile, ReplacesTheWholeContentAndLeavesOnlyTheFile) {
  const fs::path path = dir_ / "vehicle.yaml";
  writeFileAtomic(path, std::string(5000, 'a'));
  writeFileAtomic(path, "short\n");
  EXPECT_EQ(read(path), "short\n");
  writeFileAtomic(path, std::vector<std::uint8_t>{0, 1, 2, 255}, FileSync::kDeferred);
  EXPECT_EQ(read(path), std::string("\x00\x01\x02\xff", 4));
  EXPECT_EQ(names(), std::vector<std::string>{"vehicle.yaml"});
}

TEST_F(AtomicFile, WritesMode0644) {
  const fs::path path = dir_ / "world.json";
  writeFileAtomic(path, "{}\n");
  struct stat info {};
  ASSERT_EQ(::stat(path.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0644u);
}

TEST_F(AtomicFile, AMissingDirectoryNamesThePathAndTheStep) {
  const fs::path path = dir_ / "missing" / "metadata.yaml";
  try {
    writeFileAtomic(path, "x");
    ADD_FAILURE() << "the write should have failed";
  } catch (const FileWriteError& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_EQ(e.step(), "creating a temp file");
    EXPECT_EQ(e.code().value(), ENOENT);
    EXPECT_NE(std::string(e.what()).find(path.string() + ": creating a temp file failed: "),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(names().empty());
}

TEST_F(AtomicFile, AFailedRenameRemovesTheTempFile) {
  const fs::path path = dir_ / "taken";
  fs::create_directories(path / "inside");  // a non-empty directory: rename over it fails
  EXPECT_THROW(writeFileAtomic(path, "new"), FileWriteError);
  EXPECT_EQ(names(), std::vector<std::string>{"taken"});
  EXPECT_TRUE(fs::is_directory(path / "inside"));
}

TEST_F(AtomicFile, DeferredWritesAreMadeDurableBySyncingTheDirectory) {
  writeFileAtomic(dir_ / "a.tile", "a", FileSync::kDeferred);
  writeFileAtomic(dir_ / "b.tile", "b", FileSync::kDeferred);
  EXPECT_NO_THROW(syncFilesystem(dir_));
  EXPECT_NO_THROW(syncDirectory(dir_));
  EXPECT_EQ(names(), (std::vector<std::string>{"a.tile", "b.tile"}));
  EXPECT_THROW(syncDirectory(dir_ / "missing"), FileWriteError);
}

}  // namespace
}  // namespace duloc::files
