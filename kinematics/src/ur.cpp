// Forward and inverse kinematics of a Universal Robots arm (UR3/5/10 and the e-Series): standard
// Denavit-Hartenberg chain with twists alpha = (90, 0, 0, 90, -90, 0) deg, a = (0, a2, a3, 0, 0,
// 0), d = (d1, 0, 0, d4, d5, d6), as Universal Robots publishes them ("DH parameters for
// calculations of kinematics and dynamics", universal-robots.com). Joints 2, 3 and 4 are parallel
// and the wrist is offset (d5, d6), so this is not an OPW arm; its closed form, derived here:
//
// 1. Wrist 2 (the origin of frame 5) is p5 = p - d6 z6. All of the arm's motion after joint 1
//    happens in the plane with normal z1 = (sin q1, -cos q1, 0) at distance d4 from axis 1, so
//    p5 . z1 = d4: sin(q1 - phi) = d4 / rho with phi, rho the azimuth and radius of p5 -> two
//    shoulder solutions.
// 2. z1 in the flange frame is (sin q5 cos q6, -sin q5 sin q6, cos q5) -> q5 up to sign (two
//    wrist solutions) and q6 (free at the wrist singularity sin q5 = 0; then q6 = 0).
// 3. With q1, q5, q6 known, frame 4 is known: z4 = -sin q6 x6 - cos q6 y6 and x4 = cos q5 cos q6
//    x6 - cos q5 sin q6 y6 - sin q5 z6; o4 = p5 - d5 z4. In frame 1, o4 = a2 e(q2) + a3 e(q2 + q3)
//    (planar two-link arm, two elbow solutions) and x4 = e(q2 + q3 + q4).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "arm.hpp"

namespace solepath::kinematics::detail {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kReachSlack = 1e-12;    // as in opw.cpp: border of the workspace to rounding
constexpr double kReachSlackMm = 1e-7;   // the same for the elbow, in mm (see ur_inverse)
constexpr double kWristEpsilon = 1e-12;  // below this |sin q5| axes 4 and 6 coincide
// Below this |sin q5| q6 is taken as free: choosing it costs at most |sin q5| * pi of rotation,
// well inside the 1e-9 rad the IK is held to, and q6 from the pose is noise there anyway.
constexpr double kFreeWrist = 1e-10;

}  // namespace

Eigen::Isometry3d ur_forward(const UrParameters& p, const Joints& m) noexcept {
  const double s1 = std::sin(m[0]), c1 = std::cos(m[0]);
  const double s2 = std::sin(m[1]), c2 = std::cos(m[1]);
  const double s23 = std::sin(m[1] + m[2]), c23 = std::cos(m[1] + m[2]);
  const double s234 = std::sin(m[1] + m[2] + m[3]), c234 = std::cos(m[1] + m[2] + m[3]);
  const double s5 = std::sin(m[4]), c5 = std::cos(m[4]);
  const double s6 = std::sin(m[5]), c6 = std::cos(m[5]);

  Eigen::Matrix3d R01, R14, R45, R56;
  R01 << c1, 0, s1, s1, 0, -c1, 0, 1, 0;              // Rz(q1) Rx(90)
  R14 << c234, 0, s234, s234, 0, -c234, 0, 1, 0;      // Rz(q2 + q3 + q4) Rx(90)
  R45 << c5, 0, -s5, s5, 0, c5, 0, -1, 0;             // Rz(q5) Rx(-90)
  R56 << c6, -s6, 0, s6, c6, 0, 0, 0, 1;              // Rz(q6)
  const Eigen::Matrix3d R04 = R01 * R14;

  const Eigen::Vector3d o4 =
      Eigen::Vector3d(0, 0, p.d1) +
      R01 * Eigen::Vector3d(p.a2 * c2 + p.a3 * c23, p.a2 * s2 + p.a3 * s23, p.d4);
  const Eigen::Vector3d o5 = o4 + p.d5 * R04.col(2);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R04 * R45 * R56;
  T.translation() = o5 + p.d6 * T.linear().col(2);
  return T;
}

