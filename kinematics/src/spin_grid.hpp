// Internal to the kinematics module: the spin samples of solve_ik's search (ik.cpp), defined in
// spin_grid.cpp.
#pragma once

#include <vector>

#include <Eigen/Geometry>

namespace solepath::kinematics::detail {

/// The poses of a search and their spin samples. With a free spin, sample k of pose i is the
/// reference frame R_ref[i] turned by 2 pi k / samples about its z axis; R_ref[0] is the first
/// input pose and each next reference is the previous one carried to the next tool axis by the
/// smallest rotation (parallel transport), so one sample keeps the spin nearly constant in space.
/// On a closed loop, transport round the loop does not come back to R_ref[0]: carried from the
/// last pose to the first, the x axis has turned about the first tool axis by the loop's
/// holonomy (the solid angle the tool axis sweeps; tens of degrees with a lead, whatever the
/// spacing). A path that keeps one sample would then need that whole turn in its closing step,
/// and a search that may only move to a neighbouring sample per pose (a 10 deg spin step at 36
/// samples, more than a 5 deg step bound allows) cannot spread it. So the holonomy is spread
/// evenly over the loop's steps instead: reference i is turned back by holonomy * i / n, and
/// every step, the closing one included, carries sample k to sample k.
struct SpinGrid {
  int samples = 1;
  std::vector<Eigen::Isometry3d> reference;
  std::vector<double> cos_k, sin_k;

  Eigen::Isometry3d pose(int i, int k) const {
    Eigen::Isometry3d T = reference[i];
    if (k == 0) return T;
    const Eigen::Vector3d x = reference[i].linear().col(0), y = reference[i].linear().col(1);
    T.linear().col(0) = cos_k[k] * x + sin_k[k] * y;
    T.linear().col(1) = -sin_k[k] * x + cos_k[k] * y;
    return T;
  }
};

/// The grid of `samples` spins per pose of T_base_tcp; with `closes` (a closed loop of two or
/// more poses) the transport's holonomy is spread over the loop's steps.
SpinGrid make_grid(const std::vector<Eigen::Isometry3d>& T_base_tcp, int samples, bool closes);

}  // namespace solepath::kinematics::detail
