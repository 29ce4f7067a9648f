// Calibration against synthetic truth: exact data give the exact frame or tip; noisy data give a
// fit as good as an independent least-squares method (Horn's quaternion method, written here)
// judged where the frame is used; degenerate data are refused.
#include "solepath/kinematics/calibration.hpp"
#include "test_common.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

namespace solepath::kinematics {
namespace {

constexpr double kExact = 1e-9;  // the brief's "exact answer", mm and unit-vector entries
constexpr double kNoiseMm = 0.05;
constexpr int kTrials = 100;
constexpr double deg = std::numbers::pi / 180;

using Points = std::vector<Eigen::Vector3d>;

Eigen::Isometry3d pose(const Eigen::Vector3d& t, const Eigen::Vector3d& axis, double angle) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  T.translation() = t;
  return T;
}

Eigen::Isometry3d random_pose(std::mt19937& rng, double reach_mm) {
  std::uniform_real_distribution<double> unit(-1, 1);
  const Eigen::Vector3d axis(unit(rng), unit(rng), unit(rng) + 0.01);
  return pose(Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) * reach_mm, axis,
              unit(rng) * std::numbers::pi);
}

Eigen::Vector3d noise(std::mt19937& rng, double sigma) {
  std::normal_distribution<double> n(0, sigma);
  return {n(rng), n(rng), n(rng)};
}

double max_entry_difference(const Eigen::Isometry3d& A, const Eigen::Isometry3d& B) {
  return std::max((A.linear() - B.linear()).cwiseAbs().maxCoeff(),
                  (A.translation() - B.translation()).cwiseAbs().maxCoeff());
}

/// Horn (1987), closed-form absolute orientation with unit quaternions: the rotation is the
/// eigenvector of the largest eigenvalue of the 4 x 4 matrix built from the cross-covariance.
/// A method independent of the library's SVD, for the reference error.
Eigen::Isometry3d horn_fit(const Points& from, const Points& to) {
  Eigen::Vector3d cf = Eigen::Vector3d::Zero(), ct = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) {
    cf += from[i];
    ct += to[i];
  }
  cf /= static_cast<double>(from.size());
  ct /= static_cast<double>(to.size());
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();  // S(a, b) = sum f_a t_b
  for (std::size_t i = 0; i < from.size(); ++i) S += (from[i] - cf) * (to[i] - ct).transpose();
  const double xx = S(0, 0), xy = S(0, 1), xz = S(0, 2), yx = S(1, 0), yy = S(1, 1), yz = S(1, 2),
               zx = S(2, 0), zy = S(2, 1), zz = S(2, 2);
  Eigen::Matrix4d N;
  N << xx + yy + zz, yz - zy, zx - xz, xy - yx,
       yz - zy, xx - yy - zz, xy + yx, zx + xz,
       zx - xz, xy + yx, -xx + yy - zz, yz + zy,
       xy - yx, zx + xz, yz + zy, -xx - yy + zz;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(N);
  const Eigen::Vector4d q = eigen.eigenvectors().col(3);  // ascending: the last is the largest
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  T.translation() = ct - T.linear() * cf;
  return T;
}

/// The corners and the centre of a box: where a frame's error matters.
Points box_points(const Eigen::Vector3d& low, const Eigen::Vector3d& high) {
  Points points{(low + high) / 2};
  for (int corner = 0; corner < 8; ++corner) {
    points.emplace_back(corner & 1 ? high.x() : low.x(), corner & 2 ? high.y() : low.y(),
                        corner & 4 ? high.z() : low.z());
  }
  return points;
}

/// The largest displacement of the region's points between two frames.
double error_on(const Points& region, const Eigen::Isometry3d& fitted, const Eigen::Isometry3d& truth) {
  double worst = 0;
  for (const auto& p : region) worst = std::max(worst, (fitted * p - truth * p).norm());
  return worst;
}

