// The geometric stages of the chain: orient, extract_rim, resample, frames.
// Each is a pure free function; options validate() throws std::invalid_argument naming the field;
// failure to serve valid input throws std::runtime_error with a one-line reason.
#pragma once

#include "solepath/geometry/ray_caster.hpp"
#include "solepath/geometry/types.hpp"
#include "solepath/options/fields.hpp"

#include <concepts>
#include <string>
#include <type_traits>

namespace solepath::geometry {

/// Bounding box of the mesh's vertices (mm). Throws std::invalid_argument when empty.
Eigen::AlignedBox3d bounding_box(const TriMesh& mesh);

struct OrientOptions {
  /// Mesh direction out of the bonding surface (the side the glue goes on): "auto", an axis
  /// "+x" "-x" "+y" "-y" "+z" "-z", or a vector "x,y,z" (normalised here).
  std::string up = "auto";
  /// Mesh direction from heel to toe, in the same forms. A given toe is made perpendicular to
  /// `up` (it must be at least 30 deg away from parallel).
  std::string toe = "auto";
  void validate() const;  ///< throws std::invalid_argument naming the field and its value
};

template <typename Self, typename Visitor>
  requires std::same_as<std::remove_const_t<Self>, OrientOptions>
void visit_fields(Self& o, Visitor& v) {
  v.text({"up", "", "mesh direction out of the bonding surface: auto, +x -x +y -y +z -z, or a vector \"x,y,z\" (normalised)"}, o.up);
  v.text({"toe", "", "mesh direction from heel to toe, same forms; made perpendicular to up (at least 30 deg from parallel to it)"}, o.toe);
}

/// The sole frame T_mesh_sole: x heel to toe, z out of the bonding surface, y = z x x. Origin at
/// the centre of the mesh's bounding box in the sole's x and y and at the highest point of the
/// mesh in the sole's z (the top of the bonding surface; the mesh's extreme point along z is on
/// a face that faces +z).
///
/// up = auto: the surface's thinnest principal direction (area-weighted PCA of the surface);
/// of its two sides the flatter one is taken as the bottom (a sole lies on its flat outsole) and
/// the axis is refined to that side's mean face normal. toe = auto: the longest principal
/// direction perpendicular to up; the toe is at the wider end. `confidence` is the smallest of
/// the confidences of the decisions made automatically (1 when both axes are given).
SoleFrame orient(const TriMesh& mesh, const OrientOptions& options);

/// What the mesh says about a frame's choices, whichever way they were made: the evidence that
/// `orient` weighs for `auto`, measured for the given frame (for report.json, and to warn when a
/// configured axis looks wrong).
struct OrientEvidence {
  double flat_up = 0;        ///< share of the +z-facing area within 3 deg of the side's mean normal
  double flat_down = 0;      ///< the same for the -z-facing side
  double width_toe_mm = 0;   ///< widest extent along sole y in the toe half
  double width_heel_mm = 0;  ///< the same in the heel half
  double thickness_ratio = 0;  ///< spread along z over the smaller spread in the sole's xy plane
  double length_ratio = 0;     ///< spread along x over the spread along y
  double up_confidence = 0;    ///< 0..1: z (axis and side) as the data would pick it
  double toe_confidence = 0;   ///< 0..1: x (axis and end) as the data would pick it
  std::string reason;          ///< one line: why these axes, and any doubt
};
OrientEvidence orient_evidence(const TriMesh& mesh, const SoleFrame& frame);

/// How extract_rim finds the outline (see extract_rim below).
enum class RimMethod { outline, section, boundary };
inline constexpr options::Choices<RimMethod, 3> kRimMethods{
    {{RimMethod::outline, "outline"}, {RimMethod::section, "section"}, {RimMethod::boundary, "boundary"}}};
constexpr std::string_view to_string(RimMethod m) noexcept { return options::name_of(kRimMethods, m); }

struct ExtractRimOptions {
  RimMethod method = RimMethod::outline;
  double inset_mm = 5;                ///< glue margin inside the outline
  double outline_depth_mm = 30;       ///< outline: sections down to this depth below the top
  double section_step_mm = 2;         ///< outline: spacing of those sections
  double section_depth_mm = 3;        ///< section: the one plane, this far below the top
  double outline_tolerance_mm = 0.01; ///< outline simplified within this before the inset
  double drape_spacing_mm = 0.5;      ///< inset points are draped at least this densely
  double normal_radius_mm = 3;        ///< normals averaged over this radius (0 = face normal)
  void validate() const;
};

template <typename Self, typename Visitor>
  requires std::same_as<std::remove_const_t<Self>, ExtractRimOptions>
void visit_fields(Self& o, Visitor& v) {
  using options::Range;
  v.choice({"method", "", "outline (sections in a band below the top), section (one plane) or boundary (an open patch's border)"}, o.method, kRimMethods);
  v.number({"inset_mm", "mm", "glue margin inside the outline"}, o.inset_mm, Range{0, 1000, true});
  v.number({"outline_depth_mm", "mm", "outline: sections down to this depth below the top"}, o.outline_depth_mm, Range{0, 1000, true});
  v.number({"section_step_mm", "mm", "outline: spacing of the sections (the first at half a step)"}, o.section_step_mm, Range{0.01, 1000});
  v.number({"section_depth_mm", "mm", "section: the plane's depth below the top"}, o.section_depth_mm, Range{0, 1000, true});
  v.number({"outline_tolerance_mm", "mm", "outline simplified within this before the inset"}, o.outline_tolerance_mm, Range{0, 1});
  v.number({"drape_spacing_mm", "mm", "the inset is draped at least this densely"}, o.drape_spacing_mm, Range{0.001, 100});
  v.number({"normal_radius_mm", "mm", "neighbourhood of the normals (resample uses it too); 0 = face normal"}, o.normal_radius_mm, Range{0, 50});
}

/// The rim: the sole's outline seen along z, inset in 2D, draped onto the bonding surface.
/// outline: the 2D union of every closed section loop (CGAL slicer, one AABB tree) in the band
/// from the sole's highest point (+z, the bonding surface) down to outline_depth_mm, so an upper
/// that overhangs the outsole higher up, or a toe and heel at different heights, do not matter.
/// section: the loops of one plane section_depth_mm below the top. boundary: the longest closed
/// boundary loop of the welded mesh (an open scanned patch), seen along z.
/// The outline is inset by the straight skeleton (CGAL) and draped by casting rays along -z of
/// the sole frame (Embree), keeping the first hit and the neighbourhood-averaged normal.
Rim extract_rim(const RayCaster& caster, const SoleFrame& frame, const ExtractRimOptions& options);

/// Where the resampled loop starts (see resample below).
enum class StartRule { heel, toe, medial, lateral };
inline constexpr options::Choices<StartRule, 4> kStartRules{{{StartRule::heel, "heel"},
                                                             {StartRule::toe, "toe"},
                                                             {StartRule::medial, "medial"},
                                                             {StartRule::lateral, "lateral"}}};
constexpr std::string_view to_string(StartRule r) noexcept { return options::name_of(kStartRules, r); }

struct ResampleOptions {
  double spacing_mm = 4;        ///< target spacing (0 = use `points`)
  int points = 0;               ///< number of points (0 = use `spacing_mm`)
  StartRule start = StartRule::heel;
  double normal_radius_mm = 3;  ///< as extract_rim's (derived: extract_rim.normal_radius_mm)
  void validate() const;
};

template <typename Self, typename Visitor>
  requires std::same_as<std::remove_const_t<Self>, ResampleOptions>
void visit_fields(Self& o, Visitor& v) {
  using options::Range;
  // Bounds that keep a typing slip from asking for millions of points (a sole's rim is < 2 m).
  v.number({"spacing_mm", "mm", "target spacing (0 when points is set)"}, o.spacing_mm, Range{0.01, options::kInf, false, false, true});
  v.integer({"points", "", "number of points (the paper: 146; 0 when spacing_mm is set)"}, o.points, Range{3, 100000, false, false, true});
  v.choice({"start", "", "the first point: heel, toe, medial or lateral (where the rim crosses mid-length on the arch side or the other)"}, o.start, kStartRules);
  v.number({"normal_radius_mm", "mm", "the normals' neighbourhood", "extract_rim.normal_radius_mm"}, o.normal_radius_mm, Range{0, 50});
}

/// Equal arc-length points running counter-clockwise seen from the tool (+z of the sole), from
/// the start point: heel = the rim point of smallest sole x, toe = largest x, medial / lateral =
/// where the rim crosses the middle of the sole's length on the side of the arch (the side whose
/// rim comes closer to the sole's centre line there) / the other side. Each point is cast again
/// onto the mesh, so it lies on the surface with that surface's (averaged) normal.
RimPath resample(const Rim& rim, const RayCaster& caster, const SoleFrame& frame,
                 const ResampleOptions& options);

/// surface: the tool axis on the surface normal; paper: the seed paper's three-point method.
enum class FramesMethod { surface, paper };
inline constexpr options::Choices<FramesMethod, 2> kFramesMethods{
    {{FramesMethod::surface, "surface"}, {FramesMethod::paper, "paper"}}};
constexpr std::string_view to_string(FramesMethod m) noexcept { return options::name_of(kFramesMethods, m); }

/// The tool's spin about its axis: x along the path (tangent), toward the sole's +x (fixed), or
/// left free for ik to choose per point (optimal, ToolPath::spin_free).
enum class SpinRule { tangent, fixed, optimal };
inline constexpr options::Choices<SpinRule, 3> kSpinRules{
    {{SpinRule::tangent, "tangent"}, {SpinRule::fixed, "fixed"}, {SpinRule::optimal, "optimal"}}};
constexpr std::string_view to_string(SpinRule r) noexcept { return options::name_of(kSpinRules, r); }

struct FramesOptions {
  FramesMethod method = FramesMethod::surface;
  SpinRule spin = SpinRule::optimal;
  double lead_deg = 0;             ///< tilt forward along the travel
  double tilt_deg = 0;             ///< tilt toward the left of the travel seen from above
  double standoff_mm = 0;          ///< TCP this far out along the normal (config: tool.standoff_mm)
  double smooth_mm = 0;            ///< surface: tool axis = normals averaged along the path (Gaussian sigma, mm); 0 = none
  /// surface: where the gun's body (below) would meet the sole, lean the tool axis away by the
  /// smallest angle that clears it, blended in and out along the path with Gaussian weights of
  /// this standard deviation (mm of arc length) so the wrist can follow; 0 = off. Needs the
  /// sole's ray caster (make_frames' `sole`).
  double clear_body_mm = 0;
  /// The gun body's first cylinder, on the tool axis from nozzle_length_mm behind the TCP to
  /// nozzle_length_mm + body_length_mm (config: tool.body_radius_mm, tool.body_length_mm,
  /// tool.nozzle_length_mm); radius 0 = no body. Round about the tool axis, so its clearance
  /// does not depend on the spin ik chooses; the tool's further cylinders (tool.extra_cylinders,
  /// not round about the axis) are left to export's safety check (docs/tools.md).
  double body_radius_mm = 15;
  double body_length_mm = 150;
  double nozzle_length_mm = 10;
  /// surface: the tool axis may lean up to this far from its nominal direction (the normal as
  /// computed above, with lead and tilt); frames proposes axes in that cone (ToolPath::candidates)
  /// and ik chooses among them. 0 = the nominal axis only.
  double tolerance_deg = 15;
  void validate() const;
};

template <typename Self, typename Visitor>
  requires std::same_as<std::remove_const_t<Self>, FramesOptions>
void visit_fields(Self& o, Visitor& v) {
  using options::Range;
  v.choice({"method", "", "surface (tool axis on the surface normal) or paper (the seed paper's three-point method)"}, o.method, kFramesMethods);
  v.choice({"spin", "", "optimal (left free, chosen per point by ik), tangent (x along the path) or fixed (x toward the sole's +x)"}, o.spin, kSpinRules);
  v.number({"lead_deg", "deg", "forward lean along the travel (surface only)"}, o.lead_deg, Range{-60, 60, true, true});
  v.number({"tilt_deg", "deg", "lean to the left of the travel (surface only)"}, o.tilt_deg, Range{-60, 60, true, true});
  v.number({"standoff_mm", "mm", "TCP out along the normal", "tool.standoff_mm"}, o.standoff_mm, options::kNonNegative);
  v.number({"smooth_mm", "mm", "surface: tool axis = the normals averaged along the path, Gaussian sigma in arc length; 0 = the normal itself"}, o.smooth_mm, Range{0, 1000});
  v.number({"clear_body_mm", "mm", "surface: lean the axis away where the gun's body (tool.body_*) would meet the sole, blended along the path with this Gaussian sigma; 0 = off"}, o.clear_body_mm, Range{0, 1000});
  v.number({"body_radius_mm", "mm", "the gun's body", "tool.body_radius_mm"}, o.body_radius_mm, options::kNonNegative);
  v.number({"body_length_mm", "mm", "the gun's body", "tool.body_length_mm"}, o.body_length_mm, options::kNonNegative);
  v.number({"nozzle_length_mm", "mm", "the nozzle in front of the body", "tool.nozzle_length_mm"}, o.nozzle_length_mm, options::kNonNegative);
  v.number({"tolerance_deg", "deg", "surface: the tool axis may lean this far from its nominal direction where the arm or the gun's body needs it (ik chooses); 0 = the nominal axis only"}, o.tolerance_deg, Range{0, 45});
}

/// Tool poses in the part (= sole) frame. surface: tool z = -normal (averaged along the path over
/// smooth_mm when set), x along the tangent projected
/// onto the tangent plane (spin "tangent") or the sole's +x projected (spin "fixed"), y = z x x.
/// paper: the seed paper's three-point method with its errata fixed (PAPER.md), tangent on y.
/// surface with clear_body_mm: the axis leans away from the sole where the gun's body would
/// meet it (docs/stages/frames.md). `sole`: the ray caster of the mesh the path lies on (mesh frame), needed only for
/// clear_body_mm > 0 (std::invalid_argument without it).
ToolPath make_frames(const RimPath& path, const SoleFrame& frame, const FramesOptions& options,
                     const RayCaster* sole = nullptr);

}  // namespace solepath::geometry
