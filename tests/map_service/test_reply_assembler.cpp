// A tile reply put back together from its chunks: whole replies pass, and a run that cannot
// complete (a chunk missing, answered again from the start, its server replaced mid-reply) is
// dropped and counted, never handed on; another server's chunks leave a run alone.
#include <gtest/gtest.h>

#include <numeric>

#include "duloc/tile_client/reply_assembler.hpp"

namespace duloc::tile_client {
namespace {

ServerPrefix server(std::uint8_t n) {
  ServerPrefix prefix;
  prefix.value[0] = n;
  return prefix;
}

/// Chunk `index` of a reply of `count` chunks of 3 bytes each to request `id`.
msg::TileReply chunk(std::uint64_t id, std::uint32_t index, std::uint32_t count) {
  msg::TileReply reply;
  reply.request_id(id);
  reply.client_id("IGV01");
  reply.tile_id("t_+0000_+0000");
  reply.status(msg::TILE_OK);
  reply.version(2);
  reply.sha256("ab");
  reply.chunk_index(index);
  reply.chunk_count(count);
  reply.total_bytes(3u * count);
  const auto b = static_cast<std::uint8_t>(3 * index);
  reply.data({b, static_cast<std::uint8_t>(b + 1), static_cast<std::uint8_t>(b + 2)});
  return reply;
}

TEST(ReplyAssembler, AWholeReplyComesOutOnceItsLastChunkIsIn) {
  ReplyAssembler assembler;
  EXPECT_FALSE(assembler.add(chunk(7, 0, 3), server(1)));
  EXPECT_FALSE(assembler.add(chunk(7, 1, 3), server(1)));
  const auto done = assembler.add(chunk(7, 2, 3), server(1));
  ASSERT_TRUE(done);
  std::vector<std::uint8_t> expected(9);
  std::iota(expected.begin(), expected.end(), std::uint8_t{0});
  EXPECT_EQ(done->data, expected);
  EXPECT_EQ(done->request_id, 7u);
  EXPECT_EQ(done->version, 2u);
  EXPECT_EQ(done->sha256, "ab");
  EXPECT_EQ(assembler.open(), 0u);
  EXPECT_EQ(assembler.dropped(), 0u);
}

TEST(ReplyAssembler, AMissingChunkDropsTheRun) {
  ReplyAssembler assembler;
  assembler.add(chunk(7, 0, 3), server(1));
  EXPECT_FALSE(assembler.add(chunk(7, 2, 3), server(1)));
  EXPECT_EQ(assembler.open(), 0u);
  EXPECT_EQ(assembler.dropped(), 1u);
}

TEST(ReplyAssembler, ARequestAnsweredAgainFromTheStartDropsTheHalfReceivedRun) {
  ReplyAssembler assembler;
  assembler.add(chunk(7, 0, 3), server(1));
  assembler.add(chunk(7, 1, 3), server(1));
  // A restarted server answers the durable request again.
  EXPECT_FALSE(assembler.add(chunk(7, 0, 3), server(2)));
  EXPECT_EQ(assembler.dropped(), 1u);
  assembler.add(chunk(7, 1, 3), server(2));
  const auto done = assembler.add(chunk(7, 2, 3), server(2));
  ASSERT_TRUE(done);
  EXPECT_EQ(done->data.size(), 9u);
}

TEST(ReplyAssembler, AManifestFromAnotherServerDropsTheRunsOfTheOneItReplaced) {
  ReplyAssembler assembler;
  assembler.add(chunk(7, 0, 3), server(1));
  assembler.add(chunk(8, 0, 3), server(2));
  assembler.onManifestFrom(server(2));
  EXPECT_EQ(assembler.dropped(), 1u);
  EXPECT_EQ(assembler.open(), 1u);
  EXPECT_FALSE(assembler.add(chunk(7, 1, 3), server(1))) << "the dropped run does not resume";
  assembler.onManifestFrom(server(2));  // the same server again (a hot reload): nothing dropped
  EXPECT_EQ(assembler.dropped(), 1u);
}

TEST(ReplyAssembler, AnotherServersChunkLeavesTheRunInProgressAlone) {
  ReplyAssembler assembler;
  assembler.add(chunk(7, 0, 2), server(1));
  EXPECT_FALSE(assembler.add(chunk(7, 1, 2), server(2)));
  EXPECT_EQ(assembler.dropped(), 0u);
  EXPECT_TRUE(assembler.add(chunk(7, 1, 2), server(1)));
}

TEST(ReplyAssembler, ARunWhoseBytesDifferFromTheAnnouncedSizeIsDropped) {
  ReplyAssembler assembler;
  auto last = chunk(7, 0, 1);
  last.total_bytes(4);
  EXPECT_FALSE(assembler.add(last, server(1)));
  EXPECT_EQ(assembler.dropped(), 1u);
}

TEST(ReplyAssembler, TooManyOpenRunsDropTheOldest) {
  ReplyAssembler assembler;
  for (std::uint64_t id = 1; id <= ReplyAssembler::kMaxOpen + 1; ++id) {
    assembler.add(chunk(id, 0, 2), server(1));
  }
  EXPECT_EQ(assembler.open(), ReplyAssembler::kMaxOpen);
  EXPECT_EQ(assembler.dropped(), 1u);
  EXPECT_FALSE(assembler.add(chunk(1, 1, 2), server(1))) << "request 1 was the oldest";
  EXPECT_TRUE(assembler.add(chunk(2, 1, 2), server(1)));
}

}  // namespace
}  // namespace duloc::tile_client
