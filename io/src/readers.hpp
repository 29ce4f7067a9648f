// Private to io: the native mesh readers (binary/ASCII STL, binary/ASCII PLY), the vertex welder
// they share with the assimp path, and the mesh checks every imported mesh goes through.
// Coordinates are in the file's units (no scaling here); errors throw FileError naming the file.
#pragma once

#include "solepath/geometry/types.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace solepath::io::detail {

/// A file's bytes, memory-mapped read-only (an empty file maps to an empty view). Throws
/// FileError for a missing path, a folder, or a file that cannot be opened.
class MappedFile {
 public:
  explicit MappedFile(const std::string& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  std::string_view bytes() const noexcept { return {data_, size_}; }

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
};

/// Gives every distinct position one index, in order of first appearance. Positions compare
/// exactly (bit for bit, except that -0 equals +0); an open-addressing table of indices into the
/// vertex list keeps it about 4 bytes per slot on top of the vertices themselves.
class Welder {
 public:
  /// `expected` sizes the table for that many distinct positions (it grows when exceeded).
  explicit Welder(std::size_t expected);
  int add(const Eigen::Vector3d& position);
  /// Hints for a position add() will see soon (a cache miss per lookup is most of the cost on
  /// large files): prefetch_slot() fetches its slot, prefetch_vertex() - called later, once the
  /// slot is in cache - the vertex the slot points at. Neither changes anything.
  void prefetch_slot(const Eigen::Vector3d& position) const noexcept;
  void prefetch_vertex(const Eigen::Vector3d& position) const noexcept;
  std::size_t size() const noexcept { return vertices_.size(); }
  std::vector<Eigen::Vector3d> take_vertices() { return std::move(vertices_); }

 private:
  std::vector<Eigen::Vector3d> vertices_;
  std::vector<std::int32_t> slots_;  ///< -1 empty, else an index into vertices_
  std::size_t mask_ = 0;
  void rehash(std::size_t slot_count);
};

/// What a reader hands on: welded vertices and triangles whose corners may still coincide.
struct RawMesh {
  geometry::TriMesh mesh;
  std::size_t faces_in_file = 0;        ///< faces (or facets) as the file counts them
  std::vector<Eigen::Vector3d> points;  ///< PLY point set (no face element): the points
  std::vector<std::string> warnings;
};

/// Binary or ASCII STL (ASCII when the file starts with "solid" and its size does not match the
/// binary layout exactly). Never reserves more than the file's size allows.
RawMesh read_stl(std::string_view bytes, const std::string& path);

/// PLY 1.0, ascii / binary_little_endian / binary_big_endian; the vertex element's x, y, z (any
/// numeric type) and the face element's first list property (vertex_indices or vertex_index);
/// polygons are split into fans. A PLY with vertices but no face element is a point set:
/// `points` is filled and `mesh` left empty.
RawMesh read_ply(std::string_view bytes, const std::string& path);

/// Counts from the mesh checks (check_mesh), for the report and the warnings.
struct CheckReport {
  std::size_t degenerate = 0;       ///< repeated corners or zero area: dropped
  std::size_t duplicates = 0;       ///< same three vertices as an earlier face: dropped
  std::size_t parts = 0;            ///< connected parts (by shared vertices) before dropping
  std::size_t dropped_parts = 0;    ///< smaller parts dropped
  double kept_area_fraction = 1;    ///< area of the kept part over all parts
  std::size_t flipped = 0;          ///< faces turned for a consistent, outward orientation
  std::size_t boundary_edges = 0;   ///< edges of one face (holes)
  std::size_t holes = 0;            ///< loops of boundary edges
  std::size_t non_manifold_edges = 0;  ///< edges of three faces or more
  std::vector<std::string> warnings;
};

/// The checks, in place: drops degenerate and duplicate faces, keeps the largest part (throws
/// FileError when no face is left, or when the second part has at least half the largest's area:
/// "a pair of soles?"), orients faces consistently and outward (positive enclosed volume),
/// counts holes and non-manifold edges, and renumbers vertices in order of first use, dropping
/// unused ones. Throws FileError when a vertex is not finite or an index is out of range.
CheckReport check_mesh(geometry::TriMesh& mesh, const std::string& path);

}  // namespace solepath::io::detail