Points random_points_in(std::mt19937& rng, const Eigen::Vector3d& low, const Eigen::Vector3d& high,
                        int count) {
  std::uniform_real_distribution<double> unit(0, 1);
  Points points;
  for (int i = 0; i < count; ++i) {
    points.emplace_back(low.x() + unit(rng) * (high.x() - low.x()),
                        low.y() + unit(rng) * (high.y() - low.y()),
                        low.z() + unit(rng) * (high.z() - low.z()));
  }
  return points;
}

CalibrationOptions with_noise(double noise_mm) {
  CalibrationOptions options;
  options.noise_mm = noise_mm;
  return options;
}

// ---- three-point frame ----------------------------------------------------------------------

TEST(ThreePointFrame, ExactPointsGiveTheExactFrame) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Isometry3d T_base_mesh = random_pose(rng, 800);
    // The +x point anywhere on +x, the plane point anywhere on the +y side.
    const Points touched = {T_base_mesh * Eigen::Vector3d(0, 0, 0),
                            T_base_mesh * Eigen::Vector3d(180, 0, 0),
                            T_base_mesh * Eigen::Vector3d(-40, 95, 0)};
    const FrameCalibration fit = three_point_frame(touched, {});
    EXPECT_LT(max_entry_difference(fit.T, T_base_mesh), kExact) << "trial " << trial;
    EXPECT_NEAR(fit.T.linear().determinant(), 1, kExact);
    EXPECT_LT((fit.T.linear().transpose() * fit.T.linear() - Eigen::Matrix3d::Identity()).norm(), kExact);
    EXPECT_EQ(fit.residuals.per_point_mm.size(), 3u);
  }
}

TEST(ThreePointFrame, ErrorStaysWithinWhatItsPointsNoiseExplains) {
  // First-order error of the construction from its three points' own noise n0, n1, n2: the
  // origin moves by n0; x tilts by the part of (n1 - n0) across x over the x lever L1; the
  // rotation about x by the part of (n2 - n0) along z over the plane point's lever L2, plus the
  // x tilt carried along by the plane point's offset along x (a2 / L2). A point q of the region
  // moves by at most |n0| + |rotation| |q|.
  std::mt19937 rng(12);
  const Points region = box_points({-100, -100, -100}, {100, 100, 100});
  const Eigen::Vector3d on_x(200, 0, 0), in_xy(60, 150, 0);
  const double L1 = on_x.norm(), L2 = in_xy.y(), a2 = in_xy.x();
  double worst_ratio = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    const Eigen::Isometry3d truth = random_pose(rng, 600);
    const Eigen::Vector3d n0 = noise(rng, kNoiseMm), n1 = noise(rng, kNoiseMm), n2 = noise(rng, kNoiseMm);
    const FrameCalibration fit = three_point_frame(
        {truth * Eigen::Vector3d::Zero() + n0, truth * on_x + n1, truth * in_xy + n2}, with_noise(kNoiseMm));
    const double tilt_x = (n1 - n0).norm() / L1;
    const double roll = (n2 - n0).norm() / L2 + tilt_x * std::abs(a2) / L2;
    double bound = 0;
    for (const auto& q : region) bound = std::max(bound, n0.norm() + (tilt_x + roll) * q.norm());
    const double error = error_on(region, fit.T, truth);
    worst_ratio = std::max(worst_ratio, error / bound);
  }
  // The bound is first order; the second-order terms are (0.1 mm / 150 mm)^2 relative.
  EXPECT_LE(worst_ratio, 1.0 + 1e-3);
}

