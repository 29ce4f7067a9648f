// The `import` stage: a mesh or scan file to a checked, welded TriMesh in mm, plus the ray caster
// built once for the stages after it. docs/stages/import.md documents every option.
#pragma once

#include "solepath/geometry/ray_caster.hpp"
#include "solepath/geometry/types.hpp"
#include "solepath/options/fields.hpp"

#include <concepts>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace solepath::io {

/// The length unit of the file's numbers; automatic: the unit that makes it sole-sized.
enum class Units { automatic, mm, cm, m, in };
inline constexpr options::Choices<Units, 5> kUnitNames{{{Units::automatic, "auto"},
                                                        {Units::mm, "mm"},
                                                        {Units::cm, "cm"},
                                                        {Units::m, "m"},
                                                        {Units::in, "in"}}};
constexpr std::string_view to_string(Units u) noexcept { return options::name_of(kUnitNames, u); }

/// Which reader opens a mesh file: ours for STL and PLY and assimp for the rest (automatic),
/// ours only (native), or assimp for every format (assimp).
enum class Reader { automatic, native, assimp };
inline constexpr options::Choices<Reader, 3> kReaderNames{
    {{Reader::automatic, "auto"}, {Reader::native, "native"}, {Reader::assimp, "assimp"}}};

/// The surface a scan's points become: Poisson (closed, floor-sealed) or greedy projection.
enum class ScanSurface { poisson, greedy };
inline constexpr options::Choices<ScanSurface, 2> kScanSurfaces{
    {{ScanSurface::poisson, "poisson"}, {ScanSurface::greedy, "greedy"}}};

struct ImportOptions {
  Units units = Units::automatic;
  Reader reader = Reader::automatic;

  // Scans (PCD, PLY without faces, XYZ/CSV text), through PCL in libsolepath_scan.
  int scan_outlier_k = 16;           ///< neighbours of the statistical outlier filter
  double scan_outlier_std = 2.5;     ///< outlier beyond mean + this many standard deviations
  double scan_voxel_mm = 1.0;        ///< voxel grid leaf (one averaged point per voxel), mm
  bool scan_remove_floor = true;     ///< remove the plane the sole lies on
  double scan_floor_distance_mm = 1.0;  ///< points this close to the floor plane are floor, mm
  double scan_cluster_mm = 3.0;      ///< gap that separates the sole from other objects, mm
  double scan_smooth_mm = 3.0;       ///< moving least squares radius (0 = none), mm
  ScanSurface scan_surface = ScanSurface::poisson;
  double scan_max_edge_mm = 4.0;     ///< greedy: longest triangle edge (search radius), mm
  int scan_poisson_depth = 8;        ///< poisson: octree depth (8: cells of 1/256 of the extent)

  void validate() const;  ///< throws std::invalid_argument naming the field and its value
};

template <typename Self, typename Visitor>
  requires std::same_as<std::remove_const_t<Self>, ImportOptions>
void visit_fields(Self& o, Visitor& v) {
  using options::Range;
  v.choice({"units", "", "the file's length unit: auto (the one that makes a 100-400 mm sole), mm, cm, m or in"}, o.units, kUnitNames);
  v.choice({"reader", "", "auto (native for STL and PLY, assimp for the rest), native (STL and PLY only) or assimp"}, o.reader, kReaderNames);
  v.integer({"scan_outlier_k", "", "neighbours of the statistical outlier filter (0 = no filter)"}, o.scan_outlier_k, Range{0, 1000});
  v.number({"scan_outlier_std", "", "standard deviations beyond the mean neighbour distance that make an outlier"}, o.scan_outlier_std, options::kPositive);
  v.number({"scan_voxel_mm", "mm", "voxel grid leaf (one averaged point per voxel)"}, o.scan_voxel_mm, options::kPositive);
  v.flag({"scan_remove_floor", "", "look for the plane the sole lies on and remove it"}, o.scan_remove_floor);
  v.number({"scan_floor_distance_mm", "mm", "points this close to the floor plane are floor"}, o.scan_floor_distance_mm, options::kPositive);
  v.number({"scan_cluster_mm", "mm", "gap that separates the sole from other objects"}, o.scan_cluster_mm, options::kPositive);
  v.number({"scan_smooth_mm", "mm", "moving least squares radius (0 = no smoothing, normals only)"}, o.scan_smooth_mm, options::kNonNegative);
  v.choice({"scan_surface", "", "poisson (closed, floor-sealed) or greedy (projection triangulation)"}, o.scan_surface, kScanSurfaces);
  v.number({"scan_max_edge_mm", "mm", "greedy: search radius = longest triangle edge; must exceed the voxel"}, o.scan_max_edge_mm, options::kPositive);
  v.integer({"scan_poisson_depth", "", "Poisson octree depth (8: cells of 1/256 of the extent, about 1.2 mm for a sole)"}, o.scan_poisson_depth, Range{4, 12});
}

