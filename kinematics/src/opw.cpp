// Forward and inverse kinematics of an OPW arm: ortho-parallel basis and spherical wrist
// (M. Brandstoetter, A. Angerer, M. Hofbaur, "An analytical solution of the inverse kinematics
// problem of industrial serial manipulators with an ortho-parallel basis and a spherical wrist",
// Austrian Robotics Workshop 2014). Parameters a1, a2, b, c1..c4 as in that paper's Fig. 1.
//
// Model (zero pose: upper arm and forearm pointing straight up), in model joints m:
//   psi3 = atan2(a2, c3), k = sqrt(a2^2 + c3^2)
//   wrist centre in the shoulder plane: cx1 = a1 + c2 sin m2 + k sin(m2 + m3 + psi3), cy1 = b,
//                                       cz1 = c2 cos m2 + k cos(m2 + m3 + psi3)
//   C = Rz(m1) (cx1, cy1, cz1) + (0, 0, c1)
//   R = Rz(m1) Ry(m2 + m3) Rz(m4) Ry(m5) Rz(m6),  flange = C + c4 R e_z
// The inverse is derived from this model directly (law of cosines in the arm plane, ZYZ angles of
// the wrist); it gives the paper's four arm and two wrist solutions.
//
// Speed (the target: all 8 solutions in at most 0.25 us, bench/bench_kinematics.cpp): every angle
// is computed once and shared. The sines and cosines the wrist needs (of m1 and of m2 + m3) come
// from the arm-plane geometry by angle-sum identities, not from sin/cos calls, and the flipped
// wrist is the unflipped one turned by half a turn, so the 8 solutions cost 2 + 2 x 3 + 4 x 3
// inverse trigonometric calls, and those run in three batches of independent ones, two lanes at
// a time (fast_atan2_n); each divisor is inverted once; the function is compiled for x86-64-v3
// too (SOLEPATH_IK_CLONES).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "arm.hpp"

