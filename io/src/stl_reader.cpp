// Native STL reader. Binary STL (80-byte header, uint32 triangle count, 50 bytes per triangle:
// normal, three corners as little-endian float32, a uint16 attribute) is the format users send
// most, and assimp spends most of its time on it building per-corner vertices and then welding
// them again (aiProcess_JoinIdenticalVertices); here corners are welded as they are read.
#include "readers.hpp"
#include "solepath/io/error.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>

namespace solepath::io::detail {

namespace {

static_assert(std::endian::native == std::endian::little,
              "the binary readers assume a little-endian host");

constexpr std::size_t kHeaderBytes = 84;    // 80 bytes of text + the uint32 triangle count
constexpr std::size_t kTriangleBytes = 50;  // normal + 3 corners (12 float32) + uint16

bool starts_with_solid(std::string_view bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && i < 64 && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
  return bytes.substr(i, 5) == "solid";
}

RawMesh read_binary(std::string_view bytes, const std::string& path, std::uint32_t count) {
  RawMesh raw;
  raw.faces_in_file = count;
  // A closed mesh has about half as many vertices as triangles.
  Welder welder(count / 2 + 16);
  raw.mesh.triangles.resize(count);
  const char* first = bytes.data() + kHeaderBytes;
  auto corner = [first](std::size_t c) {
    float xyz[3];
    std::memcpy(xyz, first + c / 3 * kTriangleBytes + 12 + 12 * (c % 3), sizeof xyz);
    return Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
  };
  // The table lookups of later corners are started ahead of time (slot, then vertex), so their
  // cache misses overlap; the welding itself stays in file order.
  constexpr std::size_t kSlotAhead = 16, kVertexAhead = 8;
  const std::size_t corners = std::size_t{count} * 3;
  for (std::size_t c = 0; c < corners; ++c) {
    if (c + kSlotAhead < corners) welder.prefetch_slot(corner(c + kSlotAhead));
    if (c + kVertexAhead < corners) welder.prefetch_vertex(corner(c + kVertexAhead));
    const Eigen::Vector3d p = corner(c);
    if (!p.allFinite()) {
      throw FileError(path + ": triangle " + std::to_string(c / 3) + " of " +
                      std::to_string(count) + " has a coordinate that is not a finite number");
    }
    raw.mesh.triangles[c / 3][static_cast<int>(c % 3)] = welder.add(p);
  }
  raw.mesh.vertices = welder.take_vertices();
  return raw;
}

/// ASCII STL: "solid name / facet normal ... / outer loop / vertex x y z (x3) / endloop /
/// endfacet / endsolid", possibly several solids. Only `vertex` lines carry data; every three
/// make a triangle.
RawMesh read_ascii(std::string_view text, const std::string& path) {
  RawMesh raw;
  // A vertex line is at least "vertex 0 0 0\n" (13 bytes): that bounds the table and lists.
  const std::size_t max_vertices = text.size() / 13 + 1;
  Welder welder(std::min<std::size_t>(max_vertices / 6 + 16, 1u << 20));
  std::size_t line = 1, pos = 0, facets = 0;
  auto skip_space = [&] {
    while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos]))) {
      if (text[pos] == '\n') ++line;
      ++pos;
    }
  };
  auto token = [&] {
    skip_space();
    const std::size_t start = pos;
    while (pos < text.size() && !std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
    return text.substr(start, pos - start);
  };
  auto fail = [&](const std::string& why) {
    throw FileError(path + ": line " + std::to_string(line) + ": " + why);
  };
  Eigen::Vector3i corners;
  int corner = 0;
  while (true) {
    const std::string_view word = token();
    if (word.empty()) break;
    if (word == "facet") {
      ++facets;
    } else if (word == "vertex") {
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k) {
        const std::string_view number = token();
        double value = 0;
        const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
        if (ec != std::errc() || end != number.data() + number.size()) {
          fail("expected a number after 'vertex', found '" + std::string(number.substr(0, 32)) +
               "'");
        }
        p[k] = value;
      }
      if (!p.allFinite()) fail("a vertex coordinate is not a finite number");
      corners[corner++] = welder.add(p);
      if (corner == 3) {
        raw.mesh.triangles.push_back(corners);
        corner = 0;
      }
    } else if (word == "endloop" && corner != 0) {
      fail("a facet with " + std::to_string(corner) + " vertices (a triangle has 3)");
    }
  }
  if (corner != 0) fail("the file ends inside a facet");
  if (raw.mesh.triangles.empty()) {
    throw FileError(path + ": an ASCII STL without any 'vertex' lines (not an STL mesh?)");
  }
  raw.faces_in_file = std::max(facets, raw.mesh.triangles.size());
  raw.mesh.vertices = welder.take_vertices();
  return raw;
}

}  // namespace