TEST(ThreePointFrame, RefusesPointsThatCannotFixTheFrame) {
  const CalibrationOptions options = with_noise(0.2);  // levers of at least 10 mm
  const Eigen::Vector3d o(100, 200, 0);
  EXPECT_THROW(three_point_frame({o, o + Eigen::Vector3d(100, 0, 0)}, options), std::runtime_error);
  EXPECT_THROW(three_point_frame({o, o + Eigen::Vector3d(100, 0, 0), o + Eigen::Vector3d(0, 50, 0),
                                  o + Eigen::Vector3d(1, 1, 0)},
                                 options),
               std::runtime_error);
  // +x point too near the origin.
  EXPECT_THROW(three_point_frame({o, o + Eigen::Vector3d(5, 0, 0), o + Eigen::Vector3d(0, 50, 0)}, options),
               std::runtime_error);
  // The three on one line (the plane point 2 mm off the x axis).
  try {
    three_point_frame({o, o + Eigen::Vector3d(100, 0, 0), o + Eigen::Vector3d(50, 2, 0)}, options);
    ADD_FAILURE() << "collinear points accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("point 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(three_point_frame({o, o + Eigen::Vector3d(100, 0, 0), o + Eigen::Vector3d(0, 50, 0)},
                                 with_noise(0)),
               std::invalid_argument);
}

// ---- least-squares frames -------------------------------------------------------------------

TEST(FitFrame, ExactPairsGiveTheExactTransform) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Isometry3d truth = random_pose(rng, 1000);
    Points from = random_points_in(rng, {-100, -100, -100}, {100, 100, 100}, 3 + trial % 6);
    if (trial % 4 == 0) {
      for (auto& p : from) p.z() = 0;  // coplanar: the case where a plain SVD can reflect
    }
    Points to;
    for (const auto& p : from) to.push_back(truth * p);
    // Random points may lie nearly on a line: the exact data still fix the frame, so the stated
    // noise is small enough to let them through.
    const FrameCalibration fit = fit_frame(from, to, with_noise(1e-3));
    EXPECT_LT(max_entry_difference(fit.T, truth), kExact) << "trial " << trial;
    EXPECT_LT(fit.residuals.max_mm, kExact);
  }
}

TEST(FitFrame, NeverReturnsAReflection) {
  // Data that a mirror fits better than any rotation: a rotation must still come out (Kabsch's
  // sign fix), and match Horn's, which can only give rotations.
  const Points from = {{0, 0, 0}, {100, 0, 0}, {0, 100, 0}, {0, 0, 100}};
  Points to;
  for (const auto& p : from) to.emplace_back(p.x(), p.y(), -p.z());
  const Eigen::Isometry3d T = fit_rigid(from, to);
  EXPECT_NEAR(T.linear().determinant(), 1, kExact);
  double ours = 0, horn = 0;
  const Eigen::Isometry3d reference = horn_fit(from, to);
  for (std::size_t i = 0; i < from.size(); ++i) {
    ours += (T * from[i] - to[i]).squaredNorm();
    horn += (reference * from[i] - to[i]).squaredNorm();
  }
  EXPECT_NEAR(ours, horn, 1e-6 * horn);
}

/// 8 points as a user touches them: one near each corner of the region (up to 15 % of its size
/// inwards), so they span it.
Points near_corners(std::mt19937& rng, const Eigen::Vector3d& low, const Eigen::Vector3d& high) {
  std::uniform_real_distribution<double> inward(0, 0.15);
  Points points;
  const Eigen::Vector3d size = high - low;
  for (int corner = 0; corner < 8; ++corner) {
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) {
      const double f = inward(rng);
      p[k] = (corner >> k) & 1 ? high[k] - f * size[k] : low[k] + f * size[k];
    }
    points.push_back(p);
  }
  return points;
}

struct NoisyFitStats {
  double worst_mm = 0;  // the largest error over the trials
  double mean_mm = 0;   // the mean over the trials
};

