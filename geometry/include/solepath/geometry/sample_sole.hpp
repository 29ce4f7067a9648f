// Procedural soles for tests and demos, with their true rim computed from the analytic shape.
//
// Sole frame = mesh frame (mm): x heel to toe, y toward the medial (arch) side, z up out of the
// bonding surface. The heel tip is at the origin. The bottom is flat at z = 0; the top (the
// bonding surface, +z) is a smooth height function z = h(x, y) with toe spring, heel lift and a
// crown; the side wall is vertical along an outline that is a smooth closed curve with a concave
// medial arch. The insole is a shell instead (its bottom follows the top), the tread's top has
// lugs. The mesh is watertight, manifold and oriented outward. docs/samples.md gives the
// formulas and every constant.
#pragma once

#include "solepath/geometry/types.hpp"

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace solepath::geometry {

struct SampleOptions {
  std::string shape = "paper";   ///< one of sample_shapes()
  int triangles = 20000;         ///< approximate triangle count (the mesh lands within +-20%)
  double inset_mm = 5;           ///< glue margin of the true rim
  double length_mm = 0;          ///< heel-to-toe length; 0 = the shape's own. Must stay 0 for
                                 ///< "paper", whose length is fixed by its 581.9 mm rim
  void validate() const;         ///< throws std::invalid_argument naming the field
};

/// The true rim: dense (at most 0.5 mm apart), closed, on the top surface, counter-clockwise seen
/// from +z, starting at the heel. Normals unit, out of the material; tangents unit, along travel.
struct TrueRim {
  std::vector<Eigen::Vector3d> points, normals, tangents;
  std::vector<double> s;   ///< arc length from the first point, mm
  double length = 0;       ///< closed 3D length, mm
};

/// The analytic shape behind a sample sole (sole frame, mm, radians). Made by sample_shape().
///
/// Outline c(t), t in [0, 2 pi), counter-clockwise seen from +z:
///   xi = (1 - cos t) / 2,  x = L xi,  y = m(xi) - sin(t) f(xi)
/// with f, m polynomials of degree 5 (half-width and centre-line shape, mm; m(0) = 0, f > 0).
/// c(0) is the heel tip (0, 0), c(pi) the toe tip (L, .); t in (0, pi) is the lateral side,
/// (pi, 2 pi) the medial side, and c(t), c(2 pi - t) share x. The half-width is
/// 2 sqrt(xi (1 - xi)) f(xi).
struct SampleShape {
  std::string name;
  double length = 270;                   ///< heel-to-toe length L, mm
  std::array<double, 6> half_width{};    ///< f(xi) = sum half_width[k] xi^k, mm at this length
  std::array<double, 6> centre{};        ///< m(xi) = sum centre[k] xi^k, mm at this length
  // Top z = h(x, y) = base + heel lift + toe spring + crown + ripple, all in mm (not scaled with
  // the length; the places where they act are). See docs/samples.md for the blend functions.
  double base_mm = 7;        ///< thickness of the forefoot
  double heel_lift_mm = 12;  ///< extra height at the heel, fading out toward the waist
  double toe_spring_mm = 10; ///< extra height at the toe tip, rising from the ball
  double crown_mm = 2;       ///< extra height along y = 0, fading toward the edges
  double ripple_mm = 0;      ///< amplitude of waves along x
  int ripple_waves = 7;      ///< number of ripple wavelengths over the length
  // The insole's terms (docs/samples.md): a shell of constant vertical thickness whose heel cup
  // rises toward the outline and whose arch bump stands on the medial side.
  double shell_mm = 0;       ///< > 0: the bottom is top - shell_mm (an insole); 0: flat at z = 0
  double cup_mm = 0;         ///< heel cup: rise of the top at the heel's outline
  double arch_mm = 0;        ///< arch bump: its height on the medial side at the waist
  // The tread's lugs: bands across the sole (along y), tread_period_mm apart, tread_depth_mm
  // from groove to lug, with walls at tread_wall_deg at their steepest.
  double tread_depth_mm = 0;
  double tread_period_mm = 20;
  double tread_wall_deg = 68;
  /// The profile's sharpness k (set by sample_shape from the three above): the lug profile is
  /// (depth / 2) tanh(k sin(2 pi x / period)) / tanh(k), steepest where it crosses its middle.
  double tread_k = 0;

  Eigen::Vector2d outline(double t) const;          ///< c(t), mm
  Eigen::Vector2d outline_d1(double t) const;       ///< dc/dt, mm/rad
  Eigen::Vector2d outline_d2(double t) const;       ///< d2c/dt2, mm/rad^2
  Eigen::Vector2d outline_normal(double t) const;   ///< unit, pointing out of the sole
  double outline_curvature(double t) const;         ///< signed, 1/mm: > 0 convex, < 0 concave
  double min_convex_radius() const;                 ///< smallest radius where convex, mm
  double centre_line(double x) const;               ///< y midway between the two sides at x, mm
  double heel_radius() const;                       ///< radius of curvature at the heel tip, mm
  double toe_radius() const;                        ///< radius of curvature at the toe tip, mm
  double top(double x, double y) const;             ///< h(x, y), mm
  double bottom(double x, double y) const;          ///< the bottom's z: 0, or h - shell_mm
  Eigen::Vector2d top_gradient(double x, double y) const;  ///< (dh/dx, dh/dy), unitless
  Eigen::Vector3d top_normal(double x, double y) const;    ///< unit, (-h_x, -h_y, 1) normalised
  /// The true rim point at outline parameter t for inset d: c(t) - d n(t), draped onto z = h.
  Eigen::Vector3d rim_point(double t, double inset_mm) const;
};

struct SampleSole {
  TriMesh mesh;
  TrueRim rim;
  double length_mm = 0;    ///< the heel-to-toe length used
  SampleShape shape;       ///< the analytic shape the mesh and the rim were made from
};

/// Shape names with a one-line description each: {"paper", "..."}, ...
std::vector<std::pair<std::string, std::string>> sample_shapes();

/// The analytic shape for the options (shape and length_mm; "paper" solves for its length).
/// Throws std::invalid_argument (via options.validate()) for bad options.
SampleShape sample_shape(const SampleOptions& options);

/// The true rim of `shape` at inset `inset_mm`: points at equal 3D arc length, at most 0.5 mm
/// apart and dense enough that their closed polyline is within 0.5e-3 mm of `length` (about
/// 0.2 mm apart), starting at t = 0: the rim point (inset_mm, 0) behind the heel tip, which is
/// the rim's smallest x. `length` is the analytic length (Gauss quadrature of |d rim / dt|, the
/// limit of ever denser polylines). Throws std::invalid_argument when inset_mm is not in
/// (0, min_convex_radius()).
TrueRim sample_true_rim(const SampleShape& shape, double inset_mm);

/// The 3D length of the true rim alone (what sample_true_rim puts in `length`), mm.
double sample_true_rim_length(const SampleShape& shape, double inset_mm);

SampleSole make_sample_sole(const SampleOptions& options);

}  // namespace solepath::geometry