/// What the mesh checks found and did (counts; the warnings say the same in words).
struct MeshChecks {
  int degenerate_faces = 0;     ///< dropped: repeated corners or zero area
  int duplicate_faces = 0;      ///< dropped: same three vertices as an earlier face
  int parts = 1;                ///< connected parts in the file
  int dropped_parts = 0;        ///< smaller parts dropped (the largest by area is kept)
  int flipped_faces = 0;        ///< turned for a consistent, outward orientation
  int holes = 0;                ///< loops of open edges
  int open_edges = 0;           ///< edges with one face
  int non_manifold_edges = 0;   ///< edges with three faces or more
};

/// Scans: what each cleaning step removed and what the data say about themselves (report.json
/// `input.scan`; docs/stages/import.md).
struct ScanStats {
  long long points_read = 0, unusable = 0, outliers = 0, voxel_points = 0, floor = 0,
            strays = 0, other_clusters = 0, kept = 0;
  double noise_mm = 0;    ///< estimated sigma of the points off the surface
  double spacing_mm = 0;  ///< median nearest-neighbour distance of the cleaned cloud
  double voxel_mm = 0, smooth_mm = 0, cluster_mm = 0;  ///< the radii used
};

/// A step's point cloud for the dumps (mm, mesh frame); normals empty or one per point.
struct ScanCloud {
  std::string name;
  std::vector<Eigen::Vector3d> points, normals;
};

struct ImportedMesh {
  std::shared_ptr<const geometry::TriMesh> mesh;        ///< mesh frame, mm
  std::shared_ptr<const geometry::RayCaster> caster;    ///< over `mesh`
  std::string path;           ///< as given
  std::string format;         ///< lower-case file extension, e.g. "stl"
  std::string kind = "mesh";  ///< "mesh" or "scan"
  std::string reader;         ///< "native", "assimp" or "pcl"
  std::string units;          ///< the unit applied
  std::string units_reason;   ///< why (units: auto), or "set in the job"
  double scale_to_mm = 1;
  std::string sha256;         ///< of the file's bytes
  int faces_in_file = 0;      ///< faces as the file has them (scans: points read)
  int scan_points_kept = 0;   ///< scans: points of the sole that went into the surface
  ScanStats scan;             ///< scans only
  std::vector<ScanCloud> scan_clouds;  ///< scans: "object" and "cleaned", for the dumps only
  int removed_triangles = 0;  ///< degenerate and duplicate faces dropped
  MeshChecks checks;
  std::vector<std::string> warnings;
};

/// Reads a mesh (every format assimp reads; STL and PLY natively) or a scan (PCD, PLY point set,
/// XYZ, CSV), merges all meshes with their node transforms, welds vertices by position, runs the
/// mesh checks and scales to mm. Throws FileError when the file is missing, unreadable or not a
/// usable sole (see docs/stages/import.md for the list), or when no unit explains its size.
ImportedMesh import_mesh(const std::string& path, const ImportOptions& options);

}  // namespace solepath::io
