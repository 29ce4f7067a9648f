// Calibration of the cell from touched points and flange poses (calibration.hpp).
#include "solepath/kinematics/calibration.hpp"

#include "number.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>

namespace solepath::kinematics {

namespace {

using detail::number;

std::string nth(std::size_t i) { return std::to_string(i + 1); }

Residuals residuals_of(std::vector<double> per_point) {
  Residuals r;
  double sum_squares = 0;
  for (std::size_t i = 0; i < per_point.size(); ++i) {
    sum_squares += per_point[i] * per_point[i];
    if (!(per_point[i] <= r.max_mm)) {  // NaN, from coordinates too large to square, counts as worst
      r.max_mm = per_point[i];
      r.worst = i;
    }
  }
  if (!per_point.empty()) r.rms_mm = std::sqrt(sum_squares / static_cast<double>(per_point.size()));
  r.per_point_mm = std::move(per_point);
  return r;
}

/// Refuses a residual that noise cannot explain, naming the point to measure again.
void check_outlier(const Residuals& r, const CalibrationOptions& options, const std::string& what) {
  const double limit = kOutlierNoiseFactor * options.noise_mm;
  if (!(r.max_mm <= limit)) {
    throw std::runtime_error(what + " " + nth(r.worst) + " is " + number(r.max_mm) +
                             " mm off the fit, more than " + number(kOutlierNoiseFactor) +
                             " x noise_mm (" + number(limit) + " mm): measure " + what + " " +
                             nth(r.worst) + " again (or state a larger noise)");
  }
}

void check_finite(const Eigen::Vector3d& p, std::size_t i, const std::string& what) {
  if (!p.allFinite()) throw std::invalid_argument(what + " " + nth(i) + " is not finite");
}

/// Finite coordinates can still overflow in a square (1e200 mm): no frame, rather than NaN.
void check_finite_result(bool finite) {
  if (!finite) {
    throw std::runtime_error("the fit overflowed: coordinates far beyond a robot cell's (mm expected)");
  }
}

/// Refuses points whose rms distance from their best-fitting line is below the lever the noise
/// needs: the rotation about that line would be guesswork.
void check_not_collinear(const std::vector<Eigen::Vector3d>& points, const CalibrationOptions& options,
                         const std::string& what) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : points) centroid += p;
  centroid /= static_cast<double>(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : points) scatter += (p - centroid) * (p - centroid).transpose();
  // Eigenvalues ascending: the two smallest sum the squared distances from the principal line.
  const Eigen::Vector3d eigenvalues = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvalues();
  const double off_line_rms =
      std::sqrt(std::max(0.0, eigenvalues[0] + eigenvalues[1]) / static_cast<double>(points.size()));
  const double lever = kMinLeverNoiseFactor * options.noise_mm;
  if (!(off_line_rms >= lever)) {
    throw std::runtime_error("the " + what + " lie within " + number(off_line_rms) +
                             " mm (rms) of one line, less than " + number(kMinLeverNoiseFactor) +
                             " x noise_mm (" + number(lever) +
                             " mm): measure points spread over the part, not along one edge");
  }
}

}  // namespace

void CalibrationOptions::validate() const {
  if (!(noise_mm > 0) || !std::isfinite(noise_mm)) {
    throw std::invalid_argument("noise_mm = " + number(noise_mm) + ": must be a positive number");
  }
}

FrameCalibration three_point_frame(const std::vector<Eigen::Vector3d>& points,
                                   const CalibrationOptions& options) {
  options.validate();
  if (points.size() != 3) {
    throw std::runtime_error("the three-point method takes exactly 3 points (the origin, a point "
                             "on +x, a point in the xy plane on the +y side), got " +
                             std::to_string(points.size()));
  }
  for (std::size_t i = 0; i < 3; ++i) check_finite(points[i], i, "point");
  const Eigen::Vector3d& origin = points[0];
  const double lever = kMinLeverNoiseFactor * options.noise_mm;
  const Eigen::Vector3d along_x = points[1] - origin;
  if (!(along_x.norm() >= lever)) {
    throw std::runtime_error("point 2 (on +x) is " + number(along_x.norm()) +
                             " mm from the origin, less than " + number(kMinLeverNoiseFactor) +
                             " x noise_mm (" + number(lever) + " mm): touch a point farther out on +x");
  }
  const Eigen::Vector3d x = along_x.normalized();
  const Eigen::Vector3d to_plane_point = points[2] - origin;
  // The plane point's offset from the x axis fixes y; only its perpendicular part counts.
  const Eigen::Vector3d off_axis = to_plane_point - to_plane_point.dot(x) * x;
  if (!(off_axis.norm() >= lever)) {
    throw std::runtime_error("point 3 (in the xy plane) is " + number(off_axis.norm()) +
                             " mm from the x axis, less than " + number(kMinLeverNoiseFactor) +
                             " x noise_mm (" + number(lever) +
                             " mm): touch a point farther out on the +y side");
  }
  const Eigen::Vector3d y = off_axis.normalized();
  FrameCalibration result;
  result.T.linear().col(0) = x;
  result.T.linear().col(1) = y;
  result.T.linear().col(2) = x.cross(y);
  result.T.translation() = origin;
  check_finite_result(result.T.matrix().allFinite());
  result.residuals = residuals_of({0, 0, 0});
  return result;
}

