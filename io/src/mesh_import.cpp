// The `import` stage: choose a reader by the file's extension (native STL/PLY, assimp for the
// rest, libsolepath_scan for point clouds), run the mesh checks, decide the units, scale to mm.
#include "../scan/solepath_scan.h"
#include "readers.hpp"
#include "glb_check.hpp"
#include "off_check.hpp"
#include "zip_check.hpp"
#include "solepath/io/error.hpp"
#include "solepath/io/mesh_import.hpp"
#include "solepath/io/sha256.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <future>
#include <mutex>
#include <sstream>

namespace solepath::io {

namespace {

struct Unit {
  const char* name;
  double to_mm;
};
// Metric first: a size that two units explain (e.g. 15 = 150 mm in cm or 381 mm in inches) is
// taken as metric, with a warning.
constexpr Unit kUnits[] = {{"mm", 1.0}, {"cm", 10.0}, {"m", 1000.0}, {"in", 25.4}};
constexpr double kSoleMinMm = 100, kSoleMaxMm = 400;  // a sole is 100-400 mm long

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

bool is_scan_format(const std::string& format) {
  return format == "pcd" || format == "xyz" || format == "csv";
}

/// Files users drop by mistake, named by their magic numbers, for a clearer message than a parse
/// error. 3MF is a ZIP container, so ZIP is only wrong elsewhere.
void refuse_known_non_meshes(std::string_view bytes, const std::string& format,
                             const std::string& path) {
  static const std::pair<std::string_view, const char*> magic[] = {
      {"\x89PNG\r\n\x1a\n", "a PNG image"}, {"\xFF\xD8\xFF", "a JPEG image"},
      {"GIF87a", "a GIF image"},            {"GIF89a", "a GIF image"},
      {"%PDF", "a PDF document"},           {"\x7F" "ELF", "a program (ELF)"},
      {"\x1F\x8B", "gzip-compressed data"}};
  for (const auto& [prefix, what] : magic) {
    if (bytes.substr(0, prefix.size()) == prefix) {
      throw FileError(path + ": is " + std::string(what) + ", not a mesh");
    }
  }
  if (format != "3mf" && bytes.substr(0, 4) == std::string_view("PK\x03\x04", 4)) {
    throw FileError(path + ": is a ZIP archive, not a ." + format + " mesh");
  }
}

// ---- assimp -------------------------------------------------------------------------------

detail::RawMesh read_with_assimp(const std::string& path) {
  Assimp::Importer importer;
  // Positions are all we use; dropping the rest saves time and memory on large files.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                  aiComponent_COLORS | aiComponent_TEXCOORDS |
                                  aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                  aiComponent_TEXTURES | aiComponent_LIGHTS |
                                  aiComponent_CAMERAS | aiComponent_MATERIALS);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  auto refuse = [&] {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "not a mesh format assimp reads";
    std::replace(why.begin(), why.end(), '\n', ' ');
    throw FileError(path + ": cannot read as a mesh (" + why + ")");
  };
  // From the path, not from memory, so formats with side files (glTF .bin buffers) work. In two
  // passes (assimp runs the steps in its own order either way: PreTransformVertices before
  // Triangulate before SortByPType): assimp 5.2's Triangulate aborts the process (ai_assert
  // numOut != mNumFaces) on a face of 0 indices, which its PLY loader makes of a 0-length list
  // (fuzz_import, docs/safety.md "Fuzzing"). In between, faces of fewer than 3 indices - points
  // and lines, which SortByPType would drop anyway - are dropped and the mesh types recomputed.
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_RemoveComponent | aiProcess_PreTransformVertices);
  if (!scene || !scene->mRootNode) refuse();
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    aiMesh* am = scene->mMeshes[m];
    unsigned kept = 0, types = 0;
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      aiFace& face = am->mFaces[f];
      if (face.mNumIndices < 3) continue;
      types |= face.mNumIndices == 3 ? aiPrimitiveType_TRIANGLE : aiPrimitiveType_POLYGON;
      // Swapped, not copied: the dropped faces' indices stay in the array, which delete[] frees.
      std::swap(am->mFaces[kept].mNumIndices, face.mNumIndices);
      std::swap(am->mFaces[kept].mIndices, face.mIndices);
      ++kept;
    }
    am->mNumFaces = kept;
    am->mPrimitiveTypes = kept > 0 ? types : aiPrimitiveType_POINT;  // SortByPType removes it
  }
  scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode) refuse();
  // Merge every mesh (node transforms already applied) and weld vertices by exact position.
  detail::RawMesh raw;
  std::size_t face_count = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) face_count += scene->mMeshes[m]->mNumFaces;
  raw.faces_in_file = face_count;
  detail::Welder welder(face_count / 2 + 16);
  raw.mesh.triangles.reserve(face_count);
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    std::vector<int> local(am->mNumVertices);
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D& p = am->mVertices[v];
      const Eigen::Vector3d position(p.x, p.y, p.z);
      if (!position.allFinite()) {
        throw FileError(path + ": vertex " + std::to_string(v) +
                        " has a coordinate that is not a finite number");
      }
      local[v] = welder.add(position);
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;
      Eigen::Vector3i tri;
      for (int k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= am->mNumVertices) {
          throw FileError(path + ": face " + std::to_string(f) + " refers to vertex " +
                          std::to_string(face.mIndices[k]) + " (the mesh has " +
                          std::to_string(am->mNumVertices) + ")");
        }
        tri[k] = local[face.mIndices[k]];
      }
      raw.mesh.triangles.push_back(tri);
    }
  }
  raw.mesh.vertices = welder.take_vertices();
  return raw;
}