/// Over 100 seeded trials of 8 points near the region's corners, sigma 0.05 mm per axis on the
/// base coordinates (and on the `from` ones too for scanner pairs): the fit's error where the
/// frame is used (the region's corners and centre), each trial within 10 % of Horn's on the same
/// data.
NoisyFitStats noisy_fit_errors(const Eigen::Vector3d& low, const Eigen::Vector3d& high, bool noise_on_both,
                               std::uint32_t seed) {
  std::mt19937 rng(seed);
  const Points region = box_points(low, high);
  NoisyFitStats stats;
  for (int trial = 0; trial < kTrials; ++trial) {
    const Eigen::Isometry3d truth = random_pose(rng, 1000);
    Points from, to;
    for (const auto& p : near_corners(rng, low, high)) {
      from.push_back(noise_on_both ? Eigen::Vector3d(p + noise(rng, kNoiseMm)) : p);
      to.push_back(truth * p + noise(rng, kNoiseMm));
    }
    const FrameCalibration fit = fit_frame(from, to, with_noise(kNoiseMm));
    const double ours = error_on(region, fit.T, truth);
    const double reference = error_on(region, horn_fit(from, to), truth);
    EXPECT_LE(ours, 1.1 * reference) << "trial " << trial;
    stats.worst_mm = std::max(stats.worst_mm, ours);
    stats.mean_mm += ours / kTrials;
  }
  return stats;
}

TEST(FitFrame, PartPoseAsGoodAsHornOnThePartRegion) {
  const NoisyFitStats stats = noisy_fit_errors({-100, -100, -100}, {100, 100, 100}, false, 31);
  std::printf("part pose, 8 points, 200 mm region: worst %.4f mm, mean %.4f mm\n", stats.worst_mm, stats.mean_mm);
  // The scale, beside the criterion above: the issue expects about 0.07 mm.
  EXPECT_LT(stats.mean_mm, 0.07);
}

TEST(FitFrame, ScannerPoseAsGoodAsHornOnTheFieldOfView) {
  const NoisyFitStats stats = noisy_fit_errors({-150, -150, 300}, {150, 150, 600}, true, 32);
  std::printf("scanner pose, 8 pairs, 300 mm field: worst %.4f mm, mean %.4f mm\n", stats.worst_mm, stats.mean_mm);
  EXPECT_LT(stats.mean_mm, 0.2);
}

TEST(FitFrame, RefusesDegeneratePairs) {
  const CalibrationOptions options = with_noise(0.1);
  const Points two = {{0, 0, 0}, {100, 0, 0}};
  EXPECT_THROW(fit_frame(two, two, options), std::runtime_error);
  // Collinear (within 1 mm of the x axis, below 50 x 0.1 mm).
  const Points line = {{0, 0, 0}, {100, 1, 0}, {200, 0, 1}, {300, -1, 0}};
  EXPECT_THROW(fit_frame(line, line, options), std::runtime_error);
  // One point measured 3 mm off: refused, naming it.
  const Points from = {{0, 0, 0}, {100, 0, 0}, {0, 100, 0}, {0, 0, 100}, {100, 100, 100}};
  Points to = from;
  to[3].x() += 3;
  try {
    fit_frame(from, to, options);
    ADD_FAILURE() << "an outlier was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("point 4"), std::string::npos) << e.what();
  }
  // The same data with a stated noise that explains it are fitted.
  EXPECT_NO_THROW(fit_frame(from, to, with_noise(0.6)));
}

// ---- TCP ------------------------------------------------------------------------------------

