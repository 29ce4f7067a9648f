// Calibration of the cell from touched points and flange poses (docs/calibration.md): where the
// mesh lies in the robot base (three-point frame, or a least-squares fit of known points), where
// the gun tip is on the flange (the vendors' 4-point and 6-point methods), where a scanner's
// frame lies in the base (a least-squares fit of point pairs). Eigen only.
//
// Units mm and rad. Every function refuses input it cannot determine the answer from - too few
// points, points (nearly) on one line, poses too alike, a residual far above the stated noise -
// with std::runtime_error whose one-line message says what to measure again (points and poses
// numbered from 1 in the order given), and bad options with std::invalid_argument.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <vector>

namespace solepath::kinematics {

struct CalibrationOptions {
  /// The standard deviation of one measured coordinate, per axis (for point pairs: of the two
  /// measurements together). Sets how far apart the points must be and which residual is too
  /// large (kOutlierNoiseFactor, kMinLeverNoiseFactor).
  double noise_mm = 0.2;
  void validate() const;
};

/// A point's residual larger than this many times noise_mm is a measuring mistake, not noise
/// (a residual's length exceeds 6 sigma with a probability below 1e-6 for Gaussian noise).
inline constexpr double kOutlierNoiseFactor = 6;
/// The points that fix a direction must lie at least this many times noise_mm apart (the
/// direction is then known to about 1/50 rad per unit of noise, 1.1 deg at the worst).
inline constexpr double kMinLeverNoiseFactor = 50;
/// The 4-point TCP: refused when the poses leave the tip's position more than this many times
/// as uncertain as the measurement itself (1 / the smallest singular value of the system).
inline constexpr double kMaxTcpNoiseGain = 10;

struct Residuals {
  std::vector<double> per_point_mm;  ///< one per point or pose, in the order given
  double rms_mm = 0;
  double max_mm = 0;
  std::size_t worst = 0;  ///< index of the largest
};

struct FrameCalibration {
  /// T_to_from: the frame of the `from` coordinates in the `to` frame (T_base_mesh,
  /// T_base_scanner).
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  Residuals residuals;
};

/// The three-point frame: origin at `origin`, x towards `on_x`, `in_xy` in the xy plane on the
/// +y side, z = x cross y (orthonormal, right-handed). All three points in the base frame; the
/// result is T_base_frame. Its residuals are all 0 (three points fix the frame exactly); refused
/// when on_x is closer than kMinLeverNoiseFactor * noise to the origin or in_xy that close to
/// the x axis.
FrameCalibration three_point_frame(const std::vector<Eigen::Vector3d>& points,
                                   const CalibrationOptions& options);

/// The rigid transform T minimising sum |T * from[i] - to[i]|^2 (Kabsch: SVD of the
/// cross-covariance, with the reflection fixed so det R = +1). No checks beyond equal sizes >= 3;
/// fit_frame is the checked version.
Eigen::Isometry3d fit_rigid(const std::vector<Eigen::Vector3d>& from,
                            const std::vector<Eigen::Vector3d>& to);

/// fit_rigid with its residuals |T * from[i] - to[i]|, refusing fewer than 3 pairs, `from`
/// points (or `to` points) within kMinLeverNoiseFactor * noise of one line, and a residual above
/// kOutlierNoiseFactor * noise (naming the pair).
FrameCalibration fit_frame(const std::vector<Eigen::Vector3d>& from,
                           const std::vector<Eigen::Vector3d>& to,
                           const CalibrationOptions& options);

struct TcpCalibration {
  Eigen::Vector3d p_flange_tcp = Eigen::Vector3d::Zero();  ///< the tip on the flange
  Eigen::Vector3d p_base_point = Eigen::Vector3d::Zero();  ///< the fixed point it touched
  /// |T_base_flange[i] * p_flange_tcp - p_base_point| per pose.
  Residuals residuals;
  /// How much the poses amplify the noise into the tip's position (1 / the smallest singular
  /// value of the linear system); the tip is known to about noise_mm times this.
  double noise_gain = 0;
};

/// The 4-point TCP: >= 4 flange poses T_base_flange whose tool tips all touch one fixed point.
/// Solves T_base_flange[i] * p_flange_tcp = p_base_point for both unknowns by linear least
/// squares; refused with fewer than 4 poses, when the poses are too alike (noise_gain above
/// kMaxTcpNoiseGain) or when a pose misses the common point by more than kOutlierNoiseFactor *
/// noise.
TcpCalibration calibrate_tcp_position(const std::vector<Eigen::Isometry3d>& T_base_flange,
                                      const CalibrationOptions& options);

enum class ToolAxis { x, z };

/// One pose of the 6-point method's orientation part: the flange pose at which the fixed point
/// of the 4-point method lies on the tool's +z axis (ahead of the gun, as it points) or, for x,
/// on the +x side of the tool's xz plane - at least kMinLeverNoiseFactor * noise from the tip.
struct AxisPose {
  ToolAxis axis = ToolAxis::z;
  Eigen::Isometry3d T_base_flange = Eigen::Isometry3d::Identity();
};

struct TcpOrientation {
  Eigen::Matrix3d R_flange_tcp = Eigen::Matrix3d::Identity();
  /// Per axis pose: the fixed point's distance from the fitted +z axis (z poses) or from the
  /// fitted xz plane (x poses). Zero with one pose of each.
  Residuals residuals;
};

/// The 6-point method's orientation from the 4-point result and >= 1 pose per axis; z is the
/// mean direction of the z poses, x the mean of the x poses made perpendicular to z, y = z x x.
/// Refused without a pose of each axis, with a point too near the tip, with x within 30 deg of z
/// and with a residual above kOutlierNoiseFactor * noise.
TcpOrientation calibrate_tcp_orientation(const TcpCalibration& position,
                                         const std::vector<AxisPose>& poses,
                                         const CalibrationOptions& options);

}  // namespace solepath::kinematics
