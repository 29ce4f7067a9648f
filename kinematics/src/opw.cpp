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
// Speed (issue 5: all 8 solutions in at most 0.25 us): every angle is computed once and shared.
// The sines and cosines the wrist needs (of m1 and of m2 + m3) come from the arm-plane geometry
// by angle-sum identities, not from sin/cos calls, and the flipped wrist is the unflipped one
// turned by half a turn, so the 8 solutions cost 2 + 2 x 3 + 4 x 3 inverse trigonometric calls.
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

int opw_inverse(const OpwParameters& p, const Eigen::Isometry3d& T_base_flange,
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
  const double azimuth = fast_atan2(Cy, Cx);
  const double beta_front = fast_atan2(p.b, r);
  // atan2(b, -r) = pi - atan2(b, r) for b >= 0, and -pi - atan2(b, r) for b < 0.
  const double beta_back = (p.b >= 0 ? kPi : -kPi) - beta_front;

  const double k2 = p.a2 * p.a2 + p.c3 * p.c3;
  const double k = std::sqrt(k2);
  const double psi3 = fast_atan2(p.a2, p.c3);
  const double w = Cz - p.c1;  // height of the wrist centre above axis 2

  int written = 0;
  for (int shoulder = 0; shoulder < 2; ++shoulder) {
    const double cx1 = shoulder == 0 ? r : -r;
    const double q1 = azimuth - (shoulder == 0 ? beta_front : beta_back);
    double c1, s1;
    if (rho2 > 0) {
      // cos and sin of azimuth - beta, from cos/sin azimuth = (Cx, Cy)/rho, cos/sin beta =
      // (cx1, b)/rho.
      c1 = (Cx * cx1 + Cy * p.b) / rho2;
      s1 = (Cy * cx1 - Cx * p.b) / rho2;
    } else {  // wrist centre on axis 1 (b = 0): q1 is a free choice, take it as computed
      c1 = std::cos(q1);
      s1 = std::sin(q1);
    }

    // Arm plane: (u, w) from axis 2 to the wrist centre, u along the shoulder's x axis, w up.
    const double u = cx1 - p.a1;
    const double L2 = u * u + w * w;
    // Law of cosines for the elbow angle gamma between the upper arm and the axis-3-to-wrist
    // line, in the factored form 1 - cos gamma = (c2 + k - L)(c2 + k + L) / (2 c2 k) and
    // 1 + cos gamma = (L - |c2 - k|)(L + |c2 - k|) / (2 c2 k): no cancellation near the stretched
    // or folded arm (for c2 = k, folded puts the wrist centre on axis 2, L -> 0).
    const double L = std::sqrt(L2);
    const double two_c2k = 2 * p.c2 * k;
    const double one_minus = (p.c2 + k - L) * (p.c2 + k + L) / two_c2k;
    const double d_ck = std::abs(p.c2 - k);
    const double one_plus = (L - d_ck) * (L + d_ck) / two_c2k;
    // Out of reach: the solutions are computed anyway and made NaN by adding `none` (no branch
    // on it; which poses are reachable is as random as the poses).
    const bool reachable = one_minus >= -kReachSlack && one_plus >= -kReachSlack;
    const double none = reachable ? 0.0 : std::numeric_limits<double>::quiet_NaN();
    written += reachable ? 4 : 0;
    const double om = std::max(one_minus, 0.0), op = std::max(one_plus, 0.0);
    const double cos_gamma = (op - om) / 2;
    const double sin_gamma = std::sqrt(om * op);  // of |gamma|
    const double gamma = 2 * fast_atan2(std::sqrt(om), std::sqrt(op));
    // c2 + k cos gamma and c2 cos gamma + k, each from the side of 1 +- cos gamma that is small.
    const bool folded = cos_gamma < 0;
    const double c2_k_cos = folded ? (p.c2 - k) + k * op : (p.c2 + k) - k * om;
    const double c2_cos_k = folded ? (k - p.c2) + p.c2 * op : (p.c2 + k) - p.c2 * om;
    // delta: the angle at axis 2 between the upper arm and the line to the wrist centre.
    const double delta = fast_atan2(k * sin_gamma, c2_k_cos);
    const double A = fast_atan2(u, w);  // direction of the wrist centre from axis 2, from vertical

    // m23 = A - psi3 + sigma (|gamma| - |delta|): cos/sin of A - psi3 and of |gamma| - |delta|
    // (the latter from the triangle: (c2 cos gamma + k, c2 sin gamma) / L, normalised).
    double cos_phi = 1, sin_phi = 0, cos_theta = 1, sin_theta = 0;
    const bool planar_ok = L > 0;  // L = 0: wrist centre on axis 2 (c2 = k, folded), q2 free
    if (planar_ok) {
      cos_phi = (w * p.c3 + u * p.a2) / (L * k);
      sin_phi = (u * p.c3 - w * p.a2) / (L * k);
      const double norm = std::sqrt(c2_cos_k * c2_cos_k + p.c2 * p.c2 * sin_gamma * sin_gamma);
      cos_theta = c2_cos_k / norm;
      sin_theta = p.c2 * sin_gamma / norm;
    }

    // Rows of M = Rz(-q1) R.
    const double M00 = c1 * R(0, 0) + s1 * R(1, 0), M02 = c1 * R(0, 2) + s1 * R(1, 2);
    const double M10 = -s1 * R(0, 0) + c1 * R(1, 0), M12 = -s1 * R(0, 2) + c1 * R(1, 2);
    const double M20 = R(2, 0), M22 = R(2, 2);

    for (int elbow = 0; elbow < 2; ++elbow) {
      // Elbow up: axis 3 above the shoulder-to-wrist line. In front that is gamma > 0; behind,
      // the arm plane is seen mirrored, so the sign swaps (see configuration_index).
      const double sigma = (elbow == 0) == (shoulder == 0) ? 1.0 : -1.0;
      const double q2 = A - sigma * delta;
      const double q3 = sigma * gamma - psi3;
      double c23, s23;
      if (planar_ok) {
        const double st = sigma * sin_theta;
        c23 = cos_phi * cos_theta - sin_phi * st;
        s23 = sin_phi * cos_theta + cos_phi * st;
      } else {
        c23 = std::cos(q2 + q3);
        s23 = std::sin(q2 + q3);
      }
      // W = Ry(-m23) M = Rz(q4) Ry(q5) Rz(q6); the entries the ZYZ angles need.
      const double W02 = c23 * M02 - s23 * M22, W12 = M12, W22 = s23 * M02 + c23 * M22;
      const double W00 = c23 * M00 - s23 * M20, W10 = M10, W20 = s23 * M00 + c23 * M20;
      const double s5 = std::sqrt(W02 * W02 + W12 * W12);
      const double q5 = fast_atan2(s5, W22);
      double q4 = 0, c4 = 1, s4 = 0;
      if (s5 > kWristEpsilon) {
        q4 = fast_atan2(W12, W02);
        c4 = W02 / s5;
        s4 = W12 / s5;
      }
      // q6 from the residual Ry(-q5) Rz(-q4) W = Rz(q6): it absorbs any error of q4 near the
      // singularity, so FK(IK) round-trips to rounding there too.
      const double s6 = -s4 * W00 + c4 * W10;
      const double c6 = W22 * (c4 * W00 + s4 * W10) - s5 * W20;
      const double q6 = fast_atan2(s6, c6);

      const int index = 4 * shoulder + 2 * elbow;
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