/// Flange poses whose tool (tip p_flange_tcp, orientation R_flange_tcp) touches `point`, the
/// tool pointing down (-z of the base) tilted by `tilt` in the directions spread round the
/// circle, spun about its own axis by `spin`.
std::vector<Eigen::Isometry3d> touching_poses(const Eigen::Isometry3d& T_flange_tcp,
                                              const Eigen::Vector3d& point,
                                              const std::vector<double>& tilt,
                                              const std::vector<double>& spin) {
  std::vector<Eigen::Isometry3d> poses;
  const Eigen::Matrix3d down = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (std::size_t i = 0; i < tilt.size(); ++i) {
    const double direction = 2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(tilt.size());
    const Eigen::Vector3d tilt_axis(std::cos(direction), std::sin(direction), 0);
    Eigen::Isometry3d T_base_tcp = Eigen::Isometry3d::Identity();
    T_base_tcp.linear() = Eigen::AngleAxisd(tilt[i], tilt_axis).toRotationMatrix() * down *
                          Eigen::AngleAxisd(spin[i], Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T_base_tcp.translation() = point;
    poses.push_back(T_base_tcp * T_flange_tcp.inverse());
  }
  return poses;
}

Eigen::Isometry3d angled_gun() {
  // An angled gun: the tip 180 mm out and 40 mm to the side, its axis 25 deg off the flange's.
  return pose({40, -15, 180}, {0.3, 1, 0}, 25 * deg);
}

const Eigen::Vector3d kFixedPoint(820, -130, 240);

/// Four touches of kFixedPoint, tilted 20 to 30 deg in four directions and spun.
std::vector<Eigen::Isometry3d> four_touches(const Eigen::Isometry3d& T_flange_tcp) {
  return touching_poses(T_flange_tcp, kFixedPoint, {30 * deg, 20 * deg, 30 * deg, 25 * deg},
                        {0, 60 * deg, -45 * deg, 120 * deg});
}

TEST(TcpCalibration, ExactPosesGiveTheExactTip) {
  const Eigen::Isometry3d T_flange_tcp = angled_gun();
  const Eigen::Vector3d point = kFixedPoint;
  const auto poses = four_touches(T_flange_tcp);
  const TcpCalibration tcp = calibrate_tcp_position(poses, {});
  EXPECT_LT((tcp.p_flange_tcp - T_flange_tcp.translation()).cwiseAbs().maxCoeff(), kExact);
  EXPECT_LT((tcp.p_base_point - point).cwiseAbs().maxCoeff(), kExact);
  EXPECT_LT(tcp.residuals.max_mm, kExact);
}

TEST(TcpCalibration, SixPosesTiltedUpTo30DegWithinTwoTenthsOfAMillimetre) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> tilt(10 * deg, 30 * deg), spin(-90 * deg, 90 * deg);
  const Eigen::Isometry3d T_flange_tcp = angled_gun();
  double worst = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    std::vector<double> tilts, spins;
    for (int i = 0; i < 6; ++i) {
      tilts.push_back(tilt(rng));
      spins.push_back(spin(rng));
    }
    auto poses = touching_poses(T_flange_tcp, {700, 100, 150}, tilts, spins);
    for (auto& T : poses) T.translation() += noise(rng, kNoiseMm);  // the touch's error
    const TcpCalibration tcp = calibrate_tcp_position(poses, with_noise(kNoiseMm));
    worst = std::max(worst, (tcp.p_flange_tcp - T_flange_tcp.translation()).norm());
  }
  std::printf("tcp, 6 poses tilted 10 to 30 deg: worst %.4f mm\n", worst);
  EXPECT_LT(worst, 0.2);
}

TEST(TcpCalibration, RefusesPosesTooAlikeTooFewOrAMissedTouch) {
  const Eigen::Isometry3d T_flange_tcp = angled_gun();
  const Eigen::Vector3d point(800, 0, 200);
  // Three poses only.
  EXPECT_THROW(calibrate_tcp_position(touching_poses(T_flange_tcp, point, {0.5, 0.5, 0.5}, {0, 0, 0}), {}),
               std::runtime_error);
  // Only spun about the tool's own axis: the tip's position along that axis is undetermined.
  const auto spun = touching_poses(T_flange_tcp, point, {0, 0, 0, 0}, {0, 1, 2, 3});
  try {
    calibrate_tcp_position(spun, {});
    ADD_FAILURE() << "poses spun about one axis accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("too alike"), std::string::npos) << e.what();
  }
  // Tilted by 2 deg only: too alike as well.
  EXPECT_THROW(calibrate_tcp_position(touching_poses(T_flange_tcp, point, {2 * deg, 2 * deg, 2 * deg, 2 * deg},
                                                     {0, 0, 0, 0}),
                                      {}),
               std::runtime_error);
  // One pose 3 mm off the point.
  auto poses = touching_poses(T_flange_tcp, point, {30 * deg, 30 * deg, 30 * deg, 30 * deg, 30 * deg},
                              {0, 0.5, 1, 1.5, 2});
  poses[2].translation().x() += 3;
  try {
    calibrate_tcp_position(poses, with_noise(0.1));
    ADD_FAILURE() << "a missed touch accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("pose 3"), std::string::npos) << e.what();
  }
}