Eigen::Isometry3d fit_rigid(const std::vector<Eigen::Vector3d>& from,
                            const std::vector<Eigen::Vector3d>& to) {
  if (from.size() != to.size() || from.size() < 3) {
    throw std::invalid_argument("fit_rigid: needs two lists of the same size, at least 3");
  }
  const double n = static_cast<double>(from.size());
  Eigen::Vector3d centroid_from = Eigen::Vector3d::Zero(), centroid_to = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) {
    centroid_from += from[i];
    centroid_to += to[i];
  }
  centroid_from /= n;
  centroid_to /= n;
  // Cross-covariance H = sum (f - cf)(t - ct)^T = U S V^T; the rotation maximising
  // trace(R H) is V U^T, with the last axis flipped when that would be a reflection.
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) {
    H += (from[i] - centroid_from) * (to[i] - centroid_to).transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d& U = svd.matrixU();
  const Eigen::Matrix3d& V = svd.matrixV();
  Eigen::Vector3d d(1, 1, (V * U.transpose()).determinant() < 0 ? -1 : 1);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = V * d.asDiagonal() * U.transpose();
  T.translation() = centroid_to - T.linear() * centroid_from;
  return T;
}

FrameCalibration fit_frame(const std::vector<Eigen::Vector3d>& from,
                           const std::vector<Eigen::Vector3d>& to,
                           const CalibrationOptions& options) {
  options.validate();
  if (from.size() != to.size()) throw std::invalid_argument("fit_frame: lists of different sizes");
  if (from.size() < 3) {
    throw std::runtime_error("a least-squares frame needs at least 3 point pairs, got " +
                             std::to_string(from.size()) + ": measure more points");
  }
  for (std::size_t i = 0; i < from.size(); ++i) {
    check_finite(from[i], i, "point");
    check_finite(to[i], i, "point");
  }
  check_not_collinear(from, options, "points");
  check_not_collinear(to, options, "measured points");
  FrameCalibration result;
  result.T = fit_rigid(from, to);
  check_finite_result(result.T.matrix().allFinite());
  std::vector<double> per_point;
  for (std::size_t i = 0; i < from.size(); ++i) per_point.push_back((result.T * from[i] - to[i]).norm());
  result.residuals = residuals_of(std::move(per_point));
  check_outlier(result.residuals, options, "point");
  return result;
}

TcpCalibration calibrate_tcp_position(const std::vector<Eigen::Isometry3d>& T_base_flange,
                                      const CalibrationOptions& options) {
  options.validate();
  const std::size_t n = T_base_flange.size();
  if (n < 4) {
    throw std::runtime_error("the 4-point TCP needs at least 4 flange poses touching one point, got " +
                             std::to_string(n) + ": touch the point from more directions");
  }
  // Unknowns [p_flange_tcp; p_base_point]: R_i p_flange_tcp - p_base_point = -t_i per pose.
  Eigen::MatrixXd A(3 * n, 6);
  Eigen::VectorXd b(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!T_base_flange[i].matrix().allFinite()) {
      throw std::invalid_argument("pose " + nth(i) + " is not finite");
    }
    const Eigen::Index row = static_cast<Eigen::Index>(3 * i);
    A.block<3, 3>(row, 0) = T_base_flange[i].linear();
    A.block<3, 3>(row, 3) = -Eigen::Matrix3d::Identity();
    b.segment<3>(row) = -T_base_flange[i].translation();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const double smallest = svd.singularValues()(5);
  TcpCalibration result;
  result.noise_gain = smallest > 0 ? 1 / smallest : INFINITY;
  if (!(result.noise_gain <= kMaxTcpNoiseGain)) {
    throw std::runtime_error(
        "the flange poses are too alike: they leave the tip's position " + number(result.noise_gain) +
        " x as uncertain as the measurement (at most " + number(kMaxTcpNoiseGain) +
        "): touch the point again with the gun tilted about two different axes, 20 to 40 deg "
        "each way");
  }
  const Eigen::VectorXd x = svd.solve(b);
  result.p_flange_tcp = x.head<3>();
  result.p_base_point = x.tail<3>();
  check_finite_result(x.allFinite());
  std::vector<double> per_pose;
  for (const auto& T : T_base_flange) per_pose.push_back((T * result.p_flange_tcp - result.p_base_point).norm());
  result.residuals = residuals_of(std::move(per_pose));
  check_outlier(result.residuals, options, "pose");
  return result;
}

