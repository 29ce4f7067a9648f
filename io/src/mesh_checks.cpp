// The mesh checks, run on every imported mesh whichever reader made it: errors for what no later
// stage can use, repairs (with counts) for what can be fixed without guessing, and warnings for
// what later stages must cope with. check_mesh runs the steps below in order; each step that
// drops faces says so, because the faces around each vertex must then be built again.
#include "readers.hpp"
#include "solepath/io/error.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <sstream>

namespace solepath::io::detail {

namespace {

using geometry::TriMesh;

/// Union-find over [0, n) with path halving.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::int32_t find(std::int32_t i) {
    while (parent_[i] != i) {
      parent_[i] = parent_[parent_[i]];
      i = parent_[i];
    }
    return i;
  }
  void unite(std::int32_t a, std::int32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<std::int32_t> parent_;
};

/// Faces around each vertex (compressed rows: faces of vertex v are
/// faces[offsets[v] .. offsets[v + 1])).
struct VertexFaces {
  std::vector<std::int32_t> offsets, faces;
  explicit VertexFaces(const TriMesh& mesh) : offsets(mesh.vertices.size() + 1, 0) {
    for (const auto& t : mesh.triangles) {
      for (int k = 0; k < 3; ++k) ++offsets[t[k] + 1];
    }
    std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
    faces.resize(offsets.back());
    std::vector<std::int32_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
      for (int k = 0; k < 3; ++k) faces[fill[mesh.triangles[f][k]]++] = static_cast<std::int32_t>(f);
    }
  }
};

int corner_of(const Eigen::Vector3i& t, int v) {
  return t[0] == v ? 0 : t[1] == v ? 1 : t[2] == v ? 2 : -1;
}

double triangle_area(const TriMesh& mesh, const Eigen::Vector3i& t) {
  const Eigen::Vector3d& a = mesh.vertices[t[0]];
  return 0.5 * (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).norm();
}

/// Drops the faces whose flag is set, keeping the order of the others.
void drop_faces(TriMesh& mesh, const std::vector<char>& drop) {
  std::size_t out = 0;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    if (!drop[f]) mesh.triangles[out++] = mesh.triangles[f];
  }
  mesh.triangles.resize(out);
}

std::string percent(double fraction) {
  std::ostringstream s;
  s.precision(fraction > 0.999 && fraction < 1 ? 4 : 3);
  s << 100 * fraction << "%";
  return s.str();
}


void require_finite_vertices_and_valid_indices(const TriMesh& mesh, const std::string& path) {
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (!mesh.vertices[v].allFinite()) {
      throw FileError(path + ": vertex " + std::to_string(v) +
                      " has a coordinate that is not a finite number");
    }
  }
  const auto vertex_count = static_cast<std::int64_t>(mesh.vertices.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles[f][k];
      if (v < 0 || v >= vertex_count) {
        throw FileError(path + ": face " + std::to_string(f) + " refers to vertex " +
                        std::to_string(v) + " (the mesh has " + std::to_string(vertex_count) + ")");
      }
    }
  }
}

/// Drops faces with repeated corners, or an area that is zero up to rounding (the sine of the
/// largest angle's supplement below 1e-10). Returns how many.
std::size_t drop_degenerate_faces(TriMesh& mesh) {
  std::vector<char> drop(mesh.triangles.size(), 0);
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Eigen::Vector3i& t = mesh.triangles[f];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      drop[f] = 1;
      continue;
    }
    const Eigen::Vector3d e1 = mesh.vertices[t[1]] - mesh.vertices[t[0]];
    const Eigen::Vector3d e2 = mesh.vertices[t[2]] - mesh.vertices[t[0]];
    const Eigen::Vector3d e3 = mesh.vertices[t[2]] - mesh.vertices[t[1]];
    const double longest2 = std::max({e1.squaredNorm(), e2.squaredNorm(), e3.squaredNorm()});
    if (e1.cross(e2).norm() <= 1e-10 * longest2) drop[f] = 1;
  }
  const auto dropped = static_cast<std::size_t>(std::count(drop.begin(), drop.end(), 1));
  drop_faces(mesh, drop);
  return dropped;
}

