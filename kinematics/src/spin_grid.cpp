// The spin samples of solve_ik's search: reference frames carried along the path by parallel
// transport, with the holonomy of a closed loop spread over its steps (spin_grid.hpp).
#include "spin_grid.hpp"

#include <cmath>
#include <numbers>

namespace solepath::kinematics::detail {

namespace {

constexpr double kTurn = 2 * std::numbers::pi;

/// The frame `from` carried to the tool axis `z` by the smallest rotation (parallel transport).
Eigen::Matrix3d transported(const Eigen::Matrix3d& from, const Eigen::Vector3d& z,
                            const Eigen::Vector3d& fallback_x) {
  const Eigen::Vector3d carried = Eigen::Quaterniond::FromTwoVectors(from.col(2), z) * from.col(0);
  Eigen::Vector3d x = carried - carried.dot(z) * z;
  if (x.norm() < 1e-9) x = fallback_x;  // cannot happen for unit axes
  x.normalize();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

}  // namespace

SpinGrid make_grid(const std::vector<Eigen::Isometry3d>& T_base_tcp, int samples, bool closes) {
  SpinGrid grid;
  grid.samples = samples;
  grid.reference = T_base_tcp;
  for (int k = 0; k < samples; ++k) {
    grid.cos_k.push_back(std::cos(kTurn * k / samples));
    grid.sin_k.push_back(std::sin(kTurn * k / samples));
  }
  if (samples == 1) return grid;
  const std::size_t n = grid.reference.size();
  for (std::size_t i = 1; i < n; ++i) {
    grid.reference[i].linear() = transported(grid.reference[i - 1].linear(),
                                             T_base_tcp[i].linear().col(2),
                                             T_base_tcp[i].linear().col(0));
  }
  if (!closes || n < 2) return grid;
  // The holonomy: the turn about the first tool axis from R_ref[0]'s x to the last reference's
  // x carried there.
  const Eigen::Matrix3d& R0 = grid.reference[0].linear();
  const Eigen::Vector3d back =
      transported(grid.reference[n - 1].linear(), R0.col(2), R0.col(0)).col(0);
  const double holonomy = std::atan2(back.dot(R0.col(1)), back.dot(R0.col(0)));
  for (std::size_t i = 1; i < n; ++i) {
    // Turning a frame about its own z commutes with carrying it to the next axis, so turning
    // reference i by -holonomy * i / n takes exactly holonomy / n out of every step.
    const double a = -holonomy * double(i) / double(n);
    Eigen::Matrix3d R = grid.reference[i].linear();
    const Eigen::Vector3d x = std::cos(a) * R.col(0) + std::sin(a) * R.col(1);
    R.col(1) = R.col(2).cross(x);
    R.col(0) = x;
    grid.reference[i].linear() = R;
  }
  return grid;
}

}  // namespace solepath::kinematics::detail