// ---- scans through libsolepath_scan ---------------------------------------------------------

/// Next to the executable first (an installed or copied tree), then where the build put it.
std::string find_scan_library() {
  std::vector<std::filesystem::path> candidates;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back(exe.parent_path() / "libsolepath_scan.so");
#ifdef SOLEPATH_SCAN_LIBRARY
  candidates.emplace_back(SOLEPATH_SCAN_LIBRARY);
#endif
  for (const auto& c : candidates) {
    if (std::filesystem::exists(c, ec)) return c.string();
  }
  std::string looked;
  for (const auto& c : candidates) looked += (looked.empty() ? "" : ", ") + c.string();
  throw std::runtime_error("scan support (libsolepath_scan.so) is not installed; looked in " +
                           looked);
}

struct ScanSink {
  geometry::TriMesh mesh;
  std::vector<std::string> warnings;
  std::vector<ScanCloud> clouds;
};

void scan_cloud(void* context, const char* name, const double* xyz, const double* normals,
                std::size_t count) {
  ScanCloud cloud;
  cloud.name = name;
  cloud.points.resize(count);
  for (std::size_t i = 0; i < count; ++i) cloud.points[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  if (normals) {
    cloud.normals.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      cloud.normals[i] = {normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]};
    }
  }
  static_cast<ScanSink*>(context)->clouds.push_back(std::move(cloud));
}

void scan_warning(void* context, const char* text) {
  static_cast<ScanSink*>(context)->warnings.emplace_back(text);
}

