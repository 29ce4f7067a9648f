#include "solepath/io/writers.hpp"

#include "solepath/io/error.hpp"

#include <atomic>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <fstream>
#include <numbers>
#include <system_error>
#include <unistd.h>

namespace solepath::io {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (value == 0) return "0";  // also -0, which would read "-0"
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, end);
}

CsvWriter::CsvWriter(const std::vector<std::string>& header) : columns_(header.size()) {
  for (const auto& name : header) add(name);
  end_row();
}

void CsvWriter::separator() {
  if (in_row_++ > 0) text_ += ',';
}

CsvWriter& CsvWriter::add(double value) {
  separator();
  text_ += format_number(value);
  return *this;
}

CsvWriter& CsvWriter::add(long long value) {
  separator();
  text_ += std::to_string(value);
  return *this;
}

CsvWriter& CsvWriter::add(const std::string& text) {
  separator();
  if (text.find_first_of(",\"\n") == std::string::npos) {
    text_ += text;
  } else {
    text_ += '"';
    for (char c : text) text_ += c == '"' ? std::string("\"\"") : std::string(1, c);
    text_ += '"';
  }
  return *this;
}

CsvWriter& CsvWriter::add(const Eigen::Vector3d& v) { return add(v.x()).add(v.y()).add(v.z()); }

void CsvWriter::end_row() {
  if (in_row_ != columns_) {
    throw std::logic_error("CSV row with " + std::to_string(in_row_) + " of " +
                           std::to_string(columns_) + " columns");
  }
  text_ += '\n';
  in_row_ = 0;
}

namespace {

template <typename T>
void append_binary(std::string& out, T value) {
  // PLY binary_little_endian and STL are little-endian; so is every machine we build for.
  static_assert(std::endian::native == std::endian::little);
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

}  // namespace

std::string ply_mesh(const geometry::TriMesh& mesh) {
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment solepath mesh, mm\n";
  out += "element vertex " + std::to_string(mesh.vertices.size()) + "\n";
  out += "property double x\nproperty double y\nproperty double z\n";
  out += "element face " + std::to_string(mesh.triangles.size()) + "\n";
  out += "property list uchar int vertex_indices\nend_header\n";
  out.reserve(out.size() + mesh.vertices.size() * 24 + mesh.triangles.size() * 13);
  for (const auto& v : mesh.vertices) {
    for (int k = 0; k < 3; ++k) append_binary(out, v[k]);
  }
  for (const auto& f : mesh.triangles) {
    append_binary(out, std::uint8_t{3});
    for (int k = 0; k < 3; ++k) append_binary(out, std::int32_t{f[k]});
  }
  return out;
}

std::string ply_points(const std::vector<Eigen::Vector3d>& points,
                       const std::vector<Eigen::Vector3d>& normals) {
  const bool with_normals = !normals.empty();
  if (with_normals && normals.size() != points.size()) {
    throw std::logic_error("ply_points: normals and points differ in number");
  }
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment solepath points, mm\n";
  out += "element vertex " + std::to_string(points.size()) + "\n";
  out += "property double x\nproperty double y\nproperty double z\n";
  if (with_normals) out += "property double nx\nproperty double ny\nproperty double nz\n";
  out += "end_header\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int k = 0; k < 3; ++k) append_binary(out, points[i][k]);
    if (with_normals) {
      for (int k = 0; k < 3; ++k) append_binary(out, normals[i][k]);
    }
  }
  return out;
}

std::string pcd_points(const std::vector<Eigen::Vector3d>& points,
                       const std::vector<Eigen::Vector3d>& normals) {
  const bool with_normals = !normals.empty();
  if (with_normals && normals.size() != points.size()) {
    throw std::logic_error("pcd_points: normals and points differ in number");
  }
  std::ostringstream out;
  out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n";
  out << (with_normals ? "FIELDS x y z normal_x normal_y normal_z\nSIZE 4 4 4 4 4 4\nTYPE F F F F F F\n"
                         "COUNT 1 1 1 1 1 1\n"
                       : "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n");
  out << "WIDTH " << points.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS "
      << points.size() << "\nDATA ascii\n";
  out.precision(9);
  for (std::size_t i = 0; i < points.size(); ++i) {
    out << points[i].x() << " " << points[i].y() << " " << points[i].z();
    if (with_normals) out << " " << normals[i].x() << " " << normals[i].y() << " " << normals[i].z();
    out << "\n";
  }
  return out.str();
}

