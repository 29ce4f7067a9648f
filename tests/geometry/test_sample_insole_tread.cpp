// The insole and tread samples against what they are meant to be (issue 16, part 6): a 3-5 mm
// shell with a heel cup rising 15-25 mm and an arch bump, the rim over steep walls; an outsole
// with lugs 3-5 mm deep and 60-75 deg walls. Each checked on the analytic shape, its gradient
// against finite differences, its mesh against the shape, and its true rim against its
// definition (the rim's accuracy after extraction is RimAccuracy's, test_rim_accuracy.cpp).
#include "solepath/geometry/sample_sole.hpp"

#include "test_common.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace solepath::geometry {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2 * kPi;
constexpr double kDeg = 180 / kPi;

SampleShape shape_named(const std::string& name) {
  SampleOptions o;
  o.shape = name;
  return sample_shape(o);
}

/// The steepest slope of the top (deg) at a point, from its analytic gradient.
double slope_deg(const SampleShape& shape, double x, double y) {
  return std::atan(shape.top_gradient(x, y).norm()) * kDeg;
}

TEST(SampleInsoleTread, GradientsMatchFiniteDifferences) {
  for (const char* name : {"insole", "tread"}) {
    const SampleShape shape = shape_named(name);
    // Central differences at step g: truncation g^2 / 6 |h'''| (the lug walls bend within a
    // fraction of a mm, |h'''| of a few 1/mm^2) and rounding 1e-16 |h| / g, both below 1e-8.
    const double g = 1e-5;
    for (double x = 1.7; x < shape.length; x += 3.1) {
      const double t = std::acos(1 - 2 * x / shape.length);
      const double y_lo = shape.outline(t).y(), y_hi = shape.outline(kTwoPi - t).y();
      for (double f = 0.02; f < 1; f += 0.12) {
        const double y = y_lo + f * (y_hi - y_lo);
        const Eigen::Vector2d numeric((shape.top(x + g, y) - shape.top(x - g, y)) / (2 * g),
                                      (shape.top(x, y + g) - shape.top(x, y - g)) / (2 * g));
        EXPECT_LT((shape.top_gradient(x, y) - numeric).norm(), 1e-7) << name << " " << x << ", " << y;
      }
    }
  }
}

TEST(SampleInsoleTread, InsoleIsAFourMillimetreShellWithAHeelCupAndAnArchBump) {
  const SampleShape shape = shape_named("insole");
  // A shell: the bottom follows the top 4 mm below it, everywhere.
  for (double x = 2; x < shape.length; x += 7) {
    EXPECT_DOUBLE_EQ(shape.top(x, 3) - shape.bottom(x, 3), 4);
  }
  // The heel cup: the top at the heel's outline stands 15-25 mm above the heel's middle.
  const double heel_middle = shape.top(shape.heel_radius(), shape.centre_line(shape.heel_radius()));
  double wall = 0;
  for (int k = -40; k <= 40; ++k) {
    const Eigen::Vector2d c = shape.outline(kPi / 2 * k / 40.0 * 0.6);  // round the heel
    wall = std::max(wall, shape.top(c.x(), c.y()) - heel_middle);
  }
  EXPECT_GE(wall, 15);
  EXPECT_LE(wall, 25);
  // The arch bump: the medial side of the waist stands above the lateral side.
  const double x = 0.40 * shape.length;
  const double t = std::acos(1 - 2 * x / shape.length);
  const Eigen::Vector2d lateral = shape.outline(t), medial = shape.outline(kTwoPi - t);
  EXPECT_GT(shape.top(x, medial.y() - 6) - shape.top(x, lateral.y() + 6), 7);
  // The true rim crosses steep walls: round the heel it runs on the cup's wall.
  const TrueRim rim = sample_true_rim(shape, 5);
  double steepest = 0;
  for (const Eigen::Vector3d& n : rim.normals) steepest = std::max(steepest, std::acos(n.z()) * kDeg);
  EXPECT_GT(steepest, 50) << "the rim climbs the heel cup";
  EXPECT_LT(steepest, 80) << "a ray along up still meets the top there";
}

TEST(SampleInsoleTread, TreadLugsAreFourMillimetresDeepWithWallsOf60To75Degrees) {
  const SampleShape shape = shape_named("tread");
  // Along the middle of the sole (no heel lift, toe spring ~0): lug tops and groove bottoms.
  double lo = 1e9, hi = -1e9, steepest = 0;
  for (double x = 0.30 * shape.length; x < 0.55 * shape.length; x += 0.01) {
    lo = std::min(lo, shape.top(x, 0));
    hi = std::max(hi, shape.top(x, 0));
    steepest = std::max(steepest, slope_deg(shape, x, 0));
  }
  EXPECT_NEAR(hi - lo, 4, 0.05);
  EXPECT_GE(steepest, 60);
  EXPECT_LE(steepest, 75);
  EXPECT_NEAR(steepest, shape.tread_wall_deg, 0.5);
  // Flat lug tops and groove bottoms: the slope is small over most of a period.
  int flat = 0, samples = 0;
  for (double x = 100; x < 120; x += 0.01, ++samples) flat += slope_deg(shape, x, 0) < 10;
  EXPECT_GT(flat, samples / 2);
  // The true rim runs over the lugs: its normal tips forward and back at every wall, once per
  // wall crossed along both sides (at least 2 x 2 walls per 20 mm period over the sides).
  const TrueRim rim = sample_true_rim(shape, 5);
  int walls = 0;
  bool steep_before = false;
  for (const Eigen::Vector3d& n : rim.normals) {
    const bool steep = std::acos(n.z()) * kDeg > 45;
    walls += steep && !steep_before;
    steep_before = steep;
  }
  EXPECT_GE(walls, 2 * 2 * static_cast<int>(0.7 * shape.length / shape.tread_period_mm)) << walls;
  // Where the rim crosses a wall its height changes by the lug depth within about 2 mm along x.
  EXPECT_GT(std::abs(shape.top(105, 0) - shape.top(95, 0)), 3.5);
}

TEST(SampleInsoleTread, MeshCapsLieOnTheTopAndTheBottom) {
  for (const char* name : {"insole", "tread"}) {
    SampleOptions o;
    o.shape = name;
    o.triangles = 20000;
    const SampleSole sole = make_sample_sole(o);
    int top = 0, bottom = 0;
    for (const Eigen::Vector3d& v : sole.mesh.vertices) {
      const double t = sole.shape.top(v.x(), v.y()), b = sole.shape.bottom(v.x(), v.y());
      top += std::abs(v.z() - t) < 1e-9;
      bottom += std::abs(v.z() - b) < 1e-9;
      EXPECT_GE(v.z(), b - 1e-9) << name;
      EXPECT_LE(v.z(), t + 1e-9) << name;
    }
    EXPECT_GT(top, 0.4 * static_cast<double>(sole.mesh.vertices.size())) << name;
    EXPECT_GT(bottom, 0.4 * static_cast<double>(sole.mesh.vertices.size())) << name;
  }
}

}  // namespace
}  // namespace solepath::geometry