void scan_mesh(void* context, const double* xyz, std::size_t vertex_count,
               const std::int32_t* triangles, std::size_t triangle_count) {
  auto& mesh = static_cast<ScanSink*>(context)->mesh;
  mesh.vertices.resize(vertex_count);
  for (std::size_t i = 0; i < vertex_count; ++i) {
    mesh.vertices[i] = Eigen::Vector3d(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  }
  mesh.triangles.resize(triangle_count);
  for (std::size_t i = 0; i < triangle_count; ++i) {
    mesh.triangles[i] = Eigen::Vector3i(triangles[3 * i], triangles[3 * i + 1], triangles[3 * i + 2]);
  }
}

/// What the scan library's own code prints while it runs - PCL's Poisson printf()s ("Vertex pair
/// not in list"), PCL and VTK warnings - goes to a temporary file instead of the console, and from
/// there into the import's warnings (report.json): every console line stays solepath's own.
/// File descriptors are process-wide, so a line another thread prints in that time (run-batch)
/// lands there too; scans run one at a time (below), so that is at most one scan's duration.
class LibraryOutputCapture {
 public:
  LibraryOutputCapture() {
    std::fflush(nullptr);
    file_ = std::tmpfile();
    if (!file_) return;
    saved_out_ = ::dup(STDOUT_FILENO);
    saved_err_ = ::dup(STDERR_FILENO);
    if (saved_out_ < 0 || saved_err_ < 0) {
      restore();
      return;
    }
    ::dup2(::fileno(file_), STDOUT_FILENO);
    ::dup2(::fileno(file_), STDERR_FILENO);
  }
  LibraryOutputCapture(const LibraryOutputCapture&) = delete;
  LibraryOutputCapture& operator=(const LibraryOutputCapture&) = delete;
  ~LibraryOutputCapture() { restore(); }

  /// Ends the capture; the lines printed, as warnings (the first few, then how many more).
  std::vector<std::string> finish() {
    std::fflush(nullptr);
    restore();
    std::vector<std::string> lines;
    if (!file_) return lines;
    std::rewind(file_);
    constexpr std::size_t kShown = 10;
    std::size_t total = 0;
    char buffer[512];
    std::string line;
    while (std::fgets(buffer, sizeof buffer, file_)) {
      line += buffer;
      if (line.back() != '\n' && !std::feof(file_)) continue;
      while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
      if (!line.empty() && ++total <= kShown) {
        std::replace(line.begin(), line.end(), '\t', ' ');
        lines.push_back("scan library printed: " + line.substr(0, 300));
      }
      line.clear();
    }
    if (total > kShown) {
      lines.push_back("scan library printed " + std::to_string(total - kShown) + " more lines");
    }
    std::fclose(file_);
    file_ = nullptr;
    return lines;
  }

 private:
  void restore() {
    if (saved_out_ >= 0) ::dup2(saved_out_, STDOUT_FILENO), ::close(saved_out_);
    if (saved_err_ >= 0) ::dup2(saved_err_, STDERR_FILENO), ::close(saved_err_);
    saved_out_ = saved_err_ = -1;
  }
  std::FILE* file_ = nullptr;
  int saved_out_ = -1, saved_err_ = -1;
};

/// Reconstructs a surface from a scan (the file itself, or `points` already read). The mesh
/// comes back in mm; `result` gets the units and the counts.
geometry::TriMesh reconstruct_scan(const std::string& path, const std::vector<Eigen::Vector3d>* points,
                                   const ImportOptions& options, ImportedMesh& result) {
  const std::string library = find_scan_library();
  // PCL's Poisson reconstruction keeps state in globals (its octree's splatting tables), so two
  // scans reconstructed at once in one process corrupt each other ("NonLinearSplatOrientedPoint
  // error", then a hang): run-batch and watch run chains in threads, so scans go one at a time.
  static std::mutex scan_library_mutex;
  const std::lock_guard<std::mutex> one_scan_at_a_time(scan_library_mutex);
  LibraryOutputCapture library_output;  // from loading on: VTK may print as it starts
  void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw std::runtime_error("cannot load " + library + ": " + dlerror());
  // The library stays loaded: PCL and VTK are not written to be unloaded, and a second scan in
  // the same process (run-batch) reuses it.
  const auto entry =
      reinterpret_cast<solepath_scan_function>(dlsym(handle, SOLEPATH_SCAN_ENTRY));
  if (!entry) throw std::runtime_error(library + " has no " SOLEPATH_SCAN_ENTRY);

  std::vector<double> scales;
  std::vector<const char*> names;
  for (const auto& unit : kUnits) {
    if (options.units == Units::automatic || to_string(options.units) == unit.name) {
      scales.push_back(unit.to_mm);
      names.push_back(unit.name);
    }
  }
  std::vector<double> xyz;
  ScanSink sink;
  solepath_scan_request request{};
  request.abi = SOLEPATH_SCAN_ABI;
  request.path = path.c_str();
  if (points) {
    xyz.reserve(3 * points->size());
    for (const auto& p : *points) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    request.points = xyz.data();
    request.point_count = points->size();
  }
  request.unit_scales = scales.data();
  request.unit_count = scales.size();
  request.min_size_mm = options.units == Units::automatic ? kSoleMinMm : 0;
  request.max_size_mm = options.units == Units::automatic ? kSoleMaxMm : INFINITY;
  request.outlier_k = options.scan_outlier_k;
  request.outlier_std = options.scan_outlier_std;
  request.voxel_mm = options.scan_voxel_mm;
  request.remove_floor = options.scan_remove_floor ? 1 : 0;
  request.floor_distance_mm = options.scan_floor_distance_mm;
  request.cluster_mm = options.scan_cluster_mm;
  request.smooth_mm = options.scan_smooth_mm;
  request.surface = options.scan_surface == ScanSurface::poisson ? SOLEPATH_SCAN_POISSON : SOLEPATH_SCAN_GREEDY;
  request.max_edge_mm = options.scan_max_edge_mm;
  request.poisson_depth = options.scan_poisson_depth;
  request.context = &sink;
  request.warning = scan_warning;
  request.mesh = scan_mesh;
  request.cloud = scan_cloud;
  const int code = entry(&request);
  for (auto& line : library_output.finish()) sink.warnings.push_back(std::move(line));
  request.error[sizeof request.error - 1] = '\0';
  if (code == 3) throw FileError(path + ": " + request.error);
  if (code != 0) throw std::runtime_error(path + ": scan reconstruction failed: " + request.error);

  result.kind = "scan";
  result.reader = "pcl";
  result.faces_in_file = static_cast<int>(std::min<std::size_t>(request.points_read, 0x7FFFFFFF));
  result.scan_points_kept = static_cast<int>(std::min<std::size_t>(request.points_kept, 0x7FFFFFFF));
  auto count = [](std::size_t n) { return static_cast<long long>(n); };
  result.scan.points_read = count(request.points_read);
  result.scan.unusable = count(request.points_unusable);
  result.scan.outliers = count(request.points_outliers);
  result.scan.voxel_points = count(request.points_voxels);
  result.scan.floor = count(request.points_floor);
  result.scan.strays = count(request.points_strays);
  result.scan.other_clusters = count(request.points_other_clusters);
  result.scan.kept = count(request.points_kept);
  result.scan.noise_mm = request.noise_mm;
  result.scan.spacing_mm = request.spacing_mm;
  result.scan.voxel_mm = options.scan_voxel_mm;
  result.scan.smooth_mm = options.scan_smooth_mm;
  result.scan.cluster_mm = options.scan_cluster_mm;
  result.scan_clouds = std::move(sink.clouds);
  result.units = names.at(static_cast<std::size_t>(request.unit_chosen));
  result.scale_to_mm = scales.at(static_cast<std::size_t>(request.unit_chosen));
  std::ostringstream why;
  if (options.units == Units::automatic) {
    why << "auto chose " << result.units << ": the sole (after cleaning) is " << request.size_found
        << " mm long";
  } else {
    why << "set in the job";
  }
  result.units_reason = why.str();
  if (options.units == Units::automatic) result.warnings.push_back("units: " + result.units_reason);
  for (auto& w : sink.warnings) result.warnings.push_back(std::move(w));
  return std::move(sink.mesh);
}

// ---- units ----------------------------------------------------------------------------------

/// Scale so the sole's length (the largest extent) is in millimetres.
void apply_units(geometry::TriMesh& mesh, const ImportOptions& options, ImportedMesh& result) {
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.vertices) box.extend(v);
  const double size = box.diagonal().maxCoeff();
  const std::string& path = result.path;
  if (!(size > 0)) throw FileError(path + ": the mesh has zero extent");
  if (options.units == Units::automatic) {
    std::vector<const Unit*> fits;
    for (const auto& unit : kUnits) {
      const double mm = size * unit.to_mm;
      if (mm >= kSoleMinMm && mm <= kSoleMaxMm) fits.push_back(&unit);
    }
    if (fits.empty()) {
      std::ostringstream message;
      message << path << ": no unit explains a sole of size " << size
              << " (a sole is 100-400 mm long in mm, cm, m or in); set import.units";
      throw FileError(message.str());
    }
    result.units = fits.front()->name;
    result.scale_to_mm = fits.front()->to_mm;
    std::ostringstream note;
    note << "auto chose " << result.units << " (largest extent " << size << " -> "
         << size * result.scale_to_mm << " mm";
    if (fits.size() > 1) note << "; " << fits[1]->name << " would also fit";
    note << ")";
    result.units_reason = note.str();
    result.warnings.push_back("units: " + result.units_reason);
  } else {
    for (const auto& unit : kUnits) {
      if (to_string(options.units) == unit.name) {
        result.units = unit.name;
        result.scale_to_mm = unit.to_mm;
      }
    }
    result.units_reason = "set in the job";
  }
  if (result.scale_to_mm != 1.0) {
    for (auto& v : mesh.vertices) v *= result.scale_to_mm;
  }
}

