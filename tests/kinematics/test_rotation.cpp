// Rotation conventions: known matrices, round trips, and every singular case FORMATS.md lists.
#include <cmath>
#include <numbers>
#include <random>

#include "solepath/kinematics/rotation.hpp"
#include "test_common.hpp"
#include "test_rotations.hpp"

namespace solepath::kinematics {
namespace {

using solepath::test::angle_difference;
using solepath::test::from_rotation_vector;
using solepath::test::from_zyz;
using solepath::test::to_zyz;
namespace tol = solepath::test::tol;
constexpr double pi = std::numbers::pi;

// Elementary rotations written out, independent of Eigen::AngleAxis used in the library.
Eigen::Matrix3d Rx(double t) {
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, std::cos(t), -std::sin(t), 0, std::sin(t), std::cos(t);
  return R;
}
Eigen::Matrix3d Ry(double t) {
  Eigen::Matrix3d R;
  R << std::cos(t), 0, std::sin(t), 0, 1, 0, -std::sin(t), 0, std::cos(t);
  return R;
}
Eigen::Matrix3d Rz(double t) {
  Eigen::Matrix3d R;
  R << std::cos(t), -std::sin(t), 0, std::sin(t), std::cos(t), 0, 0, 0, 1;
  return R;
}

// Geodesic angle from the skew part and the trace: atan2(|vee(R - R^T)| / 2, (tr R - 1) / 2).
// Independent of the library's quaternion-based rotation_angle_between, and accurate near 0.
double geodesic(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  const Eigen::Matrix3d R = A.transpose() * B;
  const Eigen::Vector3d v(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  return std::atan2(v.norm() / 2, (R.trace() - 1) / 2);
}

Eigen::Vector3d random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  Eigen::Vector3d v(n(rng), n(rng), n(rng));
  return v.normalized();
}

TEST(Rotation, ZyxMatchesWrittenOutProduct) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-pi, pi);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d abc(u(rng), u(rng) / 2, u(rng));
    const Eigen::Matrix3d expected = Rz(abc[0]) * Ry(abc[1]) * Rx(abc[2]);
    EXPECT_LT(geodesic(from_zyx(abc), expected), tol::rotation_rad) << "sample " << i;
  }
  // A = 90 deg turns x into y (KUKA: A about Z).
  const Eigen::Vector3d y = from_zyx({pi / 2, 0, 0}) * Eigen::Vector3d::UnitX();
  EXPECT_LT((y - Eigen::Vector3d::UnitY()).norm(), tol::rotation_rad);
}

TEST(Rotation, ZyxRoundTripRecoversAngles) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-pi, pi);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d abc(u(rng), 0.999 * u(rng) / 2, u(rng));
    const Eigen::Vector3d back = to_zyx(from_zyx(abc));
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(angle_difference(back[k], abc[k]), 0, 1e-9) << "sample " << i << " angle " << k;
    }
    EXPECT_LT(geodesic(from_zyx(back), from_zyx(abc)), tol::rotation_rad) << "sample " << i;
  }
}

TEST(Rotation, ZyxGimbalLockPutsEverythingIntoA) {
  for (double b : {pi / 2, -pi / 2}) {
    for (double a : {-2.5, -0.3, 0.0, 0.7, 3.0}) {
      for (double c : {-1.0, 0.0, 0.4, 2.9}) {
        const Eigen::Matrix3d R = Rz(a) * Ry(b) * Rx(c);
        const Eigen::Vector3d abc = to_zyx(R);
        EXPECT_NEAR(abc[2], 0, tol::rotation_rad);
        EXPECT_NEAR(angle_difference(abc[1], b), 0, 1e-7);
        // At b = +90 deg only c - a matters, at b = -90 deg only c + a.
        const double expected_a = b > 0 ? a - c : a + c;
        EXPECT_NEAR(angle_difference(abc[0], expected_a), 0, 1e-7) << a << " " << b << " " << c;
        EXPECT_LT(geodesic(from_zyx(abc), R), tol::rotation_rad) << a << " " << b << " " << c;
      }
    }
  }
}

TEST(Rotation, ZyxNearGimbalLockStillRoundTrips) {
  for (double eps : {1e-4, 1e-7, 1e-9, 1e-11, 1e-13, 1e-15}) {
    for (double b : {pi / 2 - eps, -pi / 2 + eps}) {
      const Eigen::Matrix3d R = Rz(0.8) * Ry(b) * Rx(-1.9);
      EXPECT_LT(geodesic(from_zyx(to_zyx(R)), R), tol::rotation_rad) << "eps " << eps;
    }
  }
}

TEST(Rotation, ZyzMatchesThePapersFormulas) {
  // PAPER.md step 3: phi = atan2(a_y, a_x), theta = atan2(sqrt(a_x^2 + a_y^2), a_z),
  // psi = atan2(o_z, -n_z) for R = [n o a].
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-pi, pi);
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d ptp(u(rng), 0.01 + 0.98 * std::abs(u(rng)), u(rng));
    const Eigen::Matrix3d R = Rz(ptp[0]) * Ry(ptp[1]) * Rz(ptp[2]);
    EXPECT_LT(geodesic(from_zyz(ptp), R), tol::rotation_rad);
    const Eigen::Vector3d n = R.col(0), o = R.col(1), a = R.col(2);
    const Eigen::Vector3d paper(std::atan2(a.y(), a.x()),
                                std::atan2(std::hypot(a.x(), a.y()), a.z()),
                                std::atan2(o.z(), -n.z()));
    const Eigen::Vector3d ours = to_zyz(R);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(angle_difference(ours[k], paper[k]), 0, 1e-9) << "sample " << i << " angle " << k;
      EXPECT_NEAR(angle_difference(ours[k], ptp[k]), 0, 1e-9) << "sample " << i << " angle " << k;
    }
  }
}

