// Shared test helpers: the named tolerances (stated once, here) and comparisons that report
// where they fail. Angles compare wrap-aware; rotations by geodesic angle.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <unistd.h>

namespace solepath::test {

/// A shell prefix that caps a command's address space at 4 GB, so a runaway allocation fails
/// instead of filling the machine. AddressSanitizer reserves terabytes of address space for its
/// shadow memory, so a sanitizer build cannot start under such a limit: there the prefix is empty
/// (and ASan's allocator reports an absurd allocation itself).
#if defined(__SANITIZE_ADDRESS__)
inline constexpr const char* kMemoryLimit = "";
#else
inline constexpr const char* kMemoryLimit = "ulimit -v 4000000; ";
#endif

namespace tol {
inline constexpr double fk_ik_mm = 1e-6;         ///< FK(IK(T)) position round trip
inline constexpr double fk_ik_rad = 1e-9;        ///< FK(IK(T)) rotation round trip
inline constexpr double rotation_rad = 1e-10;    ///< rotation convention round trips
inline constexpr double joint_rad = 1e-8;        ///< joint values compared after IK
inline constexpr double geometry_mm = 1e-6;      ///< exact geometric constructions
inline constexpr double rim_mm = 0.5;            ///< extracted rim against the analytic rim
inline constexpr double rim_accuracy_mm = 0.02;  ///< ... at about 100k triangles (issue 4)
inline constexpr double rim_normal_deg = 0.5;    ///< rim normal against the analytic normal
inline constexpr double rim_length_mm = 1.0;     ///< rim length against the analytic length
inline constexpr double spacing_rel = 0.01;      ///< resampled spacing spread
inline constexpr double golden_abs = 1e-6;       ///< golden numbers, absolute
inline constexpr double golden_rel = 1e-9;       ///< golden numbers, relative
inline constexpr double published_7_digits_mm = 1e-4;   ///< check values printed to 7 digits
inline constexpr double published_7_digits_rad = 1e-6;  ///< their rotation entries
inline constexpr double planned_speed_rel = 0.01;  ///< TCP speed of the interpolated reference
inline constexpr double simulate_rk4_rad = 1e-9;  ///< RK4 at 1 ms against the exact linear response
inline constexpr double exact_zero = 1e-12;       ///< zero in exact arithmetic, rounding only (any unit)
inline constexpr double pole_rel = 0.02;          ///< decay rate from a simulation against a pole
inline constexpr double paper_rim_length_mm = 1e-3;     ///< paper sample's analytic rim vs 581.9 mm
inline constexpr double unit_norm = 1e-12;              ///< norm of a vector built to be unit
inline constexpr double program_mm = 0.002;     ///< program targets read back (printed to 0.001 mm)
inline constexpr double program_deg = 0.002;    ///< their rotations (angles printed to 0.0001 deg)
inline constexpr double program_time_s = 1e-4;  ///< move time from a printed speed (0.001 mm/s)
inline constexpr double import_float32_mm = 1e-4;  ///< float32 file coordinates at 300 mm (issue 3)
inline constexpr double scan_rim_mm = 0.5;         ///< rim from a noisy scan against the clean mesh's
inline constexpr double moments_rad = 1e-9;        ///< principal axes from two exact moment formulas
inline constexpr double orient_width_mm = 0.25;    ///< half-length width from ~3 mm spaced vertices vs analytic
inline constexpr double across_threads = 1e-9;  ///< results across thread counts (DESIGN.md; mm, deg, unit vectors)
}  // namespace tol

/// Difference of two angles wrapped to (-pi, pi].
inline double angle_difference(double a, double b) {
  double d = std::remainder(a - b, 2 * std::numbers::pi);
  return d;
}

/// Geodesic angle between two rotations, accurate near 0 and pi (atan2 of the relative
/// rotation's quaternion, not acos of the trace).
inline double rotation_angle(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  const Eigen::Quaterniond q(A.transpose() * B);
  return 2 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

inline std::filesystem::path source_dir() { return SOLEPATH_SOURCE_DIR; }

/// ../shared beside the checkout, or $SOLEPATH_SHARED. Fails the test (not skips) when missing.
inline std::filesystem::path shared_dir() {
  const char* env = std::getenv("SOLEPATH_SHARED");
  std::filesystem::path dir = env ? env : SOLEPATH_SHARED_DEFAULT;
  if (!std::filesystem::is_directory(dir)) {
    ADD_FAILURE() << "shared data folder not found: " << dir << " (set SOLEPATH_SHARED)";
  }
  return dir;
}

/// A fresh empty folder under the build tree for one test's outputs.
inline std::filesystem::path scratch_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / "solepath_tests" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Writes `bytes` to `path` as they are (binary), replacing the file.
inline void write(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

/// `name` made this process's own ("name_PID"), for scratch folders and CLI log names: other
/// build trees on the same machine run these tests at the same time, in the same temporary
/// folder, and ctest runs the tests of one binary in parallel processes.
inline std::string own(const std::string& name) { return name + "_" + std::to_string(::getpid()); }

/// scratch_dir of this process's own: a fresh empty folder no other test process shares.
inline std::filesystem::path own_dir(const std::string& name) { return scratch_dir(own(name)); }

/// Distance from p to triangle abc (Ericson, Real-Time Collision Detection, 5.1.5).
inline double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                      const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  }
  const double denom = 1 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

}  // namespace solepath::test
