// The glue gun's body tested against the sole by ray casting: one wire cage, used by frames
// (leaning the tool axis where the body would meet the sole) and by export's safety check.
// Frame: the mesh frame of the RayCaster; mm.
#pragma once

#include "solepath/geometry/ray_caster.hpp"

#include <vector>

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

/// One cylinder of a gun's body in the TCP frame (z the tool axis, pointing into the surface, so
/// the body lies at z < 0), from the centre of one end face to the other; mm. A tool's body is a
/// list of them (tool files, docs/tools.md); its first lies on the tool axis behind the nozzle.
struct GunCylinder {
  Eigen::Vector3d from_mm = Eigen::Vector3d::Zero();  ///< the end next to the nozzle
  Eigen::Vector3d to_mm = Eigen::Vector3d::Zero();
  double radius_mm = 0;
};

/// The numbers a further cylinder takes in a flat list (tool.extra_cylinders): from x, y, z, to
/// x, y, z, radius.
inline constexpr std::size_t kCylinderNumbers = 7;

/// A gun's whole body in the TCP frame: the one-cylinder shorthand (a cylinder of `radius_mm` on
/// the tool axis from `nozzle_length_mm` to `nozzle_length_mm + body_length_mm` behind the TCP;
/// none when the radius is 0) followed by `extra_cylinders`, kCylinderNumbers numbers each. The
/// one accessor of the body: frames, export's safety gate and any other collision check take
/// the body from here. Throws std::invalid_argument for a list whose length is not a multiple
/// of kCylinderNumbers, or a cylinder with no length or no radius.
std::vector<GunCylinder> gun_body(double radius_mm, double body_length_mm, double nozzle_length_mm,
                                  const std::vector<double>& extra_cylinders);

/// Checks a list of further cylinders as gun_body reads it; the message names the cylinder.
void check_extra_cylinders(const std::vector<double>& extra_cylinders);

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

/// The same cage round any cylinder of the body at the pose `T_mesh_tcp` (the cylinder given in
/// the TCP frame): the depth of the deepest hit behind the TCP along -z, or -1. The cylinder's
/// end next to the nozzle (`from_mm`) is moved `near_trim_mm` along its axis toward the other
/// end first (kContactToleranceMm for the first cylinder, 0 for the others).
double body_cut(const RayCaster& sole, const Eigen::Isometry3d& T_mesh_tcp,
                const GunCylinder& cylinder, double near_trim_mm, bool first_only,
                int* rays = nullptr);

}  // namespace solepath::geometry
