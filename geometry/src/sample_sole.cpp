// Procedural sample soles: the options, the shapes and the analytic shape behind each (outline
// and top surface). The true rim is in sample_rim.cpp, the mesh in sample_mesh.cpp.
// docs/samples.md explains the construction and every constant.
#include "sample_sole_parts.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace solepath::geometry {
namespace {

using detail::kTwoPi;
using detail::number;

// The seed paper's gluing path is 581.9 mm long (PAPER.md, Table 1); the paper sole is scaled so
// that its true rim at the default 5 mm glue margin (DESIGN.md) has exactly that length.
constexpr double kPaperRimLength = 581.9;
constexpr double kPaperInset = 5;
constexpr double kPaperLengthTolerance = 1e-9;  // mm: the rim is 581.9 mm to within this

// The reference outline, drawn for a 270 mm sole (mm). Every outline scales with length / 270.
constexpr double kReferenceLength = 270;
constexpr double kDefaultLength = 270;
constexpr double kHeelRadius = 32;  // radius of curvature at the heel tip
constexpr double kToeRadius = 38;   // ... and at the toe tip
struct Station {
  double xi;     // x / length
  double value;  // mm at the reference length
};
// Half-widths (centre line to either side): heel 65 mm wide, narrow waist, 100 mm at the ball.
constexpr std::array<Station, 4> kHalfWidths{{{0.15, 32.5}, {0.45, 33.0}, {0.70, 50.0},
                                              {0.90, 37.0}}};
// Centre line: the waist moves toward the lateral side and the toe toward the medial side, which
// makes the lateral edge nearly straight and carves the concave medial arch.
constexpr std::array<Station, 6> kCentreLine{{{0.0, 0.0}, {0.15, 0.5}, {0.45, -10.0},
                                              {0.70, 4.0}, {0.90, 9.0}, {1.0, 12.0}}};

// Blends of the top surface, in xi = x / length and eta = y / length.
constexpr double kHeelLiftCentre = 0.45;  // the heel lift is half gone here
constexpr double kHeelLiftWidth = 0.12;
constexpr double kToeSpringStart = 0.75;  // the toe spring starts rising near the ball
constexpr double kToeSpringWidth = 0.06;
constexpr double kCrownWidth = 0.15;      // the crown falls to 1/e at |y| = 0.15 length

// Limits of the options.
constexpr int kMinTriangles = 1000;
constexpr int kMaxTriangles = 20'000'000;
constexpr double kMinLength = 100;
constexpr double kMaxLength = 500;

// The insole's heel cup (cup_radius below): a normalised radius u that is 1 on the heel's outline
// (nearly: behind the heel circle's centre it is an ellipse through the heel tip). The top rises as ((u - u0) / (1 - u0))^3 once the ellipse's normalised radius u passes u0 (C2), and the
// whole cup fades out along x past the heel.
constexpr double kCupStart = 0.5;        // u0
constexpr double kCupFadeCentre = 0.30;  // xi where the cup is half gone
constexpr double kCupFadeWidth = 0.05;
constexpr double kCupBlendXi = 0.02;     // width of the smooth max of xi and the heel's centre
// The arch bump: a Gaussian on the medial side of the waist (xi, eta = y / L, and its widths).
constexpr double kArchXi = 0.40, kArchEta = 0.07;
constexpr double kArchXiWidth = 0.09, kArchEtaWidth = 0.06;

struct ShapeDef {
  const char* name;
  const char* description;
  double base_mm, heel_lift_mm, toe_spring_mm, crown_mm, ripple_mm;
  double shell_mm = 0, cup_mm = 0, arch_mm = 0, tread_depth_mm = 0;
};
constexpr std::array<ShapeDef, 6> kShapes{{
    {"paper", "the classic sole scaled so its true rim at 5 mm inset is 581.9 mm long (the seed "
              "paper's path); length_mm must stay 0",
     7, 12, 10, 2, 0},
    {"classic", "270 mm sole (length_mm overrides): concave medial arch, 12 mm heel lift, 10 mm toe "
                "spring, 2 mm crown, at least 7 mm thick",
     7, 12, 10, 2, 0},
    {"flat", "classic outline with a flat top at z = 10 mm", 10, 0, 0, 0, 0},
    {"wavy", "classic outline, 22 mm toe spring, 14 mm heel lift and 1 mm ripples along x (7 "
             "waves): tilting normals for frame tests",
     7.5, 14, 22, 2, 1},
    {"insole", "classic outline as a 4 mm shell: a heel cup whose wall rises 20 mm at the outline, "
               "a 10 mm arch bump on the medial side, 6 mm toe spring; the rim crosses steep walls",
     4, 0, 6, 0, 0, 4, 20, 10, 0},
    {"tread", "classic outline, 10 mm outsole with lugs across it every 20 mm, 4 mm from groove to "
              "lug, walls at 68 deg at their steepest; 8 mm toe spring",
     10, 0, 8, 0, 0, 0, 0, 0, 4},
}};

const ShapeDef* find_shape(const std::string& name) {
  for (const ShapeDef& def : kShapes) {
    if (name == def.name) return &def;
  }
  return nullptr;
}

std::string shape_names() {
  std::string names;
  for (const ShapeDef& def : kShapes) {
    if (!names.empty()) names += ", ";
    names += def.name;
  }
  return names;
}

// Value and first two derivatives of a polynomial sum c[k] x^k (Horner).
struct PolyValue {
  double v = 0, d1 = 0, d2 = 0;
};
PolyValue evaluate(const std::array<double, 6>& c, double x) {
  PolyValue p;
  for (std::size_t k = c.size(); k-- > 0;) {
    p.d2 = p.d2 * x + 2 * p.d1;
    p.d1 = p.d1 * x + p.v;
    p.v = p.v * x + c[k];
  }
  return p;
}

// The degree-5 polynomial through six points (a Vandermonde solve; nodes in [0, 1], so the
// system is well conditioned).
std::array<double, 6> interpolate(const std::array<Station, 6>& points) {
  Eigen::Matrix<double, 6, 6> V;
  Eigen::Matrix<double, 6, 1> b;
  for (int i = 0; i < 6; ++i) {
    for (int k = 0; k < 6; ++k) V(i, k) = std::pow(points[i].xi, k);
    b(i) = points[i].value;
  }
  const Eigen::Matrix<double, 6, 1> c = V.fullPivLu().solve(b);
  std::array<double, 6> out{};
  for (int k = 0; k < 6; ++k) out[k] = c(k);
  return out;
}

// f(xi) such that the half-width 2 sqrt(xi (1 - xi)) f(xi) meets the stations and the ends are
// round with the given radii: near xi = 0 the half-width is 2 sqrt(xi) f(0), which is the circle
// of radius r when f(0) = sqrt(r L / 2).
std::array<double, 6> half_width_polynomial() {
  std::array<Station, 6> f{};
  f[0] = {0.0, std::sqrt(kHeelRadius * kReferenceLength / 2)};
  for (std::size_t i = 0; i < kHalfWidths.size(); ++i) {
    const double xi = kHalfWidths[i].xi;
    f[i + 1] = {xi, kHalfWidths[i].value / (2 * std::sqrt(xi * (1 - xi)))};
  }
  f[5] = {1.0, std::sqrt(kToeRadius * kReferenceLength / 2)};
  return interpolate(f);
}

double softplus(double u) { return u > 0 ? u + std::log1p(std::exp(-u)) : std::log1p(std::exp(u)); }
double logistic(double u) { return 1 / (1 + std::exp(-u)); }

SampleShape shape_at_length(const ShapeDef& def, double length) {
  SampleShape shape;
  shape.name = def.name;
  shape.length = length;
  const double scale = length / kReferenceLength;
  const std::array<double, 6> f = half_width_polynomial();
  const std::array<double, 6> m = interpolate(kCentreLine);
  for (std::size_t k = 0; k < 6; ++k) {
    shape.half_width[k] = scale * f[k];
    shape.centre[k] = scale * m[k];
  }
  shape.base_mm = def.base_mm;
  shape.heel_lift_mm = def.heel_lift_mm;
  shape.toe_spring_mm = def.toe_spring_mm;
  shape.crown_mm = def.crown_mm;
  shape.ripple_mm = def.ripple_mm;
  shape.shell_mm = def.shell_mm;
  shape.cup_mm = def.cup_mm;
  shape.arch_mm = def.arch_mm;
  shape.tread_depth_mm = def.tread_depth_mm;
  if (shape.tread_depth_mm > 0) {
    // Steepest slope (depth / 2) k (2 pi / period) / tanh(k) = tan(wall): k / tanh(k) rises
    // from 1 monotonically, so bisection finds k.
    const double target = std::tan(shape.tread_wall_deg * std::numbers::pi / 180) *
                          shape.tread_period_mm / (std::numbers::pi * shape.tread_depth_mm);
    if (!(target > 1)) throw std::logic_error("tread: the wall angle needs a sharper profile");
    double lo = 1e-6, hi = target + 1;
    for (int iteration = 0; iteration < 200; ++iteration) {
      const double mid = (lo + hi) / 2;
      (mid / std::tanh(mid) < target ? lo : hi) = mid;
    }
    shape.tread_k = (lo + hi) / 2;
  }
  return shape;
}

/// The heel cup's normalised radius u at (x, y) and its gradient: u^2 = (min(0, x - x_c) / a)^2
/// + ((y - m(xi')) / w(xi'))^2, with x_c = a the heel circle's centre and xi' a smooth maximum of
/// xi and xi_c = x_c / L. Behind x_c that is an ellipse through the heel tip and the outline at
/// x_c; beside and past it the outline's own centre line and half-width, so u = 1 on the outline
/// along the sides and the cup's wall stands as high all round the heel.
struct CupRadius {
  double u = 0;
  Eigen::Vector2d du = Eigen::Vector2d::Zero();
};
CupRadius cup_radius(const SampleShape& shape, double x, double y) {
  const double L = shape.length;
  const double xc = shape.heel_radius(), xi_c = xc / L, xi = x / L;
  const double v = (xi - xi_c) / kCupBlendXi;
  const double xi_m = xi_c + kCupBlendXi * softplus(v);  // smooth max(xi, xi_c)
  const double d_xi_m = logistic(v) / L;                 // d xi_m / dx
  const PolyValue f = evaluate(shape.half_width, xi_m), m = evaluate(shape.centre, xi_m);
  const double root = std::sqrt(xi_m * (1 - xi_m));
  const double w = 2 * root * f.v;
  const double dw = 2 * ((1 - 2 * xi_m) / (2 * root) * f.v + root * f.d1);  // dw / dxi
  const double dx = std::min(0.0, x - xc) / xc, dy = (y - m.v) / w;
  CupRadius r;
  r.u = std::sqrt(dx * dx + dy * dy);
  if (r.u > 0) {
    const double ddy_dx = -(m.d1 * w + (y - m.v) * dw) / (w * w) * d_xi_m;
    r.du = Eigen::Vector2d(dx / xc + dy * ddy_dx, dy / w) / r.u;
  }
  return r;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

void SampleOptions::validate() const {
  const ShapeDef* def = find_shape(shape);
  if (def == nullptr) {
    throw std::invalid_argument("shape = \"" + shape + "\": unknown (known: " + shape_names() +
                                ")");
  }
  if (triangles < kMinTriangles || triangles > kMaxTriangles) {
    throw std::invalid_argument("triangles = " + std::to_string(triangles) + ": must be in [" +
                                std::to_string(kMinTriangles) + ", " +
                                std::to_string(kMaxTriangles) + "]");
  }
  if (!std::isfinite(inset_mm) || inset_mm <= 0) {
    throw std::invalid_argument("inset_mm = " + number(inset_mm) + ": must be positive");
  }
  if (std::string(def->name) == "paper") {
    if (length_mm != 0) {
      throw std::invalid_argument("length_mm = " + number(length_mm) +
                                  ": must be 0 for shape paper (its length is fixed by its "
                                  "581.9 mm rim)");
    }
  } else if (!std::isfinite(length_mm) ||
             (length_mm != 0 && (length_mm < kMinLength || length_mm > kMaxLength))) {
    throw std::invalid_argument("length_mm = " + number(length_mm) + ": must be 0 or in [" +
                                number(kMinLength) + ", " + number(kMaxLength) + "]");
  }
}

Eigen::Vector2d SampleShape::outline(double t) const {
  const double xi = (1 - std::cos(t)) / 2;
  return {length * xi, evaluate(centre, xi).v - std::sin(t) * evaluate(half_width, xi).v};
}

Eigen::Vector2d SampleShape::outline_d1(double t) const {
  const double s = std::sin(t), c = std::cos(t);
  const double xi = (1 - c) / 2, dxi = s / 2;
  const PolyValue f = evaluate(half_width, xi), m = evaluate(centre, xi);
  return {length * dxi, m.d1 * dxi - c * f.v - s * f.d1 * dxi};
}

Eigen::Vector2d SampleShape::outline_d2(double t) const {
  const double s = std::sin(t), c = std::cos(t);
  const double xi = (1 - c) / 2, dxi = s / 2, ddxi = c / 2;
  const PolyValue f = evaluate(half_width, xi), m = evaluate(centre, xi);
  const double y2 = m.d2 * dxi * dxi + m.d1 * ddxi + s * f.v - 2 * c * f.d1 * dxi -
                    s * (f.d2 * dxi * dxi + f.d1 * ddxi);
  return {length * ddxi, y2};
}

Eigen::Vector2d SampleShape::outline_normal(double t) const {
  const Eigen::Vector2d tangent = outline_d1(t).normalized();
  return {tangent.y(), -tangent.x()};  // right of travel: outward for a counter-clockwise loop
}

double SampleShape::outline_curvature(double t) const {
  const Eigen::Vector2d d1 = outline_d1(t), d2 = outline_d2(t);
  const double speed = d1.norm();
  return (d1.x() * d2.y() - d1.y() * d2.x()) / (speed * speed * speed);
}

double SampleShape::min_convex_radius() const {
  // Dense sampling, then a golden-section polish around the largest curvature found.
  constexpr int kSamples = 8192;
  int best = 0;
  double best_curvature = -std::numeric_limits<double>::infinity();
  for (int j = 0; j < kSamples; ++j) {
    const double kappa = outline_curvature(kTwoPi * j / kSamples);
    if (kappa > best_curvature) {
      best_curvature = kappa;
      best = j;
    }
  }
  double a = kTwoPi * (best - 1) / kSamples, b = kTwoPi * (best + 1) / kSamples;
  const double golden = (std::sqrt(5.0) - 1) / 2;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double u = b - golden * (b - a), v = a + golden * (b - a);
    if (outline_curvature(u) > outline_curvature(v)) {
      b = v;
    } else {
      a = u;
    }
  }
  best_curvature = std::max(best_curvature, outline_curvature((a + b) / 2));
  return 1 / best_curvature;
}

double SampleShape::centre_line(double x) const { return evaluate(centre, x / length).v; }

// At the tips x'' = L / 2 and |y'| = f, so kappa = L / (2 f^2).
double SampleShape::heel_radius() const {
  const double f = evaluate(half_width, 0).v;
  return 2 * f * f / length;
}

double SampleShape::toe_radius() const {
  const double f = evaluate(half_width, 1).v;
  return 2 * f * f / length;
}

double SampleShape::top(double x, double y) const {
  const double xi = x / length, eta = y / length;
  const double heel = heel_lift_mm * 0.5 * (1 - std::tanh((xi - kHeelLiftCentre) / kHeelLiftWidth));
  const double spring = softplus((xi - kToeSpringStart) / kToeSpringWidth) /
                        softplus((1 - kToeSpringStart) / kToeSpringWidth);
  const double crown = crown_mm * std::exp(-(eta / kCrownWidth) * (eta / kCrownWidth));
  const double ripple = ripple_mm * std::sin(kTwoPi * ripple_waves * xi);
  double h = base_mm + heel + toe_spring_mm * spring * spring + crown + ripple;
  if (cup_mm > 0) {
    const double u = cup_radius(*this, x, y).u;
    const double rise = std::max(0.0, (u - kCupStart) / (1 - kCupStart));
    const double fade = 0.5 * (1 - std::tanh((xi - kCupFadeCentre) / kCupFadeWidth));
    h += cup_mm * fade * rise * rise * rise;
  }
  if (arch_mm > 0) {
    const double a = (xi - kArchXi) / kArchXiWidth, b = (eta - kArchEta) / kArchEtaWidth;
    h += arch_mm * std::exp(-a * a - b * b);
  }
  if (tread_depth_mm > 0) {
    const double phase = kTwoPi * x / tread_period_mm;
    h += 0.5 * tread_depth_mm * std::tanh(tread_k * std::sin(phase)) / std::tanh(tread_k);
  }
  return h;
}

double SampleShape::bottom(double x, double y) const { return shell_mm > 0 ? top(x, y) - shell_mm : 0.0; }

Eigen::Vector2d SampleShape::top_gradient(double x, double y) const {
  const double xi = x / length, eta = y / length;
  const double th = std::tanh((xi - kHeelLiftCentre) / kHeelLiftWidth);
  const double d_heel = -heel_lift_mm * 0.5 * (1 - th * th) / kHeelLiftWidth;
  const double u = (xi - kToeSpringStart) / kToeSpringWidth;
  const double reference = softplus((1 - kToeSpringStart) / kToeSpringWidth);
  const double d_spring =
      toe_spring_mm * 2 * softplus(u) * logistic(u) / (reference * reference * kToeSpringWidth);
  const double d_ripple = ripple_mm * kTwoPi * ripple_waves * std::cos(kTwoPi * ripple_waves * xi);
  const double d_crown = crown_mm * std::exp(-(eta / kCrownWidth) * (eta / kCrownWidth)) *
                         (-2 * eta / (kCrownWidth * kCrownWidth));
  Eigen::Vector2d g = Eigen::Vector2d(d_heel + d_spring + d_ripple, d_crown) / length;
  if (cup_mm > 0) {
    const CupRadius c = cup_radius(*this, x, y);
    const double tf = std::tanh((xi - kCupFadeCentre) / kCupFadeWidth);
    const double fade = 0.5 * (1 - tf);
    const double d_fade = -0.5 * (1 - tf * tf) / (kCupFadeWidth * length);
    if (c.u > kCupStart) {
      const double rise = (c.u - kCupStart) / (1 - kCupStart);
      const double d_rise = 3 * rise * rise / (1 - kCupStart);  // d(rise^3) / du
      g += cup_mm * (fade * d_rise * c.du + Eigen::Vector2d(d_fade * rise * rise * rise, 0));
    }
  }
  if (arch_mm > 0) {
    const double a = (xi - kArchXi) / kArchXiWidth, b = (eta - kArchEta) / kArchEtaWidth;
    const double bump = arch_mm * std::exp(-a * a - b * b);
    g += bump * Eigen::Vector2d(-2 * a / (kArchXiWidth * length), -2 * b / (kArchEtaWidth * length));
  }
  if (tread_depth_mm > 0) {
    const double phase = kTwoPi * x / tread_period_mm;
    const double lug = std::tanh(tread_k * std::sin(phase));
    g.x() += 0.5 * tread_depth_mm * (1 - lug * lug) * tread_k * std::cos(phase) *
             (kTwoPi / tread_period_mm) / std::tanh(tread_k);
  }
  return g;
}

Eigen::Vector3d SampleShape::top_normal(double x, double y) const {
  const Eigen::Vector2d g = top_gradient(x, y);
  return Eigen::Vector3d(-g.x(), -g.y(), 1).normalized();
}

Eigen::Vector3d SampleShape::rim_point(double t, double inset_mm) const {
  const Eigen::Vector2d p = outline(t) - inset_mm * outline_normal(t);
  return {p.x(), p.y(), top(p.x(), p.y())};
}

std::vector<std::pair<std::string, std::string>> sample_shapes() {
  std::vector<std::pair<std::string, std::string>> list;
  for (const ShapeDef& def : kShapes) list.emplace_back(def.name, def.description);
  return list;
}

SampleShape sample_shape(const SampleOptions& options) {
  options.validate();
  const ShapeDef& def = *find_shape(options.shape);
  if (std::string(def.name) != "paper") {
    return shape_at_length(def, options.length_mm > 0 ? options.length_mm : kDefaultLength);
  }
  // The rim length grows with the sole's length: bracket, then regula falsi (Illinois variant,
  // which keeps the bracket and converges superlinearly).
  const auto miss = [&](double length) {
    return sample_true_rim_length(shape_at_length(def, length), kPaperInset) - kPaperRimLength;
  };
  double a = kMinLength, b = kMaxLength;
  double fa = miss(a), fb = miss(b);
  if (!(fa < 0 && fb > 0)) {
    throw std::runtime_error("cannot bracket the paper sole's length for a " +
                             number(kPaperRimLength) + " mm rim");
  }
  int side = 0;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double c = (a * fb - b * fa) / (fb - fa);
    const double fc = miss(c);
    if (std::abs(fc) < kPaperLengthTolerance) return shape_at_length(def, c);
    if (fc < 0) {
      a = c;
      fa = fc;
      if (side == -1) fb /= 2;
      side = -1;
    } else {
      b = c;
      fb = fc;
      if (side == +1) fa /= 2;
      side = +1;
    }
  }
  throw std::runtime_error("the paper sole's length did not converge");
}

SampleSole make_sample_sole(const SampleOptions& options) {
  SampleSole sole;
  sole.shape = sample_shape(options);
  sole.length_mm = sole.shape.length;
  sole.rim = sample_true_rim(sole.shape, options.inset_mm);
  sole.mesh = detail::sample_mesh(sole.shape, options.triangles);
  return sole;
}

}  // namespace solepath::geometry