std::array<Eigen::Isometry3d, 6> ur_link_frames(const UrParameters& p, const Joints& m) noexcept {
  // Standard DH: T_(i-1)_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i).
  const double d[6] = {p.d1, 0, 0, p.d4, p.d5, p.d6};
  const double a[6] = {0, p.a2, p.a3, 0, 0, 0};
  const double alpha[6] = {kPi / 2, 0, 0, kPi / 2, -kPi / 2, 0};
  std::array<Eigen::Isometry3d, 6> T;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) {
    t = t * Eigen::AngleAxisd(m[static_cast<std::size_t>(i)], Eigen::Vector3d::UnitZ()) *
        Eigen::Translation3d(a[i], 0, d[i]) * Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX());
    T[static_cast<std::size_t>(i)] = t;
  }
  return T;
}

int ur_inverse(const UrParameters& p, const Eigen::Isometry3d& T_base_flange,
               std::array<Joints, 8>& out) noexcept {
  const Eigen::Matrix3d& R = T_base_flange.linear();
  const Eigen::Vector3d x6 = R.col(0), y6 = R.col(1), z6 = R.col(2);
  const Eigen::Vector3d p5 = T_base_flange.translation() - p.d6 * z6;

  const double rho2 = p5.x() * p5.x() + p5.y() * p5.y();
  if (!(rho2 >= p.d4 * p.d4 * (1 - kReachSlack)) || rho2 == 0) return 0;
  const double rho = std::sqrt(rho2);
  const double s = std::clamp(p.d4 / rho, -1.0, 1.0);
  const double cpsi = std::sqrt(1 - s * s);
  const double phi = fast_atan2(p5.y(), p5.x());
  const double psi = fast_atan2(s, cpsi);  // asin(d4 / rho)
  const double cos_phi = p5.x() / rho, sin_phi = p5.y() / rho;
  const double a2a3 = 2 * p.a2 * p.a3;  // positive: both negative in UR's tables
  const double reach_out = std::abs(p.a2) + std::abs(p.a3);
  const double reach_in = std::abs(std::abs(p.a2) - std::abs(p.a3));

  int written = 0;
  for (int shoulder = 0; shoulder < 2; ++shoulder) {
    // front (0): wrist 2 on the side of axis 1 the arm reaches to at q2 = 0 (-x1, UR's a2 < 0),
    // i.e. cos(q1 - phi) <= 0; back (1): cos(q1 - phi) >= 0.
    const double cos_rel = shoulder == 0 ? -cpsi : cpsi;
    const double q1 = shoulder == 0 ? phi + kPi - psi : phi + psi;
    const double c1 = cos_phi * cos_rel - sin_phi * s;
    const double s1 = sin_phi * cos_rel + cos_phi * s;

    // z1 = (s1, -c1, 0) in the flange frame.
    const double ux = R(0, 0) * s1 - R(1, 0) * c1;
    const double uy = R(0, 1) * s1 - R(1, 1) * c1;
    const double uz = R(0, 2) * s1 - R(1, 2) * c1;
    const double s5_abs = std::sqrt(ux * ux + uy * uy);
    const double q5_abs = fast_atan2(s5_abs, uz);
    double q6 = 0, c6 = 1, s6 = 0;
    if (s5_abs > kWristEpsilon) {
      q6 = fast_atan2(-uy, ux);
      c6 = ux / s5_abs;
      s6 = -uy / s5_abs;
    }

    for (int wrist = 0; wrist < 2; ++wrist) {
      // The flipped wrist: q5 -> -q5, q6 -> q6 + pi (so sin q5 cos q6 and sin q5 sin q6 stay).
      const double sign = wrist == 0 ? 1.0 : -1.0;
      const double q5 = sign * q5_abs, sq5 = sign * s5_abs, cq5 = uz;
      double q6w = wrist == 0 ? q6 : q6 + kPi;
      const double c6w = sign * c6, s6w = sign * s6;
      double X, Y, q234;
      if (s5_abs > kFreeWrist) {
        const Eigen::Vector3d z4 = -s6w * x6 - c6w * y6;
        const Eigen::Vector3d x4 = cq5 * c6w * x6 - cq5 * s6w * y6 - sq5 * z6;
        const Eigen::Vector3d o4 = p5 - p.d5 * z4;
        // o4 and x4 in frame 1 (x1 = (c1, s1, 0), y1 = base z, origin at height d1).
        X = c1 * o4.x() + s1 * o4.y();
        Y = o4.z() - p.d1;
        q234 = fast_atan2(x4.z(), c1 * x4.x() + s1 * x4.y());
      } else {
        // Wrist singularity: axis 6 is parallel to axes 2-4, q6 is free, and with it where wrist
        // 1 goes on the circle of radius d5 round wrist 2 in the arm plane. Choose the point
        // whose distance from axis 2 is nearest the middle of the arm's annulus (so a solution
        // exists whenever one does), then q2 + q3 + q4 and q6 follow.
        const double Xp = c1 * p5.x() + s1 * p5.y(), Yp = p5.z() - p.d1;
        const double P = std::hypot(Xp, Yp);
        const double d5 = std::abs(p.d5);
        const double target = std::clamp((reach_in + reach_out) / 2, std::abs(P - d5), P + d5);
        double cos_a = P > 0 && d5 > 0 ? (P * P + d5 * d5 - target * target) / (2 * P * d5) : 1;
        cos_a = std::clamp(cos_a, -1.0, 1.0);
        const double a = std::acos(cos_a) + (P > 0 ? std::atan2(Yp, Xp) : 0.0);
        // z4 in frame 1 is (sin q234, -cos q234, 0) and wrist 1 is p5 - d5 z4.
        const double side = p.d5 >= 0 ? 1.0 : -1.0;
        const double ux1 = side * std::cos(a), uy1 = side * std::sin(a);
        q234 = std::atan2(ux1, -uy1);
        X = Xp - p.d5 * ux1;
        Y = Yp - p.d5 * uy1;
        // q6 from Rz(q6) = Rx(90) Rz(-q5) R04^T R.
        Eigen::Matrix3d R01, R14;
        R01 << c1, 0, s1, s1, 0, -c1, 0, 1, 0;
        R14 << std::cos(q234), 0, std::sin(q234), std::sin(q234), 0, -std::cos(q234), 0, 1, 0;
        const Eigen::Matrix3d N =
            Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix() *
            Eigen::AngleAxisd(-q5, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
            (R01 * R14).transpose() * R;
        q6w = std::atan2(N(1, 0), N(0, 0));
      }

      // Law of cosines in the factored form (as in opw.cpp): 1 - cos q3 = (s - L)(s + L) / (2 a2
      // a3) with s = |a2| + |a3|, 1 + cos q3 = (L - d)(L + d) / (2 a2 a3) with d = ||a2| - |a3||.
      // Wrist 1 is found through q6, which is poorly determined near the wrist singularity, so a
      // stretched or folded arm is accepted up to kReachSlackMm outside its annulus.
      const double L = std::sqrt(X * X + Y * Y);
      if (!(L <= reach_out + kReachSlackMm && L >= reach_in - kReachSlackMm)) continue;
      const double om = std::max((reach_out - L) * (reach_out + L) / a2a3, 0.0);
      const double op = std::max((L - reach_in) * (L + reach_in) / a2a3, 0.0);
      const double cos_q3 = (op - om) / 2;
      const double sin_q3 = std::sqrt(om * op);  // of |q3|
      const double q3_abs = 2 * fast_atan2(std::sqrt(om), std::sqrt(op));
      const double toward = fast_atan2(Y, X);
      const double lean = fast_atan2(p.a3 * sin_q3, p.a2 + p.a3 * cos_q3);  // for +|q3|

      for (int elbow = 0; elbow < 2; ++elbow) {
        // Elbow up is q3 >= 0 in front and q3 <= 0 behind (the arm plane seen mirrored).
        const double sigma = (elbow == 0) == (shoulder == 0) ? 1.0 : -1.0;
        const double q3 = sigma * q3_abs;
        const double q2 = toward - sigma * lean;
        const double q4 = q234 - q2 - q3;
        out[4 * shoulder + 2 * elbow + wrist] = {q1, q2, q3, q4, q5, q6w};
        ++written;
      }
    }
  }
  return written;
}

int ur_configuration(const UrParameters& p, const Joints& m) noexcept {
  // Wrist 2 along x1: a2 cos q2 + a3 cos(q2 + q3) + d5 sin(q2 + q3 + q4) (z4 in frame 1 is
  // (sin q234, -cos q234, 0)).
  const double x5 = p.a2 * std::cos(m[1]) + p.a3 * std::cos(m[1] + m[2]) +
                    p.d5 * std::sin(m[1] + m[2] + m[3]);
  const bool back = x5 > 0;
  const double s3 = std::sin(m[2]);
  const bool down = back ? s3 > 0 : s3 < 0;
  const bool flip = wrap_near(m[4]) < 0;
  return 4 * int(back) + 2 * int(down) + int(flip);
}

}  // namespace solepath::kinematics::detail