TcpOrientation calibrate_tcp_orientation(const TcpCalibration& position,
                                         const std::vector<AxisPose>& poses,
                                         const CalibrationOptions& options) {
  options.validate();
  const double lever = kMinLeverNoiseFactor * options.noise_mm;
  // The fixed point as each pose's flange sees it, relative to the tip.
  std::vector<Eigen::Vector3d> offsets;
  Eigen::Vector3d sum_z = Eigen::Vector3d::Zero(), sum_x = Eigen::Vector3d::Zero();
  int count_z = 0, count_x = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (!poses[i].T_base_flange.matrix().allFinite()) {
      throw std::invalid_argument("axis pose " + nth(i) + " is not finite");
    }
    const Eigen::Vector3d d = poses[i].T_base_flange.inverse() * position.p_base_point - position.p_flange_tcp;
    if (!(d.norm() >= lever)) {
      throw std::runtime_error("axis pose " + nth(i) + " puts the point " + number(d.norm()) +
                               " mm from the tip, less than " + number(kMinLeverNoiseFactor) +
                               " x noise_mm (" + number(lever) +
                               " mm): move the tool farther along its axis");
    }
    offsets.push_back(d);
    if (poses[i].axis == ToolAxis::z) {
      sum_z += d.normalized();
      ++count_z;
    } else {
      sum_x += d.normalized();
      ++count_x;
    }
  }
  if (count_z == 0 || count_x == 0) {
    throw std::runtime_error("the orientation needs at least one pose with the point on the tool's "
                             "+z axis and one on its +x side, got " + std::to_string(count_z) +
                             " z and " + std::to_string(count_x) + " x");
  }
  // Unit directions that largely cancel (the mean's length below 0.5: 60 deg apart and more)
  // are poses moved the wrong way, not noise.
  for (const auto& [sum, count, name] : {std::tuple{sum_z, count_z, "z"}, std::tuple{sum_x, count_x, "x"}}) {
    if (!(sum.norm() >= 0.5 * count)) {
      throw std::runtime_error(std::string("the ") + name + " poses put the point in different "
                               "directions from the tip: move the tool along its own +" + name +
                               " each time, the point ahead of it");
    }
  }
  const Eigen::Vector3d z = sum_z.normalized();
  const Eigen::Vector3d x_measured = sum_x.normalized();
  const Eigen::Vector3d x_perpendicular = x_measured - x_measured.dot(z) * z;
  // sin 30 deg = 0.5: closer to z than that, x's small perpendicular part is mostly noise.
  if (!(x_perpendicular.norm() >= 0.5)) {
    throw std::runtime_error("the x poses put the point within 30 deg of the tool's z axis: move "
                             "the tool along its own x, about perpendicular to z");
  }
  const Eigen::Vector3d x = x_perpendicular.normalized();
  TcpOrientation result;
  check_finite_result(z.allFinite() && x.allFinite());
  result.R_flange_tcp.col(0) = x;
  result.R_flange_tcp.col(1) = z.cross(x);
  result.R_flange_tcp.col(2) = z;
  const Eigen::Vector3d y = result.R_flange_tcp.col(1);
  std::vector<double> per_pose;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector3d& d = offsets[i];
    per_pose.push_back(poses[i].axis == ToolAxis::z ? (d - d.dot(z) * z).norm() : std::abs(d.dot(y)));
  }
  result.residuals = residuals_of(std::move(per_pose));
  check_outlier(result.residuals, options, "axis pose");
  return result;
}

}  // namespace solepath::kinematics
