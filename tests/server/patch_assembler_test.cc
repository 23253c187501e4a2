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

// --- Multi-scale planning units: chunks with fine_patch = k append to
// request.fine_patches[k - 1] ---

// Chunk 0 of a planning unit: a request with `fine_patches` fine patches
// (named "p1", "p2", ...; their metadata only) and `doubles` cloud values.
PatchChunk UnitChunk0(std::uint64_t seq, int fine_patches, int doubles) {
  PatchChunk c = Chunk(seq, 0, false, doubles);
  for (int k = 1; k <= fine_patches; ++k) {
    grasp::v1::FinePatch* fp = c.mutable_request()->add_fine_patches();
    fp->set_name("p" + std::to_string(k));
    fp->mutable_cloud()->mutable_origin_m()->set_x(k);
  }
  return c;
}

std::vector<double> Values(const google::protobuf::RepeatedField<double>& v) {
  return {v.begin(), v.end()};
}

TEST(ServicePatchAssembler, FinePatchChunksAppendToTheirFinePatch) {
  PatchAssembler assembler(100);
  PatchChunk c0 = UnitChunk0(3, 2, 6);
  // Points already in chunk 0's request come first, as for the cloud.
  c0.mutable_request()->mutable_fine_patches(1)->mutable_cloud()->add_xyz_f64(-1);
  c0.mutable_request()->mutable_fine_patches(1)->mutable_cloud()->add_xyz_f64(-2);
  c0.mutable_request()->mutable_fine_patches(1)->mutable_cloud()->add_xyz_f64(-3);
  EXPECT_TRUE(assembler.Add(c0).empty());
  PatchChunk c1 = Chunk(3, 1, false, 3);  // the cloud again
  EXPECT_TRUE(assembler.Add(c1).empty());
  PatchChunk c2 = Chunk(3, 2, false, 6);
  c2.set_fine_patch(1);
  EXPECT_TRUE(assembler.Add(c2).empty());
  PatchChunk c3 = Chunk(3, 3, false, 3);
  c3.set_fine_patch(2);
  EXPECT_TRUE(assembler.Add(c3).empty());
  PatchChunk c4 = Chunk(3, 4, true, 6);
  c4.set_fine_patch(1);
  std::vector<AssembledPatch> done = assembler.Add(c4);
  ASSERT_EQ(done.size(), 1u);
  ASSERT_TRUE(done[0].status.ok()) << done[0].status.ToString();
  EXPECT_EQ(done[0].chunks, 5u);
  const grasp::v1::AnalyzeRequest& r = done[0].request;
  EXPECT_EQ(Values(r.cloud().xyz_f64()), (std::vector<double>{0, 1, 2, 3, 4, 5, 0, 1, 2}));
  ASSERT_EQ(r.fine_patches_size(), 2);
  EXPECT_EQ(r.fine_patches(0).name(), "p1");
  EXPECT_EQ(r.fine_patches(0).cloud().origin_m().x(), 1);
  EXPECT_EQ(Values(r.fine_patches(0).cloud().xyz_f64()),
            (std::vector<double>{0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(r.fine_patches(1).name(), "p2");
  EXPECT_EQ(r.fine_patches(1).cloud().origin_m().x(), 2);
  EXPECT_EQ(Values(r.fine_patches(1).cloud().xyz_f64()),
            (std::vector<double>{-1, -2, -3, 0, 1, 2}));
  EXPECT_EQ(r.fine_patches(1).cloud().xyz_size(), 0);
}

TEST(ServicePatchAssembler, FloatFinePatchChunksFollowTheUnitsPrecision) {
  PatchAssembler assembler(100);
  PatchChunk c0 = UnitChunk0(4, 1, 0);
  for (float v : {1.f, 2.f, 3.f}) c0.add_xyz(v);
  EXPECT_TRUE(assembler.Add(c0).empty());
  PatchChunk c1 = Chunk(4, 1, true);
  c1.set_fine_patch(1);
  for (float v : {4.f, 5.f, 6.f}) c1.add_xyz(v);
  std::vector<AssembledPatch> done = assembler.Add(c1);
  ASSERT_EQ(done.size(), 1u);
  ASSERT_TRUE(done[0].status.ok()) << done[0].status.ToString();
  EXPECT_EQ(done[0].request.cloud().xyz_size(), 3);
  ASSERT_EQ(done[0].request.fine_patches(0).cloud().xyz_size(), 3);
  EXPECT_EQ(done[0].request.fine_patches(0).cloud().xyz(2), 6.f);

  // Doubles for the fine patch of a float unit: the mixed-precision error.
  PatchChunk d0 = UnitChunk0(5, 1, 0);
  d0.add_xyz(1.f);
  EXPECT_TRUE(assembler.Add(d0).empty());
  PatchChunk d1 = Chunk(5, 1, true, 3);
  d1.set_fine_patch(1);
  done = assembler.Add(d1);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0].status.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(done[0].status.message().find("xyz_f64: patch 5 chunk 1 sends doubles"),
            std::string::npos)
      << done[0].status.message();
}

TEST(ServicePatchAssembler, FinePatchBeyondChunkZerosFinePatchesIsInvalidArgument) {
  PatchAssembler assembler(100);
  PatchChunk c0 = UnitChunk0(6, 2, 3);
  EXPECT_TRUE(assembler.Add(c0).empty());
  PatchChunk c1 = Chunk(6, 1, false, 3);
  c1.set_fine_patch(3);
  EXPECT_TRUE(assembler.Add(c1).empty());
  PatchChunk c2 = Chunk(6, 2, true, 3);  // dropped: the patch already failed
  std::vector<AssembledPatch> done = assembler.Add(c2);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0].sequence_id, 6u);
  EXPECT_EQ(done[0].status.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(done[0].status.message().rfind("fine_patch: patch 6 chunk 1 appends to fine patch 3 "
                                           "but chunk 0's request has 2 fine_patches",
                                           0),
            0u)
      << done[0].status.message();
  EXPECT_EQ(done[0].request.cloud().xyz_f64_size(), 0);  // freed

  // Chunk 0 itself, without a request: no fine patch to append to.
  PatchChunk lone = Chunk(7, 0, true, 3);
  lone.set_fine_patch(1);
  done = assembler.Add(lone);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0].status.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(done[0].status.message().find("fine_patch: patch 7 chunk 0 appends to fine patch 1"),
            std::string::npos)
      << done[0].status.message();
  // The next unit is unaffected.
  PatchChunk next = UnitChunk0(8, 1, 9);
  next.set_last(true);
  done = assembler.Add(next);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_TRUE(done[0].status.ok()) << done[0].status.ToString();
}

