// The directory store: staged writes, commit and versions, unchanged content keeping its
// version, one generation of old files, reload, verify, wrong maps, and writes that fail
// halfway (a file size limit) leaving the old tile and manifest intact.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>

#include "duloc/map_tiles/tile_error.hpp"
#include "duloc/map_tiles/tile_store.hpp"
#include "duloc/map_tiles/tiler.hpp"
#include "tiles_test_support.hpp"

namespace duloc::map_tiles {
namespace {

namespace fs = std::filesystem;
using test::sampleTile;
using test::TempDir;

std::vector<std::string> storeFiles(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& f : fs::directory_iterator(dir)) names.push_back(f.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(TileStore, CommitPublishesStagedTilesWithVersions) {
  TempDir temp;
  TileStore store = TileStore::openOrCreate(temp.sub("s"), "yard", 50.0, 1.0);
  EXPECT_EQ(store.manifest().manifest_version, 0u);
  EXPECT_TRUE(store.putTile(sampleTile({0, 0}, 2000, 1)));
  EXPECT_TRUE(store.putTile(sampleTile({1, 0}, 2000, 2)));
  EXPECT_TRUE(store.dirty());
  EXPECT_FALSE(fs::exists(temp.path() / "s" / kManifestFileName));  // nothing published yet
  EXPECT_EQ(store.commit(), 1u);
  EXPECT_FALSE(store.dirty());

  const TileStore reader = TileStore::open(temp.sub("s"));
  EXPECT_EQ(reader.manifest().manifest_version, 1u);
  ASSERT_EQ(reader.manifest().tiles.size(), 2u);
  const Tile t = reader.readTile({1, 0});
  Tile expected = sampleTile({1, 0}, 2000, 2);
  canonicalize(expected);
  EXPECT_EQ(t.points, expected.points);
  EXPECT_EQ(t.planes, expected.planes);
  EXPECT_EQ(t.header.tile_version, 1u);
  const ManifestEntry* e = reader.manifest().find(TileId{1, 0});
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->file, "t_+0001_+0000.v000001.tile");
  EXPECT_EQ(e->size_bytes, fs::file_size(reader.pathOf(*e)));
  const std::vector<std::uint8_t> bytes = reader.readTileBytes({1, 0});
  EXPECT_EQ(toHex(sha256(bytes.data(), bytes.size())), e->sha256);
  EXPECT_TRUE(reader.verify().ok());
}

TEST(TileStore, UnchangedContentKeepsItsVersionChangedContentIsBumped) {
  TempDir temp;
  {
    TileStore store = TileStore::openOrCreate(temp.sub("s"), "yard", 50.0, 1.0);
    store.putTile(sampleTile({0, 0}, 2000, 1));
    store.putTile(sampleTile({1, 0}, 2000, 2));
    store.commit();
  }
  TileStore store = TileStore::openOrCreate(temp.sub("s"), "yard", 50.0, 1.0);
  EXPECT_FALSE(store.putTile(sampleTile({0, 0}, 2000, 1)));
  EXPECT_FALSE(store.dirty());
  EXPECT_EQ(store.commit(), 1u);  // nothing changed: no new manifest version
  EXPECT_TRUE(store.putTile(sampleTile({1, 0}, 2000, 99)));
  EXPECT_EQ(store.commit(), 2u);
  EXPECT_EQ(store.manifest().find(TileId{0, 0})->version, 1u);
  EXPECT_EQ(store.manifest().find(TileId{1, 0})->version, 2u);
  EXPECT_EQ(TileStore::open(temp.sub("s")).readTile({1, 0}).header.tile_version, 2u);
}

TEST(TileStore, OldFilesLiveOneGenerationAndVersionsNeverRepeat) {
  TempDir temp;
  TileStore store = TileStore::openOrCreate(temp.sub("s"), "yard", 50.0, 1.0);
  store.putTile(sampleTile({0, 0}, 500, 1));
  store.commit();  // v1
  store.putTile(sampleTile({0, 0}, 500, 2));
  store.commit();  // v2: v1's file kept for readers still on manifest 1
  EXPECT_EQ(storeFiles(temp.path() / "s"),
            (std::vector<std::string>{"manifest.json", "t_+0000_+0000.v000001.tile",
                                      "t_+0000_+0000.v000002.tile"}));
  store.removeTile({0, 0});
  store.commit();  // v3: the tile is gone, v2's file kept one more generation
  EXPECT_EQ(storeFiles(temp.path() / "s"),
            (std::vector<std::string>{"manifest.json", "t_+0000_+0000.v000002.tile"}));
  store.putTile(sampleTile({0, 0}, 500, 1));  // the v1 content again
  store.commit();
  EXPECT_EQ(store.manifest().find(TileId{0, 0})->version, 4u);  // never reuses 1
  EXPECT_EQ(storeFiles(temp.path() / "s"),
            (std::vector<std::string>{"manifest.json", "t_+0000_+0000.v000004.tile"}));
}

TEST(TileStore, ReloadSeesAnotherWritersCommit) {
  TempDir temp;
  TileStore writer = TileStore::openOrCreate(temp.sub("s"), "yard", 50.0, 1.0);
  writer.putTile(sampleTile({0, 0}, 500, 1));
  writer.commit();
  TileStore reader = TileStore::open(temp.sub("s"));
  EXPECT_FALSE(reader.reload());
  writer.putTile(sampleTile({0, 0}, 500, 2));
  writer.putTile(sampleTile({5, 5}, 500, 3));
  EXPECT_EQ(reader.manifest().tiles.size(), 1u);  // staged: not visible
  writer.commit();
  EXPECT_TRUE(reader.reload());
  EXPECT_EQ(reader.manifest().manifest_version, 2u);
  EXPECT_EQ(reader.manifest().tiles.size(), 2u);
  EXPECT_EQ(reader.readTile({0, 0}).header.tile_version, 2u);
}

TEST(TileStore, RefusesAnotherMapOrGrid) {
  TempDir temp;
  TileStore store = TileStore::openOrCreate(temp.sub("s"), "yard", 50.0, 1.0);
  store.putTile(sampleTile({0, 0}, 100, 1));
  store.commit();
  try {
    TileStore::openOrCreate(temp.sub("s"), "port", 50.0, 1.0);
    ADD_FAILURE();
  } catch (const TileError& e) {
    EXPECT_EQ(e.kind(), TileErrorKind::kWrongMap);
  }
  EXPECT_THROW(TileStore::openOrCreate(temp.sub("s"), "yard", 25.0, 1.0), TileError);
  try {
    store.putTile(sampleTile({0, 0}, 100, 1, "port"));
    ADD_FAILURE();
  } catch (const TileError& e) {
    EXPECT_EQ(e.kind(), TileErrorKind::kWrongMap);
  }
  try {
    TileStore::open(temp.sub("missing"));
    ADD_FAILURE();
  } catch (const TileError& e) {
    EXPECT_EQ(e.kind(), TileErrorKind::kNotFound);
  }
  EXPECT_THROW(store.readTile({7, 7}), TileError);
}

TEST(TileStore, VerifyNamesEachBadTile) {
  TempDir temp;
  TileStore store = TileStore::openOrCreate(temp.sub("s"), "yard", 50.0, 1.0);
  for (int i = 0; i < 5; ++i) store.putTile(sampleTile({i, 0}, 1000, static_cast<unsigned>(i)));
  store.commit();
  const fs::path dir = temp.path() / "s";
  const auto path = [&](int i) { return store.pathOf(*store.manifest().find(TileId{i, 0})); };
  auto bytes = test::readAll(path(1));
  bytes[bytes.size() / 2] ^= 0xff;
  test::writeAll(path(1), bytes);
  bytes = test::readAll(path(3));
  bytes.resize(bytes.size() - 10);
  test::writeAll(path(3), bytes);
  fs::remove(path(4));
  test::writeAll(dir / ".t_+0000_+0000.v000001.tile.tmp.abc123", {1, 2, 3});  // crash leftover
  const VerifyReport report = store.verify();
  EXPECT_EQ(report.tiles_checked, 5u);
  ASSERT_EQ(report.problems.size(), 3u);
  EXPECT_EQ(report.problems[0].tile, "t_+0001_+0000");
  EXPECT_EQ(report.problems[0].kind, TileErrorKind::kHashMismatch);
  EXPECT_EQ(report.problems[1].tile, "t_+0003_+0000");
  EXPECT_EQ(report.problems[1].kind, TileErrorKind::kTruncated);
  EXPECT_EQ(report.problems[2].tile, "t_+0004_+0000");
  EXPECT_EQ(report.problems[2].kind, TileErrorKind::kNotFound);
  EXPECT_EQ(report.unlisted_files,
            (std::vector<std::string>{".t_+0000_+0000.v000001.tile.tmp.abc123"}));
  EXPECT_NE(report.problems[0].message.find(path(1).string()), std::string::npos);
}

TEST(TileStore, ATileOfAnotherMapUnderTheRightNameIsCaught) {
  TempDir temp;
  TileStore store = TileStore::openOrCreate(temp.sub("s"), "yard", 50.0, 1.0);
  store.putTile(sampleTile({0, 0}, 300, 1));
  store.commit();
  // Swap in a tile of map "port" and make the manifest's size and hash agree with it, so only
  // the decoder's identity check can notice.
  Tile foreign = sampleTile({0, 0}, 300, 1, "port");
  foreign.header.tile_version = 1;
  const std::vector<std::uint8_t> bytes = encodeTile(foreign);
  const ManifestEntry listed = *store.manifest().find(TileId{0, 0});
  test::writeAll(store.pathOf(listed), bytes);
  Manifest m = store.manifest();
  m.tiles[0].size_bytes = bytes.size();
  m.tiles[0].sha256 = toHex(sha256(bytes.data(), bytes.size()));
  const std::string json = manifestToJson(m);
  writeFileAtomic(temp.path() / "s" / kManifestFileName, {json.begin(), json.end()});
  const TileStore reader = TileStore::open(temp.sub("s"));
  try {
    reader.readTile({0, 0});
    ADD_FAILURE();
  } catch (const TileError& e) {
    EXPECT_EQ(e.kind(), TileErrorKind::kWrongMap) << e.what();
  }
  EXPECT_EQ(reader.verify().problems.at(0).kind, TileErrorKind::kWrongMap);
}

TEST(StoreWriteLock, OneWriterAtATime) {
  TempDir temp;
  {
    const StoreWriteLock first(temp.path());
    try {
      const StoreWriteLock second(temp.path());
      ADD_FAILURE() << "a second writer got the lock";
    } catch (const TileError& e) {
      EXPECT_EQ(e.kind(), TileErrorKind::kIo);
      EXPECT_NE(std::string(e.what()).find("another writer"), std::string::npos) << e.what();
    }
    TilerParams params;
    params.map_id = "yard";
    EXPECT_THROW(
        tileMap(test::groundMap(0.0, 10.0, 0.0, 10.0, 1.0, 1), temp.path().string(), params),
        TileError);
  }
  const StoreWriteLock again(temp.path());  // released with its holder
  EXPECT_THROW(StoreWriteLock(temp.path() / "missing" / "dir"), TileError);
}

// Sets RLIMIT_FSIZE for the scope: writes beyond it fail with EFBIG (SIGXFSZ ignored), which
// works even for root and stands in for a full disk or a crash mid-write.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    previous_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    ::getrlimit(RLIMIT_FSIZE, &previous_);
    rlimit limit = previous_;
    limit.rlim_cur = bytes;
    ::setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &previous_);
    std::signal(SIGXFSZ, previous_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit previous_{};
  void (*previous_handler_)(int) = SIG_DFL;
};

TEST(AtomicWrite, AFailingWriteLeavesTheOldFileAndNoTempFile) {
  TempDir temp;
  const fs::path target = temp.path() / "f.bin";
  const std::vector<std::uint8_t> old_bytes(1000, 7);
  writeFileAtomic(target, old_bytes);
  {
    FileSizeLimit limit(4096);
    try {
      writeFileAtomic(target, std::vector<std::uint8_t>(100000, 9));
      ADD_FAILURE() << "the write should have failed";
    } catch (const TileError& e) {
      EXPECT_EQ(e.kind(), TileErrorKind::kIo);
      EXPECT_NE(std::string(e.what()).find("f.bin"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(test::readAll(target), old_bytes);
  EXPECT_EQ(storeFiles(temp.path()), (std::vector<std::string>{"f.bin"}));
}

TEST(AtomicWrite, AStoreWriteThatFailsKeepsTheCommittedStoreReadable) {
  TempDir temp;
  TileStore store = TileStore::openOrCreate(temp.sub("s"), "yard", 50.0, 1.0);
  store.putTile(sampleTile({0, 0}, 500, 1));
  store.commit();
  const Tile before = TileStore::open(temp.sub("s")).readTile({0, 0});
  {
    FileSizeLimit limit(4096);
    EXPECT_THROW(store.putTile(sampleTile({0, 0}, 50000, 2)), TileError);
  }
  const TileStore reader = TileStore::open(temp.sub("s"));
  EXPECT_EQ(reader.manifest().manifest_version, 1u);
  EXPECT_EQ(reader.readTile({0, 0}).points, before.points);
  EXPECT_TRUE(reader.verify().ok());
  EXPECT_TRUE(reader.verify().unlisted_files.empty());
}

TEST(AtomicWrite, ReadingAMissingFileSaysNotFound) {
  try {
    readFileBytes("/nonexistent/duloc/tile");
    ADD_FAILURE();
  } catch (const TileError& e) {
    EXPECT_EQ(e.kind(), TileErrorKind::kNotFound);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/duloc/tile"), std::string::npos);
  }
}

}  // namespace
}  // namespace duloc::map_tiles
