#include "server/patch_assembler.h"

#include <gtest/gtest.h>

namespace clawplan::service {
namespace {

using grasp::v1::PatchChunk;

PatchChunk Chunk(std::uint64_t seq, std::uint32_t index, bool last, int doubles = 0) {
  PatchChunk c;
  c.set_sequence_id(seq);
  c.set_chunk_index(index);
  c.set_last(last);
  for (int i = 0; i < doubles; ++i) c.add_xyz_f64(i);
  return c;
}

TEST(ServicePatchAssembler, ChunksAppendInOrder) {
  PatchAssembler assembler(100);
  PatchChunk c0 = Chunk(9, 0, false, 4);
  c0.mutable_request()->mutable_discriminator()->set_theta_min_deg(33);
  c0.mutable_request()->mutable_cloud()->set_width(3);
  EXPECT_TRUE(assembler.Add(c0).empty());
  PatchChunk c1 = Chunk(9, 1, false, 2);
  EXPECT_TRUE(assembler.Add(c1).empty());
  PatchChunk c2 = Chunk(9, 2, true, 3);
  std::vector<AssembledPatch> done = assembler.Add(c2);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0].sequence_id, 9u);
  EXPECT_TRUE(done[0].status.ok()) << done[0].status.ToString();
  EXPECT_EQ(done[0].chunks, 3u);
  EXPECT_EQ(done[0].request.discriminator().theta_min_deg(), 33);
  EXPECT_EQ(done[0].request.cloud().width(), 3u);
  const std::vector<double> xyz(done[0].request.cloud().xyz_f64().begin(),
                                done[0].request.cloud().xyz_f64().end());
  EXPECT_EQ(xyz, (std::vector<double>{0, 1, 2, 3, 0, 1, 0, 1, 2}));
  EXPECT_FALSE(assembler.Finish().has_value());
}

TEST(ServicePatchAssembler, PointsInsideTheRequestComeFirst) {
  PatchAssembler assembler(100);
  PatchChunk c0 = Chunk(1, 0, false);
  for (float v : {1.f, 2.f, 3.f}) c0.mutable_request()->mutable_cloud()->add_xyz(v);
  EXPECT_TRUE(assembler.Add(c0).empty());
  PatchChunk c1 = Chunk(1, 1, true);
  for (float v : {4.f, 5.f, 6.f}) c1.add_xyz(v);
  std::vector<AssembledPatch> done = assembler.Add(c1);
  ASSERT_EQ(done.size(), 1u);
  ASSERT_TRUE(done[0].status.ok());
  EXPECT_EQ(done[0].request.cloud().xyz_size(), 6);
  EXPECT_EQ(done[0].request.cloud().xyz(3), 4.f);
}

TEST(ServicePatchAssembler, OutOfOrderChunkFailsThePatchUntilItsLast) {
  PatchAssembler assembler(100);
  PatchChunk a = Chunk(5, 0, false, 3);
  PatchChunk b = Chunk(5, 2, false, 3);
  PatchChunk c = Chunk(5, 3, true, 3);
  EXPECT_TRUE(assembler.Add(a).empty());
  EXPECT_TRUE(assembler.Add(b).empty());
  std::vector<AssembledPatch> done = assembler.Add(c);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0].status.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(done[0].status.message().find("chunk_index: patch 5 got chunk 2, expected 1"),
            std::string::npos)
      << done[0].status.message();
  // The next patch is unaffected.
  PatchChunk next = Chunk(6, 0, true, 9);
  done = assembler.Add(next);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_TRUE(done[0].status.ok());
}

TEST(ServicePatchAssembler, NewSequenceBeforeLastFailsTheUnfinishedPatch) {
  PatchAssembler assembler(100);
  PatchChunk a = Chunk(1, 0, false, 9);
  EXPECT_TRUE(assembler.Add(a).empty());
  PatchChunk b = Chunk(2, 0, true, 9);
  std::vector<AssembledPatch> done = assembler.Add(b);
  ASSERT_EQ(done.size(), 2u);
  EXPECT_EQ(done[0].sequence_id, 1u);
  EXPECT_EQ(done[0].status.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(done[0].status.message().find("sequence_id"), std::string::npos);
  EXPECT_EQ(done[1].sequence_id, 2u);
  EXPECT_TRUE(done[1].status.ok());
  // A chunk of a new patch that does not start at 0 fails that patch.
  PatchChunk c = Chunk(3, 1, true, 9);
  done = assembler.Add(c);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0].status.code(), StatusCode::kInvalidArgument);
}

TEST(ServicePatchAssembler, TooManyPointsFreesThePatch) {
  PatchAssembler assembler(10);  // 30 coordinates
  PatchChunk a = Chunk(4, 0, false, 27);
  EXPECT_TRUE(assembler.Add(a).empty());
  PatchChunk b = Chunk(4, 1, false, 6);
  EXPECT_TRUE(assembler.Add(b).empty());
  PatchChunk c = Chunk(4, 2, true, 3);
  std::vector<AssembledPatch> done = assembler.Add(c);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0].status.code(), StatusCode::kResourceExhausted);
  EXPECT_NE(done[0].status.message().find("limit of 10 points (at chunk 1)"), std::string::npos)
      << done[0].status.message();
  EXPECT_EQ(done[0].request.cloud().xyz_f64_size(), 0);
}

TEST(ServicePatchAssembler, MixedPrecisionAndLateRequestAreErrors) {
  PatchAssembler assembler(100);
  PatchChunk a = Chunk(1, 0, false);
  a.add_xyz(1.f);
  EXPECT_TRUE(assembler.Add(a).empty());
  PatchChunk b = Chunk(1, 1, true, 3);
  std::vector<AssembledPatch> done = assembler.Add(b);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_NE(done[0].status.message().find("xyz_f64: patch 1 chunk 1 sends doubles"),
            std::string::npos)
      << done[0].status.message();

  PatchChunk c = Chunk(2, 0, false, 3);
  EXPECT_TRUE(assembler.Add(c).empty());
  PatchChunk d = Chunk(2, 1, true, 3);
  d.mutable_request();
  done = assembler.Add(d);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_NE(done[0].status.message().find("request: only chunk 0"), std::string::npos);

  PatchChunk e = Chunk(3, 0, true, 3);
  e.add_xyz(1.f);
  done = assembler.Add(e);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_NE(done[0].status.message().find("holds both"), std::string::npos);
}

TEST(ServicePatchAssembler, StreamEndingMidPatch) {
  PatchAssembler assembler(100);
  PatchChunk a = Chunk(8, 0, false, 3);
  EXPECT_TRUE(assembler.Add(a).empty());
  std::optional<AssembledPatch> unfinished = assembler.Finish();
  ASSERT_TRUE(unfinished.has_value());
  EXPECT_EQ(unfinished->sequence_id, 8u);
  EXPECT_NE(unfinished->status.message().find("stream ended"), std::string::npos);
  EXPECT_FALSE(assembler.Finish().has_value());
}

}  // namespace
}  // namespace clawplan::service