void record_checks(const detail::CheckReport& report, ImportedMesh& result) {
  auto to_int = [](std::size_t n) { return static_cast<int>(std::min<std::size_t>(n, 0x7FFFFFFF)); };
  result.checks.degenerate_faces = to_int(report.degenerate);
  result.checks.duplicate_faces = to_int(report.duplicates);
  result.checks.parts = to_int(std::max<std::size_t>(report.parts, 1));
  result.checks.dropped_parts = to_int(report.dropped_parts);
  result.checks.flipped_faces = to_int(report.flipped);
  result.checks.holes = to_int(report.holes);
  result.checks.open_edges = to_int(report.boundary_edges);
  result.checks.non_manifold_edges = to_int(report.non_manifold_edges);
  result.removed_triangles = to_int(report.degenerate + report.duplicates);
  result.warnings.insert(result.warnings.end(), report.warnings.begin(), report.warnings.end());
}

}  // namespace

// ---- MappedFile (readers.hpp) -------------------------------------------------------------

detail::MappedFile::MappedFile(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw FileError(path + ": no such file");
  if (std::filesystem::is_directory(status)) throw FileError(path + ": is a directory");
  if (!std::filesystem::is_regular_file(status)) throw FileError(path + ": is not a regular file");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw FileError(path + ": cannot open (" + std::strerror(errno) + ")");
  struct stat info {};
  if (::fstat(fd, &info) != 0) {
    const int error = errno;
    ::close(fd);
    throw FileError(path + ": cannot read (" + std::strerror(error) + ")");
  }
  size_ = static_cast<std::size_t>(info.st_size);
  if (size_ > 0) {
    void* data = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (data == MAP_FAILED) {
      const int error = errno;
      ::close(fd);
      throw FileError(path + ": cannot map (" + std::strerror(error) + ")");
    }
    ::madvise(data, size_, MADV_SEQUENTIAL);
    data_ = static_cast<const char*>(data);
  }
  ::close(fd);  // the mapping stays valid
}