TEST(ServicePatchAssembler, MaxPointsCountsTheFinePatchesPoints) {
  PatchAssembler assembler(10);  // 30 coordinates
  // 4 cloud points in chunk 0, 3 more in a fine patch's request cloud.
  PatchChunk c0 = UnitChunk0(2, 1, 12);
  for (int i = 0; i < 9; ++i) {
    c0.mutable_request()->mutable_fine_patches(0)->mutable_cloud()->add_xyz_f64(i);
  }
  EXPECT_TRUE(assembler.Add(c0).empty());
  PatchChunk c1 = Chunk(2, 1, false, 9);  // 10 points: at the limit
  c1.set_fine_patch(1);
  EXPECT_TRUE(assembler.Add(c1).empty());
  PatchChunk c2 = Chunk(2, 2, true, 3);  // 11
  c2.set_fine_patch(1);
  std::vector<AssembledPatch> done = assembler.Add(c2);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0].status.code(), StatusCode::kResourceExhausted);
  EXPECT_NE(done[0].status.message().find("patch 2: more than the limit of 10 points (at chunk 2)"),
            std::string::npos)
      << done[0].status.message();
  EXPECT_EQ(done[0].request.fine_patches_size(), 0);  // freed

  // Over the limit in chunk 0 already, counting the fine patches' request clouds.
  PatchChunk big = UnitChunk0(3, 2, 15);
  for (int k = 0; k < 2; ++k) {
    for (int i = 0; i < 9; ++i) {
      big.mutable_request()->mutable_fine_patches(k)->mutable_cloud()->add_xyz_f64(i);
    }
  }
  big.set_last(true);
  done = assembler.Add(big);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0].status.code(), StatusCode::kResourceExhausted);
  EXPECT_NE(done[0].status.message().find("(at chunk 0)"), std::string::npos)
      << done[0].status.message();
}

}  // namespace
}  // namespace clawplan::service
