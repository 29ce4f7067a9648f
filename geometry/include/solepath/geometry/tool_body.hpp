// The glue gun's body tested against the sole by ray casting: one wire cage, used by frames
// (leaning the tool axis where the body would meet the sole) and by export's safety check.
// Frame: the mesh frame of the RayCaster; mm.
#pragma once

#include "solepath/geometry/ray_caster.hpp"

namespace solepath::geometry {

/// The contact tolerance, mm: the gun's body starts this far behind the nozzle's end, so a nozzle
/// resting on the surface (the TCP on it, or nozzle_length_mm = 0 with the tool square to a flat
/// sole) touches the sole without the body cutting it. Frames' lean test and export's safety
/// check both start the body's cylinder here.
inline constexpr double kContactToleranceMm = 0.05;

/// A cylinder on the tool axis, from near_mm to far_mm behind the TCP.
struct BodyCylinder {
  double radius_mm = 0;
  double near_mm = 0;
  double far_mm = 0;
};

/// How far behind the TCP, along `out_axis` (unit, from the surface toward the gun), the deepest
/// hit of the cage's rays lies, or -1 when the cage meets nothing. The cage: generator lines
/// along the cylinder at its radius (every 3 mm round it, at least 12), at half of it and on the
/// axis, rings round it every 5 mm (both ends included), and four diameters across the end next
/// to the nozzle. A surface that enters the cylinder crosses its boundary along a curve, which
/// crosses a wire unless it stays within one cell of the cage. `radial`: unit, square to
/// `out_axis`, where the generators start. `first_only`: stop at the first hit (its depth; the
/// nozzle's end is cast first, where a tilted body usually meets the sole). `rays`: counts the
/// rays cast.
double body_cut(const RayCaster& sole, const Eigen::Vector3d& tcp, const Eigen::Vector3d& out_axis,
                const Eigen::Vector3d& radial, const BodyCylinder& body, bool first_only,
                int* rays = nullptr);

}  // namespace solepath::geometry
