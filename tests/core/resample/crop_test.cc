// CropToRect and Rect validation.
#include "clawplan/resample/crop.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace clawplan {
namespace {

PointPatch Grid(std::size_t w, std::size_t h, double step) {
  PointPatch p;
  p.width = w;
  p.height = h;
  p.origin = Eigen::Vector3d(0.5, 0.25, -1.0);
  p.source = "grid.pcd";
  for (std::size_t r = 0; r < h; ++r) {
    for (std::size_t c = 0; c < w; ++c) {
      p.points.emplace_back(static_cast<double>(c) * step, static_cast<double>(r) * step,
                            static_cast<double>(r * w + c));
    }
  }
  return p;
}

TEST(CropToRect, OrganizedGridGivesOrganizedBlock) {
  const PointPatch in = Grid(10, 8, 1.0);
  Result<PointPatch> out = CropToRect(in, Rect{2.0, 5.5, 1.0, 3.0});
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  EXPECT_EQ(out->width, 4u);   // columns 2..5
  EXPECT_EQ(out->height, 3u);  // rows 1..3 (closed: 3.0 is kept)
  ASSERT_TRUE(out->organized());
  EXPECT_EQ(out->origin, in.origin);
  EXPECT_EQ(out->source, in.source);
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 4; ++c) {
      EXPECT_EQ(out->points[r * 4 + c], in.points[(r + 1) * 10 + c + 2]);
    }
  }
}

TEST(CropToRect, DegenerateRectangleKeepsAColumn) {
  const PointPatch in = Grid(5, 4, 1.0);
  Result<PointPatch> out = CropToRect(in, Rect{3.0, 3.0, 0.0, 100.0});
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  EXPECT_EQ(out->width, 1u);
  EXPECT_EQ(out->height, 4u);
}

TEST(CropToRect, NonBlockSelectionIsUnorganized) {
  PointPatch in = Grid(6, 6, 1.0);
  in.points[2 * 6 + 2].x() = 100.0;  // pushes one inner point out of the rect
  Result<PointPatch> out = CropToRect(in, Rect{0.0, 5.0, 0.0, 5.0});
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  EXPECT_EQ(out->size(), 35u);
  EXPECT_FALSE(out->organized());
  EXPECT_EQ(out->width, 0u);
  // Order is preserved.
  EXPECT_EQ(out->points[13], in.points[13]);
  EXPECT_EQ(out->points[14], in.points[15]);
}

TEST(CropToRect, UnorganizedKeepsOrder) {
  PointPatch in;
  in.points = {{0, 0, 1}, {5, 5, 2}, {1, 1, 3}, {-1, 0.5, 4}, {0.5, 0.5, 5}};
  Result<PointPatch> out = CropToRect(in, Rect{0.0, 1.0, 0.0, 1.0});
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  ASSERT_EQ(out->size(), 3u);
  EXPECT_EQ(out->points[0].z(), 1.0);
  EXPECT_EQ(out->points[1].z(), 3.0);
  EXPECT_EQ(out->points[2].z(), 5.0);
  EXPECT_FALSE(out->organized());
}

TEST(CropToRect, Errors) {
  const PointPatch in = Grid(4, 4, 1.0);
  Result<PointPatch> r = CropToRect(PointPatch{}, Rect{0, 1, 0, 1});
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("empty"), std::string::npos);

  r = CropToRect(in, Rect{10.0, 11.0, 0.0, 1.0});
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("contains no point"), std::string::npos)
      << r.status().message();

  r = CropToRect(in, Rect{2.0, 1.0, 0.0, 1.0});
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("crop.x_min"), std::string::npos) << r.status().message();

  r = CropToRect(in, Rect{0.0, 1.0, 0.5, 0.25});
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("crop.y_min"), std::string::npos);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  r = CropToRect(in, Rect{0.0, 1.0, 0.0, nan});
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("crop.y_max"), std::string::npos);
  r = CropToRect(in, Rect{-inf, 1.0, 0.0, 1.0});
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("crop.x_min"), std::string::npos);

  PointPatch bad = in;
  bad.points[9].y() = nan;
  r = CropToRect(bad, Rect{0, 10, 0, 10});
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("point 9"), std::string::npos) << r.status().message();
}

TEST(Rect, ContainsIsClosedAndRejectsNan) {
  const Rect r{0.0, 1.0, -1.0, 0.0};
  EXPECT_TRUE(r.Contains(0.0, -1.0));
  EXPECT_TRUE(r.Contains(1.0, 0.0));
  EXPECT_FALSE(r.Contains(std::nextafter(1.0, 2.0), 0.0));
  EXPECT_FALSE(r.Contains(std::numeric_limits<double>::quiet_NaN(), 0.0));
  EXPECT_TRUE(ValidateRect(r, "roi").ok());
  const Status s = ValidateRect(Rect{0, 1, 3, 2}, "roi");
  EXPECT_NE(s.message().find("roi.y_min"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace clawplan