std::string xyz_points(const std::vector<Eigen::Vector3d>& points) {
  std::ostringstream out;
  out.precision(9);
  for (const auto& p : points) out << p.x() << " " << p.y() << " " << p.z() << "\n";
  return out.str();
}

std::string stl_binary(const geometry::TriMesh& mesh, const std::string& header_text) {
  std::string out(80, ' ');
  std::memcpy(out.data(), header_text.data(), std::min<std::size_t>(80, header_text.size()));
  out.reserve(84 + 50 * mesh.triangles.size());
  append_binary(out, static_cast<std::uint32_t>(mesh.triangles.size()));
  for (const auto& f : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[f[0]];
    const Eigen::Vector3d& b = mesh.vertices[f[1]];
    const Eigen::Vector3d& c = mesh.vertices[f[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    for (int k = 0; k < 3; ++k) append_binary(out, static_cast<float>(n[k]));
    for (const auto* v : {&a, &b, &c}) {
      for (int k = 0; k < 3; ++k) append_binary(out, static_cast<float>((*v)[k]));
    }
    append_binary(out, std::uint16_t{0});
  }
  return out;
}

std::string path_csv(const geometry::RimPath& path) {
  CsvWriter csv({"i", "s_mm", "x_mm", "y_mm", "z_mm", "nx", "ny", "nz", "tx", "ty", "tz"});
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    csv.add(i).add(path.s[i]).add(path.points[i]).add(path.normals[i]).add(path.tangents[i]);
    csv.end_row();
  }
  return csv.text();
}

std::string trajectory_csv(const kinematics::Trajectory& trajectory) {
  CsvWriter csv({"i", "segment", "t_s", "x_mm", "y_mm", "z_mm", "qw", "qx", "qy", "qz", "j1_deg",
                 "j2_deg", "j3_deg", "j4_deg", "j5_deg", "j6_deg"});
  for (std::size_t i = 0; i < trajectory.points.size(); ++i) {
    const auto& point = trajectory.points[i];
    Eigen::Quaterniond q(point.T_base_tcp.linear());
    q.normalize();
    if (q.w() < 0) q.coeffs() = -q.coeffs();
    csv.add(i).add(std::string(kinematics::to_string(point.segment))).add(point.t);
    csv.add(Eigen::Vector3d(point.T_base_tcp.translation()));
    csv.add(q.w()).add(q.x()).add(q.y()).add(q.z());
    for (double joint : point.q) csv.add(joint * 180 / std::numbers::pi);
    csv.end_row();
  }
  return csv.text();
}

// ---- the table of files in flight (writers.hpp, "interrupted runs") ---------------------------

namespace {

constexpr std::size_t kInFlightSlots = 256;
constexpr std::size_t kInFlightPathBytes = 1024;

// A slot's life: free -> claimed (being filled; the handler skips it) -> temporary (freed when
// its write ends) or guarded (a file of the unfinished run, freed when the run is released).
enum SlotState : int { kSlotFree = 0, kSlotClaimed = 1, kSlotTemporary = 2, kSlotGuarded = 3 };

struct InFlightSlot {
  std::atomic<int> state{kSlotFree};
  char path[kInFlightPathBytes] = {};
};

// Process-wide on purpose (see writers.hpp): a signal handler can reach nothing else. Lock-free,
// so the handler never waits for a thread it interrupted.
InFlightSlot g_in_flight[kInFlightSlots];
std::atomic<bool> g_guarded{false};
char g_guarded_folder[kInFlightPathBytes] = {};

static_assert(std::atomic<int>::is_always_lock_free && std::atomic<bool>::is_always_lock_free,
              "the signal handler may only touch lock-free atomics");

/// Records `path` for remove_unfinished_outputs() in state `kind`; returns the slot, or nullptr
/// when the path is too long or the table full (the file then goes unrecorded).
InFlightSlot* record_in_flight(const std::string& path, SlotState kind) noexcept {
  if (path.size() + 1 > kInFlightPathBytes) return nullptr;
  for (InFlightSlot& slot : g_in_flight) {
    int expected = kSlotFree;
    if (slot.state.compare_exchange_strong(expected, kSlotClaimed, std::memory_order_acquire)) {
      std::memcpy(slot.path, path.c_str(), path.size() + 1);
      slot.state.store(kind, std::memory_order_release);
      return &slot;
    }
  }
  return nullptr;
}

void forget_in_flight(InFlightSlot* slot) noexcept {
  if (slot) slot->state.store(kSlotFree, std::memory_order_release);
}

/// Forgets the slot when the write ends, however it ends.
struct InFlightRecord {
  InFlightSlot* slot = nullptr;
  InFlightRecord() = default;
  InFlightRecord(const InFlightRecord&) = delete;
  InFlightRecord& operator=(const InFlightRecord&) = delete;
  ~InFlightRecord() { forget_in_flight(slot); }
};

std::string normal_folder(const std::filesystem::path& folder) {
  std::string text = folder.lexically_normal().string();
  while (text.size() > 1 && text.back() == '/') text.pop_back();
  return text;
}

bool in_guarded_folder(const std::filesystem::path& path) {
  if (!g_guarded.load(std::memory_order_acquire) || !path.has_parent_path()) return false;
  return normal_folder(path.parent_path()) == g_guarded_folder;
}

}  // namespace

void guard_unfinished_outputs(const std::filesystem::path& folder) {
  const std::string text = normal_folder(folder);
  if (text.size() + 1 > kInFlightPathBytes) return;  // unrecorded, like an over-long file path
  g_guarded.store(false, std::memory_order_release);
  std::memcpy(g_guarded_folder, text.c_str(), text.size() + 1);
  g_guarded.store(true, std::memory_order_release);
}

void release_unfinished_outputs() noexcept {
  g_guarded.store(false, std::memory_order_release);
  for (InFlightSlot& slot : g_in_flight) {
    int expected = kSlotGuarded;
    slot.state.compare_exchange_strong(expected, kSlotFree, std::memory_order_acq_rel);
  }
}

void remove_unfinished_outputs() noexcept {
  // unlink and rmdir only: both are async-signal-safe (POSIX.1-2017, 2.4.3).
  for (InFlightSlot& slot : g_in_flight) {
    const int state = slot.state.load(std::memory_order_acquire);
    if (state == kSlotTemporary || state == kSlotGuarded) ::unlink(slot.path);
  }
  if (g_guarded.load(std::memory_order_acquire)) ::rmdir(g_guarded_folder);
}

void write_file_atomic(const std::filesystem::path& path, std::string_view bytes) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  if (ec) throw FileError(path.parent_path().string() + ": cannot create folder (" + ec.message() + ")");
  std::filesystem::path temporary = path;
  temporary += ".tmp-" + std::to_string(::getpid());
  // Recorded before it exists, so no moment passes with the file on disk and not in the table.
  InFlightRecord temporary_record;
  temporary_record.slot = record_in_flight(temporary.string(), kSlotTemporary);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw FileError(path.string() + ": cannot write (" + std::strerror(errno) + ")");
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      std::filesystem::remove(temporary, ec);
      throw FileError(path.string() + ": write failed");
    }
  }
  // A file of an unfinished run (a program) is recorded under its own name before the rename
  // makes it appear, and stays recorded until the run is released: an interrupt at any moment
  // removes it.
  InFlightRecord final_record;
  if (in_guarded_folder(path)) final_record.slot = record_in_flight(path.string(), kSlotGuarded);
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw FileError(path.string() + ": cannot rename into place (" + ec.message() + ")");
  }
  final_record.slot = nullptr;  // kept: the file belongs to the run until it is released
}

}  // namespace solepath::io