/// The flange pose at which the fixed point lies `distance` out along the tool's `direction`
/// (tool frame), the tool kept in the orientation of `touching`.
Eigen::Isometry3d moved_along_tool(const Eigen::Isometry3d& touching, const Eigen::Isometry3d& T_flange_tcp,
                                   const Eigen::Vector3d& direction_tool, double distance) {
  const Eigen::Isometry3d T_base_tcp = touching * T_flange_tcp;
  Eigen::Isometry3d moved = touching;
  moved.translation() -= T_base_tcp.linear() * direction_tool * distance;
  return moved;
}

TEST(TcpCalibration, SixPointOrientationExact) {
  const Eigen::Isometry3d T_flange_tcp = angled_gun();
  const auto poses = four_touches(T_flange_tcp);
  const TcpCalibration tcp = calibrate_tcp_position(poses, {});
  // z: moved straight back 120 mm; x: moved 90 mm along -x and 20 mm back (still in xz, +x side).
  const std::vector<AxisPose> axis = {
      {ToolAxis::z, moved_along_tool(poses[0], T_flange_tcp, Eigen::Vector3d::UnitZ(), 120)},
      {ToolAxis::x, moved_along_tool(poses[0], T_flange_tcp, Eigen::Vector3d(90, 0, 20).normalized(), 92.2)}};
  const TcpOrientation orientation = calibrate_tcp_orientation(tcp, axis, {});
  EXPECT_LT((orientation.R_flange_tcp - T_flange_tcp.linear()).cwiseAbs().maxCoeff(), kExact);
  EXPECT_NEAR(orientation.R_flange_tcp.determinant(), 1, kExact);
}

TEST(TcpCalibration, SixPointOrientationRefusesMissingOrDegenerateAxes) {
  const Eigen::Isometry3d T_flange_tcp = angled_gun();
  const auto poses = four_touches(T_flange_tcp);
  const TcpCalibration tcp = calibrate_tcp_position(poses, {});
  const Eigen::Isometry3d along_z = moved_along_tool(poses[0], T_flange_tcp, Eigen::Vector3d::UnitZ(), 120);
  const Eigen::Isometry3d along_x = moved_along_tool(poses[0], T_flange_tcp, Eigen::Vector3d::UnitX(), 100);
  EXPECT_THROW(calibrate_tcp_orientation(tcp, {{ToolAxis::z, along_z}}, {}), std::runtime_error);
  EXPECT_THROW(calibrate_tcp_orientation(tcp, {{ToolAxis::x, along_x}}, {}), std::runtime_error);
  // The point 3 mm from the tip: too short a lever.
  const Eigen::Isometry3d near = moved_along_tool(poses[0], T_flange_tcp, Eigen::Vector3d::UnitZ(), 3);
  EXPECT_THROW(calibrate_tcp_orientation(tcp, {{ToolAxis::z, near}, {ToolAxis::x, along_x}}, {}),
               std::runtime_error);
  // Two z poses with the point ahead and behind: moved the wrong way once.
  const Eigen::Isometry3d behind = moved_along_tool(poses[0], T_flange_tcp, -Eigen::Vector3d::UnitZ(), 120);
  EXPECT_THROW(calibrate_tcp_orientation(tcp, {{ToolAxis::z, along_z}, {ToolAxis::z, behind}, {ToolAxis::x, along_x}}, {}),
               std::runtime_error);
  // x taken along z.
  EXPECT_THROW(calibrate_tcp_orientation(tcp, {{ToolAxis::z, along_z}, {ToolAxis::x, along_z}}, {}),
               std::runtime_error);
}

}  // namespace
}  // namespace solepath::kinematics
