// PointsView: read-only access to xyz points that someone else owns.
//
// In the spirit of nanoflann's dataset adaptors, the discriminator reads
// points through this view, so callers can feed their own buffers (a
// PointPatch, a packed protobuf array converted to doubles, a strided array
// of structs) without an intermediate copy. The view never owns memory: the
// buffer must outlive it.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace clawplan {

class PointsView {
 public:
  PointsView() = default;
  // `xyz` points at x of point 0; point i's x is xyz[i * stride], followed
  // by y and z. stride is in doubles and at least 3.
  PointsView(const double* xyz, std::size_t count, std::size_t stride = 3)
      : xyz_(xyz), count_(count), stride_(stride) {}
  PointsView(const std::vector<Eigen::Vector3d>& points)  // NOLINT: implicit
      : xyz_(points.empty() ? nullptr : points.data()->data()), count_(points.size()), stride_(3) {}

  std::size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }
  Eigen::Vector3d operator[](std::size_t i) const {
    const double* p = xyz_ + i * stride_;
    return Eigen::Vector3d(p[0], p[1], p[2]);
  }
  double x(std::size_t i) const { return xyz_[i * stride_]; }
  double y(std::size_t i) const { return xyz_[i * stride_ + 1]; }
  double z(std::size_t i) const { return xyz_[i * stride_ + 2]; }

 private:
  const double* xyz_ = nullptr;
  std::size_t count_ = 0;
  std::size_t stride_ = 3;
};

}  // namespace clawplan