detail::MappedFile::~MappedFile() {
  if (data_) ::munmap(const_cast<char*>(data_), size_);
}

// ---- options and the stage ------------------------------------------------------------------

void ImportOptions::validate() const {
  options::check_fields(*this);
  if (scan_max_edge_mm <= scan_voxel_mm) {
    std::ostringstream message;
    message << "scan_max_edge_mm = " << scan_max_edge_mm << ": must be larger than scan_voxel_mm = "
            << scan_voxel_mm << " (the point spacing)";
    throw std::invalid_argument(message.str());
  }
}

ImportedMesh import_mesh(const std::string& path, const ImportOptions& options) {
  options.validate();
  ImportedMesh result;
  result.path = path;
  result.format = lower_extension(path);
  geometry::TriMesh mesh;
  {
    // The mapping ends with this block: its pages count in the peak memory, and the checks and
    // the ray caster's tree below need the mesh only.
    const detail::MappedFile file(path);
    const std::string_view bytes = file.bytes();
    if (bytes.empty()) throw FileError(path + ": the file is empty");
    refuse_known_non_meshes(bytes, result.format, path);
    // The hash runs on the second core while this one reads; the future's destructor waits for
    // it, and it is declared after the mapping, so the bytes outlive it on every path.
    std::future<std::string> hash =
        std::async(std::launch::async, [bytes] { return sha256_hex(bytes); });

    if (is_scan_format(result.format)) {
      mesh = reconstruct_scan(path, nullptr, options, result);
    } else {
      const bool native_format = result.format == "stl" || result.format == "ply";
      if (options.reader == Reader::native && !native_format) {
        throw std::invalid_argument("reader = 'native': reads STL and PLY only, not ." +
                                    result.format);
      }
      const bool native = native_format && options.reader != Reader::assimp;
      // STL or PLY through assimp (to compare readers) only once our reader accepts the file:
      // assimp 5.2's PLY loader crashes on some malformed files (fuzz_import), ours refuses them.
      if (native_format && !native) {
        if (result.format == "stl") detail::read_stl(bytes, path);
        else detail::read_ply(bytes, path);
      }
      if (result.format == "3mf") detail::check_zip(bytes, path);  // assimp aborts on bad CRCs
      if (result.format == "off") detail::check_off(bytes, path);  // its OFF loader crashes
      if (result.format == "glb") detail::check_glb(bytes, path);  // it trusts the lengths
      detail::RawMesh raw = !native                    ? read_with_assimp(path)
                            : result.format == "stl" ? detail::read_stl(bytes, path)
                                                     : detail::read_ply(bytes, path);
      result.reader = native ? "native" : "assimp";
      result.faces_in_file = static_cast<int>(std::min<std::size_t>(raw.faces_in_file, 0x7FFFFFFF));
      result.warnings = std::move(raw.warnings);
      if (!raw.points.empty()) {
        // A PLY with vertices and no faces is a point-cloud scan.
        mesh = reconstruct_scan(path, &raw.points, options, result);
      } else {
        mesh = std::move(raw.mesh);
      }
    }
    result.sha256 = hash.get();
  }
  const detail::CheckReport checks = detail::check_mesh(mesh, path);
  record_checks(checks, result);
  if (result.kind == "mesh") apply_units(mesh, options, result);

  auto shared = std::make_shared<geometry::TriMesh>(std::move(mesh));
  result.mesh = shared;
  result.caster = std::make_shared<const geometry::RayCaster>(result.mesh);
  return result;
}

}  // namespace solepath::io