TEST(Rotation, ZyzSingularThetaZeroAndPi) {
  for (double phi : {-2.0, 0.0, 1.1, 3.1}) {
    for (double psi : {-0.6, 0.0, 2.2}) {
      for (double theta : {0.0, pi, 1e-14, pi - 1e-14, 1e-8, pi - 1e-8}) {
        const Eigen::Matrix3d R = Rz(phi) * Ry(theta) * Rz(psi);
        const Eigen::Vector3d back = to_zyz(R);
        EXPECT_GE(back[1], 0.0);
        EXPECT_LE(back[1], pi);
        EXPECT_LT(geodesic(from_zyz(back), R), tol::rotation_rad)
            << phi << " " << theta << " " << psi;
      }
      // Exactly singular: everything goes into phi.
      EXPECT_NEAR(to_zyz(Rz(phi) * Rz(psi))[2], 0, tol::rotation_rad);
      EXPECT_NEAR(angle_difference(to_zyz(Rz(phi) * Rz(psi))[0], phi + psi), 0, 1e-12);
      EXPECT_NEAR(angle_difference(to_zyz(Rz(phi) * Ry(pi) * Rz(psi))[0], phi - psi), 0, 1e-12);
    }
  }
}

TEST(Rotation, QuaternionKnownValueAndSign) {
  // 90 deg about z: q = (cos 45, 0, 0, sin 45).
  const Eigen::Quaterniond q = to_quaternion(Rz(pi / 2));
  EXPECT_NEAR(q.w(), std::sqrt(0.5), tol::rotation_rad);
  EXPECT_NEAR(q.z(), std::sqrt(0.5), tol::rotation_rad);
  EXPECT_NEAR(q.x(), 0, tol::rotation_rad);
  EXPECT_NEAR(q.y(), 0, tol::rotation_rad);
  // 270 deg about z is -90 deg: w >= 0 forces (cos 45, 0, 0, -sin 45).
  const Eigen::Quaterniond q270 = to_quaternion(Rz(1.5 * pi));
  EXPECT_NEAR(q270.w(), std::sqrt(0.5), tol::rotation_rad);
  EXPECT_NEAR(q270.z(), -std::sqrt(0.5), tol::rotation_rad);

  std::mt19937 rng(14);
  std::uniform_real_distribution<double> angle(0, pi);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d k = random_unit(rng);
    const double t = i < 100 ? pi - 1e-9 * i : angle(rng);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(t, k).toRotationMatrix();
    const Eigen::Quaterniond qi = to_quaternion(R);
    EXPECT_GE(qi.w(), 0.0);
    EXPECT_NEAR(qi.norm(), 1.0, 1e-15);
    EXPECT_LT(geodesic(qi.toRotationMatrix(), R), tol::rotation_rad) << "sample " << i;
  }
}

TEST(Rotation, RotationVectorRoundTripIncludingNearZeroAndPi) {
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> angle(0, pi);
  std::vector<double> angles = {0.0,  1e-15,     1e-12,     1e-9,      1e-6,
                                1e-3, pi - 1e-3, pi - 1e-6, pi - 1e-9, pi - 1e-12};
  for (int i = 0; i < 300; ++i) angles.push_back(angle(rng));
  for (double t : angles) {
    const Eigen::Vector3d k = random_unit(rng);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(t, k).toRotationMatrix();
    const Eigen::Vector3d r = to_rotation_vector(R);
    EXPECT_LE(r.norm(), pi + 1e-15);
    // Ground truth: axis * angle (unique below pi).
    EXPECT_LT((r - k * t).norm(), tol::rotation_rad) << "angle " << t;
    EXPECT_LT(geodesic(from_rotation_vector(r), R), tol::rotation_rad) << "angle " << t;
    EXPECT_LT(geodesic(from_rotation_vector(k * t), R), tol::rotation_rad) << "angle " << t;
  }
}

TEST(Rotation, RotationVectorAtExactlyPi) {
  for (const Eigen::Vector3d& k :
       {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1),
        Eigen::Vector3d(1.0 / 3, 2.0 / 3, -2.0 / 3)}) {
    const Eigen::Matrix3d R = Eigen::Matrix3d::Identity() * -1 + 2 * k * k.transpose();  // 180 deg
    const Eigen::Vector3d r = to_rotation_vector(R);
    EXPECT_NEAR(r.norm(), pi, tol::rotation_rad);
    // r = +-pi k: both are the same rotation.
    EXPECT_NEAR(std::abs(r.normalized().dot(k)), 1.0, tol::rotation_rad);
    EXPECT_LT(geodesic(from_rotation_vector(r), R), tol::rotation_rad);
  }
}

TEST(Rotation, GeodesicAngleIsExactForSmallAndLargeAngles) {
  for (double t : {0.0, 1e-12, 1e-9, 1e-5, 0.3, 2.0, pi - 1e-9, pi}) {
    const double measured = rotation_angle_between(Rx(0.4) * Rz(1.0), Rx(0.4) * Rz(1.0 + t));
    EXPECT_NEAR(measured, t, 1e-15 + 1e-12 * t) << "angle " << t;
  }
  // Wraps: 350 deg apart is 10 deg.
  EXPECT_NEAR(rotation_angle_between(Ry(0.1), Ry(0.1 + 35 * pi / 18)), pi / 18, tol::rotation_rad);
}

}  // namespace
}  // namespace solepath::kinematics