/// Drops faces with the same three vertices (either winding) as an earlier face. Returns how
/// many; `around` describes the mesh as it was and is stale when this is not 0.
std::size_t drop_duplicate_faces(TriMesh& mesh, const VertexFaces& around) {
  std::vector<char> drop(mesh.triangles.size(), 0);
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    Eigen::Vector3i key = mesh.triangles[f];
    std::sort(key.data(), key.data() + 3);
    for (std::int32_t i = around.offsets[key[0]]; i < around.offsets[key[0] + 1]; ++i) {
      const auto g = static_cast<std::size_t>(around.faces[i]);
      if (g >= f) break;  // rows are in face order
      if (drop[g]) continue;
      Eigen::Vector3i other = mesh.triangles[g];
      std::sort(other.data(), other.data() + 3);
      if (other == key) {
        drop[f] = 1;
        break;
      }
    }
  }
  const auto dropped = static_cast<std::size_t>(std::count(drop.begin(), drop.end(), 1));
  if (dropped > 0) drop_faces(mesh, drop);
  return dropped;
}

/// Parts are faces connected through shared vertices: keeps the largest by area, or throws
/// when the second largest has at least half its area (a pair of soles). Fills the report's
/// parts, dropped_parts and kept_area_fraction; returns whether faces were dropped.
bool keep_largest_part(TriMesh& mesh, const std::string& path, CheckReport& report) {
  DisjointSets sets(mesh.vertices.size());
  for (const auto& t : mesh.triangles) {
    sets.unite(t[0], t[1]);
    sets.unite(t[1], t[2]);
  }
  std::vector<double> area_of_root(mesh.vertices.size(), 0.0);
  std::vector<std::int32_t> root_of_face(mesh.triangles.size());
  double total_area = 0;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    root_of_face[f] = sets.find(mesh.triangles[f][0]);
    const double a = triangle_area(mesh, mesh.triangles[f]);
    area_of_root[root_of_face[f]] += a;
    total_area += a;
  }
  std::vector<std::pair<double, std::int32_t>> parts;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const auto root = static_cast<std::int32_t>(v);
    if (sets.find(root) == root && area_of_root[v] > 0) parts.emplace_back(area_of_root[v], root);
  }
  std::sort(parts.begin(), parts.end(), std::greater<>());
  report.parts = parts.size();
  if (parts.size() <= 1) return false;
  const double largest = parts[0].first;
  std::size_t similar = 1;
  while (similar < parts.size() && parts[similar].first >= 0.5 * largest) ++similar;
  if (similar > 1) {
    std::ostringstream message;
    message << path << ": " << similar << " parts of similar size - a pair of soles? split "
            << "the file (the second largest has " << percent(parts[1].first / largest)
            << " of the largest's area)";
    throw FileError(message.str());
  }
  std::vector<char> drop(mesh.triangles.size(), 0);
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) drop[f] = root_of_face[f] != parts[0].second;
  drop_faces(mesh, drop);
  report.dropped_parts = parts.size() - 1;
  report.kept_area_fraction = largest / total_area;
  return true;
}

/// Each face's neighbours across its three edges, where the edge is manifold.
struct EdgeNeighbours {
  std::vector<std::int32_t> neighbour;  ///< [3 f + k]: across edge (k, k+1), or -1
  std::vector<char> same_direction;     ///< [3 f + k]: the neighbour runs the edge the same way
};