RawMesh read_stl(std::string_view bytes, const std::string& path) {
  if (bytes.size() >= kHeaderBytes) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    const std::uint64_t expected = kHeaderBytes + std::uint64_t{count} * kTriangleBytes;
    // Some binary files start their header with "solid" too; an exact size match decides.
    if (expected == bytes.size()) return read_binary(bytes, path, count);
    if (starts_with_solid(bytes)) return read_ascii(bytes, path);
    if (expected > bytes.size()) {
      throw FileError(path + ": binary STL header says " + std::to_string(count) +
                      " triangles (" + std::to_string(expected) + " bytes) but the file has " +
                      std::to_string(bytes.size()) + " bytes: truncated, or not an STL file");
    }
    // Trailing bytes after the last triangle: assimp accepts them, and so do we.
    RawMesh raw = read_binary(bytes, path, count);
    raw.warnings.push_back(std::to_string(bytes.size() - expected) +
                           " bytes after the last triangle of the binary STL were ignored");
    return raw;
  }
  if (starts_with_solid(bytes)) return read_ascii(bytes, path);
  throw FileError(path + ": " + std::to_string(bytes.size()) +
                  " bytes is too small for a binary STL (its header alone is 84 bytes)");
}

// The welder lives here, next to its most frequent user.

namespace {

std::uint64_t bits_of(double v) {
  v += 0.0;  // -0 becomes +0, so both weld together
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

std::size_t hash_position(const Eigen::Vector3d& p) {
  // Multiply-xorshift mixing of the three coordinates' bits (splitmix64 finaliser).
  std::uint64_t h = bits_of(p.x()) * 0x9E3779B97F4A7C15ull;
  h ^= bits_of(p.y()) + 0x632BE59BD9B4E019ull + (h << 6) + (h >> 2);
  h ^= bits_of(p.z()) + 0x85EBCA77C2B2AE63ull + (h << 6) + (h >> 2);
  h ^= h >> 30;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 27;
  h *= 0x94D049BB133111EBull;
  h ^= h >> 31;
  return static_cast<std::size_t>(h);
}

bool same_position(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a.x() == b.x() && a.y() == b.y() && a.z() == b.z();
}

}  // namespace

Welder::Welder(std::size_t expected) {
  vertices_.reserve(expected);
  std::size_t slots = 64;
  while (slots < 2 * expected) slots *= 2;  // load factor at most 1/2
  rehash(slots);
}

void Welder::rehash(std::size_t slot_count) {
  slots_.assign(slot_count, -1);
  mask_ = slot_count - 1;
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    std::size_t s = hash_position(vertices_[i]) & mask_;
    while (slots_[s] >= 0) s = (s + 1) & mask_;
    slots_[s] = static_cast<std::int32_t>(i);
  }
}

void Welder::prefetch_slot(const Eigen::Vector3d& position) const noexcept {
  __builtin_prefetch(&slots_[hash_position(position) & mask_]);
}

void Welder::prefetch_vertex(const Eigen::Vector3d& position) const noexcept {
  const std::int32_t index = slots_[hash_position(position) & mask_];
  if (index >= 0) __builtin_prefetch(&vertices_[static_cast<std::size_t>(index)]);
}

int Welder::add(const Eigen::Vector3d& position) {
  std::size_t s = hash_position(position) & mask_;
  while (true) {
    const std::int32_t index = slots_[s];
    if (index < 0) break;
    if (same_position(vertices_[static_cast<std::size_t>(index)], position)) return index;
    s = (s + 1) & mask_;
  }
  if (vertices_.size() >= 0x7FFFFFFEu) throw FileError("more than 2^31 distinct vertices");
  const auto index = static_cast<std::int32_t>(vertices_.size());
  vertices_.push_back(position);
  slots_[s] = index;
  if (2 * vertices_.size() > slots_.size()) rehash(2 * slots_.size());
  return index;
}

}  // namespace solepath::io::detail