namespace solepath::kinematics::detail {

namespace {

constexpr double kPi = std::numbers::pi;

// A wrist centre this much (relative) outside the reachable annulus still counts as on its border:
// the pose of a stretched arm computed by FK lands there to rounding.
constexpr double kReachSlack = 1e-12;

// Below this sin(m5) the wrist axes 4 and 6 coincide to rounding; m4 = 0 and m6 takes the whole
// rotation about them.
constexpr double kWristEpsilon = 1e-12;

}  // namespace

Eigen::Isometry3d opw_forward(const OpwParameters& p, const Joints& m) noexcept {
  const double s1 = std::sin(m[0]), c1 = std::cos(m[0]);
  const double s2 = std::sin(m[1]), c2 = std::cos(m[1]);
  const double s23 = std::sin(m[1] + m[2]), c23 = std::cos(m[1] + m[2]);
  const double s4 = std::sin(m[3]), c4 = std::cos(m[3]);
  const double s5 = std::sin(m[4]), c5 = std::cos(m[4]);
  const double s6 = std::sin(m[5]), c6 = std::cos(m[5]);

  // k sin(m23 + psi3) = c3 sin m23 + a2 cos m23 and k cos(m23 + psi3) = c3 cos m23 - a2 sin m23.
  const double cx1 = p.a1 + p.c2 * s2 + p.c3 * s23 + p.a2 * c23;
  const double cz1 = p.c2 * c2 + p.c3 * c23 - p.a2 * s23;

  Eigen::Matrix3d A;  // Rz(m1) Ry(m23)
  A << c1 * c23, -s1, c1 * s23, s1 * c23, c1, s1 * s23, -s23, 0, c23;
  Eigen::Matrix3d W;  // Rz(m4) Ry(m5) Rz(m6)
  W << c4 * c5 * c6 - s4 * s6, -c4 * c5 * s6 - s4 * c6, c4 * s5, s4 * c5 * c6 + c4 * s6,
      -s4 * c5 * s6 + c4 * c6, s4 * s5, -s5 * c6, s5 * s6, c5;

  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = A * W;
  const Eigen::Vector3d wrist_centre(c1 * cx1 - s1 * p.b, s1 * cx1 + c1 * p.b, cz1 + p.c1);
  T.translation() = wrist_centre + p.c4 * T.linear().col(2);
  return T;
}

std::array<Eigen::Isometry3d, 6> opw_link_frames(const OpwParameters& p, const Joints& m) noexcept {
  // The chain of the model above, one joint at a time (dynamics.cpp walks the same one).
  auto about = [](double angle, const Eigen::Vector3d& axis) {
    return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  };
  std::array<Eigen::Isometry3d, 6> T;
  for (auto& t : T) t = Eigen::Isometry3d::Identity();
  T[0].linear() = about(m[0], Eigen::Vector3d::UnitZ());
  T[1].linear() = T[0].linear() * about(m[1], Eigen::Vector3d::UnitY());
  T[1].translation() = T[0].linear() * Eigen::Vector3d(p.a1, 0, p.c1);
  T[2].linear() = T[1].linear() * about(m[2], Eigen::Vector3d::UnitY());
  T[2].translation() = T[1].translation() + T[1].linear() * Eigen::Vector3d(0, 0, p.c2);
  const Eigen::Vector3d wrist_centre = T[2].translation() + T[2].linear() * Eigen::Vector3d(p.a2, p.b, p.c3);
  T[3].linear() = T[2].linear() * about(m[3], Eigen::Vector3d::UnitZ());
  T[3].translation() = wrist_centre;
  T[4].linear() = T[3].linear() * about(m[4], Eigen::Vector3d::UnitY());
  T[4].translation() = wrist_centre;
  T[5].linear() = T[4].linear() * about(m[5], Eigen::Vector3d::UnitZ());
  T[5].translation() = wrist_centre + p.c4 * T[5].linear().col(2);
  return T;
}

SOLEPATH_IK_CLONES int opw_inverse(const OpwParameters& p, const Eigen::Isometry3d& T_base_flange,
                                   std::array<Joints, 8>& out) noexcept {
  const Eigen::Matrix3d& R = T_base_flange.linear();
  const Eigen::Vector3d t = T_base_flange.translation();
  const double Cx = t.x() - p.c4 * R(0, 2);  // wrist centre
  const double Cy = t.y() - p.c4 * R(1, 2);
  const double Cz = t.z() - p.c4 * R(2, 2);

  // Shoulder: the wrist centre's distance from axis 1 is rho; the lateral offset b leaves
  // cx1 = +-r = +-sqrt(rho^2 - b^2) along the shoulder plane's x axis.
  const double rho2 = Cx * Cx + Cy * Cy;
  const double b2 = p.b * p.b;
  if (!(rho2 >= b2 * (1 - kReachSlack))) return 0;  // also rejects NaN input
  const double r = std::sqrt(std::max(rho2 - b2, 0.0));
  const double k2 = p.a2 * p.a2 + p.c3 * p.c3;
  const double k = std::sqrt(k2);
  const double w = Cz - p.c1;  // height of the wrist centre above axis 2

  // The atan2 calls run in three batches of independent ones (fast_atan2_n): the shoulder's,
  // then the arm plane's of both shoulders, then the wrist's of all four arm solutions.
  double shoulder_y[4] = {Cy, p.b, p.a2, 0}, shoulder_x[4] = {Cx, r, p.c3, 1}, shoulder_angle[4];
  fast_atan2_n(shoulder_y, shoulder_x, shoulder_angle);
  const double azimuth = shoulder_angle[0], beta_front = shoulder_angle[1], psi3 = shoulder_angle[2];
  // atan2(b, -r) = pi - atan2(b, r) for b >= 0, and -pi - atan2(b, r) for b < 0.
  const double beta_back = (p.b >= 0 ? kPi : -kPi) - beta_front;

  // Divisions are the IK's slowest arithmetic after the atan2 calls: each divisor is inverted once.
  const double inv_rho2 = 1 / rho2, inv_two_c2k = 1 / (2 * p.c2 * k);
  struct Arm {  // per shoulder: what the elbow and wrist solutions share
    double q1, none;
    bool planar_ok;
    double cos_phi, sin_phi, cos_theta, sin_theta;
    double M00, M02, M10, M12, M20, M22;  // rows of M = Rz(-q1) R
  };
  Arm arms[2];
  double plane_y[8] = {}, plane_x[8] = {1, 1, 1, 1, 1, 1, 1, 1}, plane_angle[8];
  int written = 0;
  for (int shoulder = 0; shoulder < 2; ++shoulder) {
    Arm& arm = arms[shoulder];
    const double cx1 = shoulder == 0 ? r : -r;
    arm.q1 = azimuth - (shoulder == 0 ? beta_front : beta_back);
    double c1, s1;
    if (rho2 > 0) {
      // cos and sin of azimuth - beta, from cos/sin azimuth = (Cx, Cy)/rho, cos/sin beta =
      // (cx1, b)/rho.
      c1 = (Cx * cx1 + Cy * p.b) * inv_rho2;
      s1 = (Cy * cx1 - Cx * p.b) * inv_rho2;
    } else {  // wrist centre on axis 1 (b = 0): q1 is a free choice, take it as computed
      c1 = std::cos(arm.q1);
      s1 = std::sin(arm.q1);
    }

    // Arm plane: (u, w) from axis 2 to the wrist centre, u along the shoulder's x axis, w up.
    const double u = cx1 - p.a1;
    const double L2 = u * u + w * w;
    // Law of cosines for the elbow angle gamma between the upper arm and the axis-3-to-wrist
    // line, in the factored form 1 - cos gamma = (c2 + k - L)(c2 + k + L) / (2 c2 k) and
    // 1 + cos gamma = (L - |c2 - k|)(L + |c2 - k|) / (2 c2 k): no cancellation near the stretched
    // or folded arm (for c2 = k, folded puts the wrist centre on axis 2, L -> 0).
    const double L = std::sqrt(L2);
    const double one_minus = (p.c2 + k - L) * (p.c2 + k + L) * inv_two_c2k;
    const double d_ck = std::abs(p.c2 - k);
    const double one_plus = (L - d_ck) * (L + d_ck) * inv_two_c2k;
    // Out of reach: the solutions are computed anyway and made NaN by adding `none` (no branch
    // on it; which poses are reachable is as random as the poses).
    const bool reachable = one_minus >= -kReachSlack && one_plus >= -kReachSlack;
    arm.none = reachable ? 0.0 : std::numeric_limits<double>::quiet_NaN();
    written += reachable ? 4 : 0;
    const double om = std::max(one_minus, 0.0), op = std::max(one_plus, 0.0);
    const double cos_gamma = (op - om) / 2;
    const double sin_gamma = std::sqrt(om * op);  // of |gamma|
    // c2 + k cos gamma and c2 cos gamma + k, each from the side of 1 +- cos gamma that is small.
    const bool folded = cos_gamma < 0;
    const double c2_k_cos = folded ? (p.c2 - k) + k * op : (p.c2 + k) - k * om;
    const double c2_cos_k = folded ? (k - p.c2) + p.c2 * op : (p.c2 + k) - p.c2 * om;
    // gamma / 2, delta (the angle at axis 2 between the upper arm and the line to the wrist
    // centre) and A (the direction of the wrist centre from axis 2, from vertical).
    const int at = 3 * shoulder;
    plane_y[at] = std::sqrt(om), plane_x[at] = std::sqrt(op);
    plane_y[at + 1] = k * sin_gamma, plane_x[at + 1] = c2_k_cos;
    plane_y[at + 2] = u, plane_x[at + 2] = w;

    // m23 = A - psi3 + sigma (|gamma| - |delta|): cos/sin of A - psi3 and of |gamma| - |delta|
    // (the latter from the triangle: (c2 cos gamma + k, c2 sin gamma) / L, normalised).
    arm.cos_phi = 1, arm.sin_phi = 0, arm.cos_theta = 1, arm.sin_theta = 0;
    arm.planar_ok = L > 0;  // L = 0: wrist centre on axis 2 (c2 = k, folded), q2 free
    if (arm.planar_ok) {
      const double inv_Lk = 1 / (L * k);
      arm.cos_phi = (w * p.c3 + u * p.a2) * inv_Lk;
      arm.sin_phi = (u * p.c3 - w * p.a2) * inv_Lk;
      const double inv_norm =
          1 / std::sqrt(c2_cos_k * c2_cos_k + p.c2 * p.c2 * sin_gamma * sin_gamma);
      arm.cos_theta = c2_cos_k * inv_norm;
      arm.sin_theta = p.c2 * sin_gamma * inv_norm;
    }
    arm.M00 = c1 * R(0, 0) + s1 * R(1, 0), arm.M02 = c1 * R(0, 2) + s1 * R(1, 2);
    arm.M10 = -s1 * R(0, 0) + c1 * R(1, 0), arm.M12 = -s1 * R(0, 2) + c1 * R(1, 2);
    arm.M20 = R(2, 0), arm.M22 = R(2, 2);
  }
  fast_atan2_n(plane_y, plane_x, plane_angle);

  struct Wrist {
    double q2, q3, s5;
  };
  Wrist wrists[4];
  double wrist_y[12], wrist_x[12], wrist_angle[12];
  for (int shoulder = 0; shoulder < 2; ++shoulder) {
    const Arm& arm = arms[shoulder];
    const double gamma = 2 * plane_angle[3 * shoulder];
    const double delta = plane_angle[3 * shoulder + 1], A = plane_angle[3 * shoulder + 2];
    for (int elbow = 0; elbow < 2; ++elbow) {
      // Elbow up: axis 3 above the shoulder-to-wrist line. In front that is gamma > 0; behind,
      // the arm plane is seen mirrored, so the sign swaps (see configuration_index).
      const double sigma = (elbow == 0) == (shoulder == 0) ? 1.0 : -1.0;
      Wrist& wrist = wrists[2 * shoulder + elbow];
      wrist.q2 = A - sigma * delta;
      wrist.q3 = sigma * gamma - psi3;
      double c23, s23;
      if (arm.planar_ok) {
        const double st = sigma * arm.sin_theta;
        c23 = arm.cos_phi * arm.cos_theta - arm.sin_phi * st;
        s23 = arm.sin_phi * arm.cos_theta + arm.cos_phi * st;
      } else {
        c23 = std::cos(wrist.q2 + wrist.q3);
        s23 = std::sin(wrist.q2 + wrist.q3);
      }
      // W = Ry(-m23) M = Rz(q4) Ry(q5) Rz(q6); the entries the ZYZ angles need.
      const double W02 = c23 * arm.M02 - s23 * arm.M22, W12 = arm.M12, W22 = s23 * arm.M02 + c23 * arm.M22;
      const double W00 = c23 * arm.M00 - s23 * arm.M20, W10 = arm.M10, W20 = s23 * arm.M00 + c23 * arm.M20;
      const double s5 = std::sqrt(W02 * W02 + W12 * W12);
      wrist.s5 = s5;
      double c4 = 1, s4 = 0;
      if (s5 > kWristEpsilon) {
        const double inv_s5 = 1 / s5;
        c4 = W02 * inv_s5;
        s4 = W12 * inv_s5;
      }
      // q6 from the residual Ry(-q5) Rz(-q4) W = Rz(q6): it absorbs any error of q4 near the
      // singularity, so FK(IK) round-trips to rounding there too.
      const int at = 3 * (2 * shoulder + elbow);
      wrist_y[at] = s5, wrist_x[at] = W22;
      wrist_y[at + 1] = W12, wrist_x[at + 1] = W02;
      wrist_y[at + 2] = -s4 * W00 + c4 * W10, wrist_x[at + 2] = W22 * (c4 * W00 + s4 * W10) - s5 * W20;
    }
  }
  fast_atan2_n(wrist_y, wrist_x, wrist_angle);

  for (int shoulder = 0; shoulder < 2; ++shoulder) {
    const Arm& arm = arms[shoulder];
    const double q1 = arm.q1, none = arm.none;
    for (int elbow = 0; elbow < 2; ++elbow) {
      const int solution = 2 * shoulder + elbow;
      const Wrist& wrist = wrists[solution];
      const double q5 = wrist_angle[3 * solution];
      const double q4 = wrist.s5 > kWristEpsilon ? wrist_angle[3 * solution + 1] : 0.0;
      const double q6 = wrist_angle[3 * solution + 2];
      const double q2 = wrist.q2, q3 = wrist.q3;
      const int index = 2 * solution;
      out[index] = {q1 + none, q2 + none, q3 + none, q4 + none, q5 + none, q6 + none};
      out[index + 1] = {q1 + none, q2 + none, q3 + none, q4 + kPi + none, -q5 + none,
                        q6 + kPi + none};
    }
  }
  return written;
}

int opw_configuration(const OpwParameters& p, const Joints& m) noexcept {
  // The same geometry opw_inverse uses: in the arm plane the wrist centre sits at cx1 along the
  // shoulder's x axis; gamma = q3 + psi3 is the elbow angle between the upper arm and the line from
  // axis 3 to the wrist centre.
  const double psi3 = fast_atan2(p.a2, p.c3);
  const double k = std::hypot(p.a2, p.c3);
  const double gamma = m[2] + psi3;
  const double cx1 = p.a1 + p.c2 * std::sin(m[1]) + k * std::sin(m[1] + gamma);
  const bool back = cx1 < 0;
  // Seen with the wrist centre ahead, the back solutions mirror the arm plane, so "elbow above the
  // line" flips the sign of sin(gamma).
  const bool down = back ? std::sin(gamma) > 0 : std::sin(gamma) < 0;
  const bool flip = wrap_near(m[4]) < 0;
  return 4 * int(back) + 2 * int(down) + int(flip);
}

}  // namespace solepath::kinematics::detail