/// The neighbours across every edge; counts open edges, the holes they form, and non-manifold
/// edges into the report.
EdgeNeighbours find_edge_neighbours(const TriMesh& mesh, const VertexFaces& around,
                                    CheckReport& report) {
  const std::size_t face_count = mesh.triangles.size();
  EdgeNeighbours edges{std::vector<std::int32_t>(3 * face_count, -1),
                       std::vector<char>(3 * face_count, 0)};
  std::vector<std::pair<std::int32_t, std::int32_t>> open_edges;
  std::vector<std::int32_t> sharing;
  for (std::size_t f = 0; f < face_count; ++f) {
    const Eigen::Vector3i& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      sharing.clear();
      for (std::int32_t i = around.offsets[a]; i < around.offsets[a + 1]; ++i) {
        const std::int32_t g = around.faces[i];
        if (g != static_cast<std::int32_t>(f) && corner_of(mesh.triangles[g], b) >= 0) {
          sharing.push_back(g);
        }
      }
      if (sharing.empty()) {
        ++report.boundary_edges;
        open_edges.emplace_back(a, b);
      } else if (sharing.size() == 1) {
        const Eigen::Vector3i& g = mesh.triangles[sharing[0]];
        edges.neighbour[3 * f + k] = sharing[0];
        // Consistent winding: the neighbour runs the shared edge as b -> a.
        edges.same_direction[3 * f + k] = g[(corner_of(g, a) + 1) % 3] == b;
      } else if (std::all_of(sharing.begin(), sharing.end(),
                             [&](std::int32_t g) { return g > static_cast<std::int32_t>(f); })) {
        ++report.non_manifold_edges;  // counted once, from the edge's first face
      }
    }
  }
  if (!open_edges.empty()) {
    DisjointSets loops(mesh.vertices.size());
    for (const auto& [a, b] : open_edges) loops.unite(a, b);
    std::vector<std::int32_t> roots;
    for (const auto& [a, b] : open_edges) roots.push_back(loops.find(a));
    std::sort(roots.begin(), roots.end());
    report.holes = static_cast<std::size_t>(std::unique(roots.begin(), roots.end()) - roots.begin());
  }
  return edges;
}

/// Makes neighbours agree (breadth first over manifold edges), then turns each connected patch
/// so it encloses a positive volume (outward normals, as TriMesh promises). Returns how many
/// faces were turned.
std::size_t orient_outward(TriMesh& mesh, const EdgeNeighbours& edges) {
  const std::size_t face_count = mesh.triangles.size();
  std::size_t turned = 0;
  std::vector<char> flip(face_count, 0), seen(face_count, 0);
  std::vector<std::int32_t> patch;
  for (std::size_t seed = 0; seed < face_count; ++seed) {
    if (seen[seed]) continue;
    patch.clear();
    patch.push_back(static_cast<std::int32_t>(seed));
    seen[seed] = 1;
    for (std::size_t head = 0; head < patch.size(); ++head) {
      const std::int32_t f = patch[head];
      for (int k = 0; k < 3; ++k) {
        const std::int32_t g = edges.neighbour[3 * f + k];
        if (g < 0 || seen[g]) continue;
        seen[g] = 1;
        flip[g] = flip[f] ^ edges.same_direction[3 * f + k];
        patch.push_back(g);
      }
    }
    // Signed volume about the patch's centre, so an open patch gives the same answer wherever
    // it lies.
    Eigen::AlignedBox3d box;
    for (std::int32_t f : patch) box.extend(mesh.vertices[mesh.triangles[f][0]]);
    const Eigen::Vector3d c = box.center();
    double volume = 0, area = 0;
    std::size_t flipped = 0;
    for (std::int32_t f : patch) {
      const Eigen::Vector3i& t = mesh.triangles[f];
      const double v = (mesh.vertices[t[0]] - c)
                           .dot((mesh.vertices[t[1]] - c).cross(mesh.vertices[t[2]] - c)) / 6;
      volume += flip[f] ? -v : v;
      area += triangle_area(mesh, t);
      flipped += flip[f];
    }
    // A (nearly) flat patch encloses nothing: keep the winding most of its faces had.
    const bool flat = std::abs(volume) <= 1e-9 * std::pow(area, 1.5);
    const bool turn_all = flat ? 2 * flipped > patch.size() : volume < 0;
    for (std::int32_t f : patch) {
      const bool turn = (flip[f] != 0) != turn_all;
      if (turn) {
        std::swap(mesh.triangles[f][1], mesh.triangles[f][2]);
        ++turned;
      }
    }
  }
  return turned;
}

