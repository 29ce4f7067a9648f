// The true rim of a sample sole: the outline offset inward by the glue margin and draped onto
// the top surface, with its analytic length by Gauss quadrature and points at equal 3D arc
// length. docs/samples.md gives the construction.
#include "polyline_ops.hpp"
#include "sample_sole_parts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace solepath::geometry {
namespace {

using detail::kTwoPi;
using detail::number;

constexpr double kPi = std::numbers::pi;

constexpr double kMaxRimSpacing = 0.5;  // mm between true-rim points (DESIGN.md)
constexpr int kRimPanels = 1024;        // Gauss panels over t for rim lengths (converged: docs)
// The tread's lug corners bend the rim within a fraction of a millimetre: 8 times as many panels
// (under 0.1 mm of rim each) keep its length converged as the smooth shapes' is.
constexpr int kTreadRimPanels = 8 * kRimPanels;

int rim_panels(const SampleShape& shape) { return shape.tread_depth_mm > 0 ? kTreadRimPanels : kRimPanels; }
constexpr double kRimChordError = 0.5e-3;  // mm: emitted rim polyline vs analytic length

// Gauss-Legendre nodes and weights on [-1, 1], by Newton's method on P_n.
template <int N>
struct GaussRule {
  std::array<double, N> x{}, w{};
  GaussRule() {
    for (int i = 0; i < N; ++i) {
      double z = std::cos(kPi * (i + 0.75) / (N + 0.5));
      double dp = 1;
      for (int iteration = 0; iteration < 100; ++iteration) {
        double p0 = 1, p1 = z;
        for (int k = 2; k <= N; ++k) {
          const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = N * (z * p1 - p0) / (z * z - 1);
        const double step = p1 / dp;
        z -= step;
        if (std::abs(step) < 1e-16) break;
      }
      x[i] = z;
      w[i] = 2 / ((1 - z * z) * dp * dp);
    }
  }
  template <class F>
  double integrate(const F& f, double a, double b) const {
    const double half = (b - a) / 2, mid = (a + b) / 2;
    double sum = 0;
    for (int i = 0; i < N; ++i) sum += w[i] * f(mid + half * x[i]);
    return sum * half;
  }
};
using Gauss8 = GaussRule<8>;

// |d/dt| of the draped rim at inset d: the planar offset moves at |c'| (1 - d kappa) along the
// outline tangent T, and the top surface adds the slope grad(h) . T.
struct RimSpeed {
  const SampleShape& shape;
  double inset;
  double operator()(double t) const {
    const Eigen::Vector2d d1 = shape.outline_d1(t);
    const double speed = d1.norm();
    const Eigen::Vector2d tangent = d1 / speed;
    const Eigen::Vector2d p = shape.outline(t) - inset * shape.outline_normal(t);
    const double slope = shape.top_gradient(p.x(), p.y()).dot(tangent);
    return speed * (1 - inset * shape.outline_curvature(t)) * std::sqrt(1 + slope * slope);
  }
};

void check_inset(const SampleShape& shape, double inset_mm) {
  const double limit = shape.min_convex_radius();
  if (!(inset_mm > 0) || !(inset_mm < limit)) {
    throw std::invalid_argument("inset_mm = " + number(inset_mm) +
                                ": must be positive and below the outline's smallest convex "
                                "radius of curvature (" +
                                number(limit) + " mm for " + shape.name + " at " +
                                number(shape.length) + " mm)");
  }
}

// Cumulative rim length at the panel ends t_k = 2 pi k / kRimPanels.
std::vector<double> rim_panel_lengths(const SampleShape& shape, double inset_mm,
                                      const Gauss8& rule) {
  const RimSpeed speed{shape, inset_mm};
  const int panels = rim_panels(shape);
  std::vector<double> cumulative(panels + 1, 0.0);
  const double dt = kTwoPi / panels;
  for (int k = 0; k < panels; ++k) {
    cumulative[k + 1] = cumulative[k] + rule.integrate(speed, k * dt, (k + 1) * dt);
  }
  return cumulative;
}

// Points at equal arc length s_i = i length / n: s(t) inverted inside its panel by Newton
// (s' = speed > 0 and smooth).
TrueRim rim_at_count(const SampleShape& shape, double inset_mm, const Gauss8& rule,
                     const std::vector<double>& cumulative, int n) {
  const RimSpeed speed{shape, inset_mm};
  const int panels = rim_panels(shape);
  const double dt = kTwoPi / panels;
  TrueRim rim;
  rim.length = cumulative.back();
  rim.points.reserve(n);
  rim.normals.reserve(n);
  rim.tangents.reserve(n);
  rim.s.reserve(n);
  std::size_t panel = 0;
  for (int i = 0; i < n; ++i) {
    const double target = rim.length * i / n;
    while (panel + 1 < static_cast<std::size_t>(panels) && cumulative[panel + 1] <= target) ++panel;
    const double t0 = static_cast<double>(panel) * dt;
    double t = t0 + dt * (target - cumulative[panel]) / (cumulative[panel + 1] - cumulative[panel]);
    for (int iteration = 0; iteration < 50; ++iteration) {
      const double error = cumulative[panel] + rule.integrate(speed, t0, t) - target;
      const double step = error / speed(t);
      t -= step;
      if (std::abs(step) < 1e-15) break;
    }
    const Eigen::Vector3d p = shape.rim_point(t, inset_mm);
    const Eigen::Vector2d tangent = shape.outline_d1(t).normalized();
    const double slope = shape.top_gradient(p.x(), p.y()).dot(tangent);
    rim.points.push_back(p);
    rim.normals.push_back(shape.top_normal(p.x(), p.y()));
    rim.tangents.push_back(Eigen::Vector3d(tangent.x(), tangent.y(), slope).normalized());
    rim.s.push_back(target);
  }
  return rim;
}

}  // namespace

double sample_true_rim_length(const SampleShape& shape, double inset_mm) {
  check_inset(shape, inset_mm);
  return rim_panel_lengths(shape, inset_mm, Gauss8{}).back();
}

TrueRim sample_true_rim(const SampleShape& shape, double inset_mm) {
  check_inset(shape, inset_mm);
  const Gauss8 rule;
  const std::vector<double> cumulative = rim_panel_lengths(shape, inset_mm, rule);
  const double length = cumulative.back();
  // At most 0.5 mm apart, and dense enough that the emitted polyline's own length is within
  // kRimChordError of the analytic length: the chord deficit falls as 1 / n^2, so one
  // correction of the count lands it (a second pass guards the estimate).
  int n = std::max(3, static_cast<int>(std::ceil(length / kMaxRimSpacing)));
  TrueRim rim = rim_at_count(shape, inset_mm, rule, cumulative, n);
  for (int pass = 0; pass < 3; ++pass) {
    const double deficit = length - detail::closed_length(rim.points);
    if (deficit < kRimChordError) break;
    n = static_cast<int>(std::ceil(n * std::sqrt(deficit / kRimChordError) * 1.05));
    rim = rim_at_count(shape, inset_mm, rule, cumulative, n);
  }
  return rim;
}

}  // namespace solepath::geometry
