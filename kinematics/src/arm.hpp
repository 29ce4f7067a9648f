// Internal to the kinematics module: the closed forms of each kinematic class in model joints
// (model = robot * sign - offset). robot.cpp dispatches on Robot::kinematic_class and converts
// to and from robot joints; opw.cpp and ur.cpp hold the maths.
#pragma once

#include <array>
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "solepath/kinematics/robot.hpp"

// The IK's two hot functions are compiled twice on x86-64, for the baseline and for x86-64-v3
// (AVX2, FMA), and the loader picks the one the CPU runs (GCC/Clang function multiversioning):
// all 8 OPW solutions take 0.31 us with the baseline code and 0.24 us with v3 on this project's
// machine (bench/bench_kinematics.cpp; the target is 0.25). FMA rounds differently, so results
// may differ in the last bits between CPUs, never between runs on one.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define SOLEPATH_IK_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define SOLEPATH_IK_CLONES
#endif

namespace solepath::kinematics::detail {

/// Flange pose in the base frame for OPW model joints m.
Eigen::Isometry3d opw_forward(const OpwParameters& p, const Joints& m) noexcept;
/// The 8 solutions in model joints, in the order of inverse_kinematics, not wrapped (each angle
/// within [-2 pi, 2 pi]); an unreachable solution is NaN (written so, or left as the caller filled
/// it: fill `out` with NaN first). Returns how many valid solutions were found.
int opw_inverse(const OpwParameters& p, const Eigen::Isometry3d& T_base_flange,
                std::array<Joints, 8>& out) noexcept;
/// Configuration index of OPW model joints (see configuration_index).
int opw_configuration(const OpwParameters& p, const Joints& m) noexcept;

/// The six link frames of an OPW arm for model joints m (see link_frames).
std::array<Eigen::Isometry3d, 6> opw_link_frames(const OpwParameters& p, const Joints& m) noexcept;

Eigen::Isometry3d ur_forward(const UrParameters& p, const Joints& m) noexcept;
int ur_inverse(const UrParameters& p, const Eigen::Isometry3d& T_base_flange,
               std::array<Joints, 8>& out) noexcept;
/// UR's six Denavit-Hartenberg frames for model joints m (see link_frames).
std::array<Eigen::Isometry3d, 6> ur_link_frames(const UrParameters& p, const Joints& m) noexcept;
int ur_configuration(const UrParameters& p, const Joints& m) noexcept;

/// atan(t) for |t| <= tan(pi/8): t + t z P(z), z = t^2, with P the degree-11 Chebyshev
/// interpolant of (atan(t) / t - 1) / z on [0, tan^2(pi/8)], computed in 60-digit decimal
/// arithmetic (maximum relative error 1.2e-16 over the range, evaluated in double). T: double, or
/// a GCC/Clang vector of doubles (fast_atan2_n).
template <typename T>
inline T atan_reduced(T t) noexcept {
  const T z = t * t;
  // Estrin's scheme: shorter dependency chains than Horner's for the 12 coefficients.
  const T z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
  const T a0 = -0.3333333333333333 + 0.19999999999999804 * z;
  const T a1 = -0.14285714285659828 + 0.11111111105155447 * z;
  const T a2 = -0.09090908753500877 + 0.07692296375032143 * z;
  const T a3 = -0.06666424885738255 + 0.05878928997834775 * z;
  const T a4 = -0.05230454270650244 + 0.04551593220626549 * z;
  const T a5 = -0.034570561981427744 + 0.016285756855221028 * z;
  const T p = (a0 + a1 * z2) + (a2 + a3 * z2) * z4 + (a4 + a5 * z2) * z8;
  return t + t * z * p;
}

/// atan2 to within a few units in the last place (about 0.5 ulp before the final quadrant
/// corrections), about twice as fast as the C library's on this project's machine, where the
/// IK's 20 or so calls otherwise take three quarters of its time (perf). The argument is reduced to
/// |t| <= tan(pi/8) with a single division (t = lo / hi, or (lo - hi) / (lo + hi) and pi/4 added),
/// then atan_reduced. Zeros, infinities and NaN go to std::atan2.
inline double fast_atan2(double y, double x) noexcept {
  constexpr double kPi = 3.14159265358979323846;
  constexpr double kTanPi8 = 0.41421356237309504880;
  const double ax = std::abs(x), ay = std::abs(y);
  const double hi = std::max(ax, ay), lo = std::min(ax, ay);
  if (!(hi > 0 && hi <= std::numeric_limits<double>::max())) return std::atan2(y, x);
  // The selections below are arithmetic (0/1 factors from comparisons), not branches: the IK's
  // angles fall in every octant at random, and mispredicted branches cost more than the maths.
  const double upper = double(lo > kTanPi8 * hi);
  const double t = (lo - upper * hi) / (hi + upper * lo);
  double r = upper * (kPi / 4) + atan_reduced(t);
  const double steep = double(ay > ax);
  r = steep * (kPi / 2) + (1 - 2 * steep) * r;
  const double behind = double(std::signbit(x));
  r = behind * kPi + (1 - 2 * behind) * r;
  return std::copysign(r, y);
}

/// fast_atan2 of N pairs at once (N a multiple of 4): the same arithmetic in the same order, so
/// the same results to the bit, on four lanes of GCC/Clang vector extensions (two SSE2 operations
/// each where AVX is absent). The IK's atan2 calls come in independent groups (the shoulder's, the
/// arm plane's per shoulder, the wrist's per arm solution), so they can run side by side instead of
/// one after another. The lanes fast_atan2 leaves to std::atan2 (zeros, infinities, NaN) are redone
/// one by one afterwards.
template <int N>
inline void fast_atan2_n(const double (&y)[N], const double (&x)[N], double (&out)[N]) noexcept {
  static_assert(N % 4 == 0);
  using V = double __attribute__((vector_size(16)));
  using M = long long __attribute__((vector_size(16)));  // lane masks: -1 or 0
  constexpr double kPi = 3.14159265358979323846;
  constexpr double kTanPi8 = 0.41421356237309504880;
  constexpr long long kSign = static_cast<long long>(0x8000000000000000ull);
  auto pick = [](M mask, V if_true, V if_false) {
    return reinterpret_cast<V>((reinterpret_cast<M>(if_true) & mask) | (reinterpret_cast<M>(if_false) & ~mask));
  };
  auto as_01 = [](M mask) { return __builtin_convertvector(-mask, V); };  // 1.0 or 0.0
  for (int i = 0; i < N; i += 2) {
    V vy, vx;
    for (int l = 0; l < 2; ++l) vy[l] = y[i + l], vx[l] = x[i + l];
    const V ax = reinterpret_cast<V>(reinterpret_cast<M>(vx) & ~kSign);
    const V ay = reinterpret_cast<V>(reinterpret_cast<M>(vy) & ~kSign);
    const V hi = pick(ax < ay, ay, ax), lo = pick(ax < ay, ax, ay);  // std::max / std::min
    const V upper = as_01(lo > kTanPi8 * hi);
    const V t = (lo - upper * hi) / (hi + upper * lo);
    V r = upper * (kPi / 4) + atan_reduced(t);
    const V steep = as_01(ay > ax);
    r = steep * (kPi / 2) + (1 - 2 * steep) * r;
    const V behind = as_01(reinterpret_cast<M>(vx) < 0);  // the sign bit, as std::signbit
    r = behind * kPi + (1 - 2 * behind) * r;
    r = reinterpret_cast<V>((reinterpret_cast<M>(r) & ~kSign) | (reinterpret_cast<M>(vy) & kSign));
    for (int l = 0; l < 2; ++l) out[i + l] = r[l];
  }
  for (int i = 0; i < N; ++i) {
    const double hi = std::max(std::abs(x[i]), std::abs(y[i]));
    if (!(hi > 0 && hi <= std::numeric_limits<double>::max())) out[i] = std::atan2(y[i], x[i]);
  }
}

/// Angle wrapped to (-pi, pi] for angles below 1e15 rad, without branches on the angle (it is
/// applied to 48 values per IK call, which fall either side of +-pi at random): the nearest whole
/// turn is found by the round-to-nearest of adding and subtracting 1.5 * 2^52. NaN stays NaN.
inline double wrap_near(double angle) noexcept {
  constexpr double kPi = 3.14159265358979323846;
  constexpr double kTurn = 2 * kPi;
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52
  const double turns = (angle * (1 / kTurn) + kRound) - kRound;
  double wrapped = angle - turns * kTurn;
  wrapped += kTurn * double(wrapped <= -kPi);
  wrapped -= kTurn * double(wrapped > kPi);
  return wrapped;
}

}  // namespace solepath::kinematics::detail