/// Renumbers vertices in order of first use; unused ones go.
void renumber_vertices_by_first_use(TriMesh& mesh) {
  std::vector<std::int32_t> new_index(mesh.vertices.size(), -1);
  std::int32_t used = 0;
  bool in_order = true;  // the welders number vertices by first use: usually nothing moves
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      std::int32_t& n = new_index[t[k]];
      if (n < 0) n = used++;
      in_order = in_order && n == t[k];
    }
  }
  if (in_order && static_cast<std::size_t>(used) == mesh.vertices.size()) return;
  std::vector<Eigen::Vector3d> vertices(static_cast<std::size_t>(used));
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (new_index[v] >= 0) vertices[static_cast<std::size_t>(new_index[v])] = mesh.vertices[v];
  }
  for (auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) t[k] = new_index[t[k]];
  }
  mesh.vertices = std::move(vertices);
}

/// What the user should know, from the counts.
std::vector<std::string> check_warnings(const CheckReport& report, std::size_t face_count) {
  std::vector<std::string> w;
  if (report.degenerate > 0) {
    w.push_back(std::to_string(report.degenerate) +
                " degenerate faces dropped (repeated corners or zero area)");
  }
  if (report.duplicates > 0) {
    w.push_back(std::to_string(report.duplicates) + " duplicate faces dropped");
  }
  if (report.dropped_parts > 0) {
    w.push_back(std::to_string(report.parts) + " separate parts: kept the largest (" +
                percent(report.kept_area_fraction) + " of the area), dropped " +
                std::to_string(report.dropped_parts) + " smaller");
  }
  if (report.flipped == face_count) {
    w.push_back("the faces were wound inward: all " + std::to_string(report.flipped) + " turned");
  } else if (report.flipped > 0) {
    w.push_back(std::to_string(report.flipped) +
                " faces turned for a consistent, outward orientation");
  }
  if (report.holes > 0) {
    w.push_back(std::to_string(report.holes) + " holes (" + std::to_string(report.boundary_edges) +
                " open edges): the surface is not closed");
  }
  if (report.non_manifold_edges > 0) {
    w.push_back(std::to_string(report.non_manifold_edges) +
                " non-manifold edges (shared by three faces or more)");
  }
  return w;
}

}  // namespace

CheckReport check_mesh(TriMesh& mesh, const std::string& path) {
  CheckReport report;
  const std::size_t faces_read = mesh.triangles.size();
  if (faces_read == 0) throw FileError(path + ": no triangles in the file");
  require_finite_vertices_and_valid_indices(mesh, path);
  report.degenerate = drop_degenerate_faces(mesh);
  if (mesh.triangles.empty()) {
    throw FileError(path + ": no usable triangles (all " + std::to_string(faces_read) +
                    " faces are degenerate)");
  }
  // Faces around each vertex, built once and again only when a step drops faces (a large mesh
  // usually drops none, and building it costs two passes and 14 bytes a face).
  std::optional<VertexFaces> around(std::in_place, mesh);
  report.duplicates = drop_duplicate_faces(mesh, *around);
  if (report.duplicates > 0) around.reset();
  if (keep_largest_part(mesh, path, report)) around.reset();
  if (!around) around.emplace(mesh);
  const EdgeNeighbours edges = find_edge_neighbours(mesh, *around, report);
  report.flipped = orient_outward(mesh, edges);
  renumber_vertices_by_first_use(mesh);
  report.warnings = check_warnings(report, mesh.triangles.size());
  return report;
}

}  // namespace solepath::io::detail
