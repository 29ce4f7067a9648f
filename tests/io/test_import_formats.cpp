// Every mesh format users send imports a procedural sole to the same welded mesh (issue 3, "Done
// when"), and the native STL/PLY readers give what assimp gives on the same files. The files are
// written here, by writers independent of the readers under test.
#include "solepath/geometry/sample_sole.hpp"
#include "solepath/io/mesh_import.hpp"
#include "solepath/io/writers.hpp"
#include "test_common.hpp"

#include <array>
#include <bit>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace solepath::io {
namespace {

using geometry::TriMesh;

using test::write;

/// The paper sample at about 4000 triangles: closed, welded, outward, 100-400 mm long.
const TriMesh& sole() {
  static const TriMesh mesh = [] {
    geometry::SampleOptions options;
    options.triangles = 4000;
    return geometry::make_sample_sole(options).mesh;
  }();
  return mesh;
}

std::string g17(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// ---- writers (test-only; each follows its format's specification) ----------------------------

std::string stl_ascii(const TriMesh& m) {
  std::ostringstream s;
  s << "solid sole\n";
  for (const auto& t : m.triangles) {
    s << "  facet normal 0 0 0\n    outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const auto& v = m.vertices[t[k]];
      s << "      vertex " << g17(v.x()) << " " << g17(v.y()) << " " << g17(v.z()) << "\n";
    }
    s << "    endloop\n  endfacet\n";
  }
  s << "endsolid sole\n";
  return s.str();
}

std::string obj(const TriMesh& m) {
  std::ostringstream s;
  s << "# sole\no sole\n";
  for (const auto& v : m.vertices) s << "v " << g17(v.x()) << " " << g17(v.y()) << " " << g17(v.z()) << "\n";
  for (const auto& t : m.triangles) s << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  return s.str();
}

std::string off(const TriMesh& m) {
  std::ostringstream s;
  s << "OFF\n" << m.vertices.size() << " " << m.triangles.size() << " 0\n";
  for (const auto& v : m.vertices) s << g17(v.x()) << " " << g17(v.y()) << " " << g17(v.z()) << "\n";
  for (const auto& t : m.triangles) s << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return s.str();
}

template <typename T>
void put(std::string& out, T value, bool big_endian = false) {
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  if (big_endian) std::reverse(b, b + sizeof(T));
  out.append(b, sizeof(T));
}

enum class PlyKind { ascii, float_le, double_be };

std::string ply(const TriMesh& m, PlyKind kind) {
  const char* format = kind == PlyKind::ascii      ? "ascii"
                       : kind == PlyKind::float_le ? "binary_little_endian"
                                                   : "binary_big_endian";
  const char* type = kind == PlyKind::double_be ? "double" : "float";
  std::ostringstream h;
  h << "ply\nformat " << format << " 1.0\ncomment written by test_import_formats\n"
    << "element vertex " << m.vertices.size() << "\nproperty " << type << " x\nproperty " << type
    << " y\nproperty " << type << " z\nproperty uchar red\nelement face " << m.triangles.size()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  std::string out = h.str();
  const bool big = kind == PlyKind::double_be;
  for (const auto& v : m.vertices) {
    if (kind == PlyKind::ascii) {
      out += g17(static_cast<float>(v.x())) + " " + g17(static_cast<float>(v.y())) + " " +
             g17(static_cast<float>(v.z())) + " 7\n";
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      if (kind == PlyKind::double_be) put(out, v[k], big);
      else put(out, static_cast<float>(v[k]));
    }
    put(out, std::uint8_t{7});
  }
  for (const auto& t : m.triangles) {
    if (kind == PlyKind::ascii) {
      out += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
      continue;
    }
    put(out, std::uint8_t{3});
    for (int k = 0; k < 3; ++k) put(out, static_cast<std::int32_t>(t[k]), big);
  }
  return out;
}

/// glTF 2.0 buffer: float32 positions then uint32 indices, both little-endian.
std::string gltf_buffer(const TriMesh& m) {
  std::string bin;
  for (const auto& v : m.vertices) {
    for (int k = 0; k < 3; ++k) put(bin, static_cast<float>(v[k]));
  }
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) put(bin, static_cast<std::uint32_t>(t[k]));
  }
  return bin;
}

std::string gltf_json(const TriMesh& m, std::size_t buffer_bytes, const std::string& uri) {
  Eigen::AlignedBox3f box;
  for (const auto& v : m.vertices) box.extend(v.cast<float>());
  const std::size_t position_bytes = 12 * m.vertices.size();
  std::ostringstream s;
  s << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
    << R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"mode":4}]}],)"
    << R"("buffers":[{"byteLength":)" << buffer_bytes << (uri.empty() ? "" : R"(,"uri":")" + uri + "\"")
    << "}],"
    << R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":)" << position_bytes
    << R"(,"target":34962},{"buffer":0,"byteOffset":)" << position_bytes << R"(,"byteLength":)"
    << 12 * m.triangles.size() << R"(,"target":34963}],)"
    << R"("accessors":[{"bufferView":0,"componentType":5126,"count":)" << m.vertices.size()
    << R"(,"type":"VEC3","min":[)" << g17(box.min().x()) << "," << g17(box.min().y()) << ","
    << g17(box.min().z()) << "],\"max\":[" << g17(box.max().x()) << "," << g17(box.max().y())
    << "," << g17(box.max().z()) << "]},"
    << R"({"bufferView":1,"componentType":5125,"count":)" << 3 * m.triangles.size()
    << R"(,"type":"SCALAR"}]})";
  return s.str();
}

std::string base64(const std::string& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t n = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 2]);
    out += alphabet[(n >> 18) & 63];
    out += alphabet[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? alphabet[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? alphabet[n & 63] : '=';
  }
  return out;
}

std::string gltf(const TriMesh& m) {
  const std::string bin = gltf_buffer(m);
  return gltf_json(m, bin.size(), "data:application/octet-stream;base64," + base64(bin));
}

/// GLB: 12-byte header, a JSON chunk padded with spaces, a BIN chunk padded with zeros.
std::string glb(const TriMesh& m) {
  std::string bin = gltf_buffer(m);
  std::string json = gltf_json(m, bin.size(), "");
  while (json.size() % 4) json += ' ';
  while (bin.size() % 4) bin += '\0';
  std::string out;
  put(out, std::uint32_t{0x46546C67});  // "glTF"
  put(out, std::uint32_t{2});
  put(out, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  put(out, static_cast<std::uint32_t>(json.size()));
  put(out, std::uint32_t{0x4E4F534A});  // "JSON"
  out += json;
  put(out, static_cast<std::uint32_t>(bin.size()));
  put(out, std::uint32_t{0x004E4942});  // "BIN\0"
  out += bin;
  return out;
}

std::uint32_t crc32(const std::string& data) {  // ZIP's CRC-32 (polynomial 0xEDB88320)
  std::uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char c : data) {
    crc ^= c;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

/// A ZIP archive of stored (uncompressed) entries (PKWARE APPNOTE 4.3.7, 4.3.12, 4.3.16).
std::string zip(const std::vector<std::pair<std::string, std::string>>& entries) {
  std::string out, directory;
  for (const auto& [name, data] : entries) {
    const auto offset = static_cast<std::uint32_t>(out.size());
    const std::uint32_t crc = crc32(data);
    const auto size = static_cast<std::uint32_t>(data.size());
    put(out, std::uint32_t{0x04034b50});
    put(out, std::uint16_t{20});
    put(out, std::uint16_t{0});
    put(out, std::uint16_t{0});  // stored
    put(out, std::uint16_t{0});
    put(out, std::uint16_t{0x21});
    put(out, crc);
    put(out, size);
    put(out, size);
    put(out, static_cast<std::uint16_t>(name.size()));
    put(out, std::uint16_t{0});
    out += name + data;
    put(directory, std::uint32_t{0x02014b50});
    put(directory, std::uint16_t{20});
    put(directory, std::uint16_t{20});
    put(directory, std::uint16_t{0});
    put(directory, std::uint16_t{0});
    put(directory, std::uint16_t{0});
    put(directory, std::uint16_t{0x21});
    put(directory, crc);
    put(directory, size);
    put(directory, size);
    put(directory, static_cast<std::uint16_t>(name.size()));
    put(directory, std::uint16_t{0});
    put(directory, std::uint16_t{0});
    put(directory, std::uint16_t{0});
    put(directory, std::uint16_t{0});
    put(directory, std::uint32_t{0});
    put(directory, offset);
    directory += name;
  }
  const auto directory_offset = static_cast<std::uint32_t>(out.size());
  out += directory;
  put(out, std::uint32_t{0x06054b50});
  put(out, std::uint16_t{0});
  put(out, std::uint16_t{0});
  put(out, static_cast<std::uint16_t>(entries.size()));
  put(out, static_cast<std::uint16_t>(entries.size()));
  put(out, static_cast<std::uint32_t>(directory.size()));
  put(out, directory_offset);
  put(out, std::uint16_t{0});
  return out;
}

/// 3MF core specification 1.2: a model part with vertices and triangles, in millimetres.
std::string three_mf(const TriMesh& m) {
  std::ostringstream model;
  model << R"(<?xml version="1.0" encoding="UTF-8"?>)" << "\n"
        << R"(<model unit="millimeter" xml:lang="en-US" xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02">)"
        << "<resources><object id=\"1\" type=\"model\"><mesh><vertices>";
  for (const auto& v : m.vertices) {
    model << "<vertex x=\"" << g17(v.x()) << "\" y=\"" << g17(v.y()) << "\" z=\"" << g17(v.z()) << "\"/>";
  }
  model << "</vertices><triangles>";
  for (const auto& t : m.triangles) {
    model << "<triangle v1=\"" << t[0] << "\" v2=\"" << t[1] << "\" v3=\"" << t[2] << "\"/>";
  }
  model << "</triangles></mesh></object></resources><build><item objectid=\"1\"/></build></model>";
  const std::string types =
      R"(<?xml version="1.0" encoding="UTF-8"?><Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">)"
      R"(<Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>)"
      R"(<Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/></Types>)";
  const std::string rels =
      R"(<?xml version="1.0" encoding="UTF-8"?><Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">)"
      R"(<Relationship Target="/3D/3dmodel.model" Id="rel0" Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/></Relationships>)";
  return zip({{"[Content_Types].xml", types}, {"_rels/.rels", rels}, {"3D/3dmodel.model", model.str()}});
}

// ---- comparisons ----------------------------------------------------------------------------

/// Same counts, and every triangle's corners at the original positions within `tolerance`, in
/// the same order and winding.
void expect_same_mesh(const TriMesh& expected, const TriMesh& got, double tolerance,
                      const std::string& what) {
  ASSERT_EQ(got.vertices.size(), expected.vertices.size()) << what;
  ASSERT_EQ(got.triangles.size(), expected.triangles.size()) << what;
  double worst = 0;
  std::size_t worst_face = 0;
  for (std::size_t f = 0; f < expected.triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const double d =
          (expected.vertices[expected.triangles[f][k]] - got.vertices[got.triangles[f][k]]).norm();
      if (d > worst) {
        worst = d;
        worst_face = f;
      }
    }
  }
  EXPECT_LE(worst, tolerance) << what << ": worst corner error at triangle " << worst_face;
}

ImportedMesh import_with(const std::filesystem::path& file, Reader reader) {
  ImportOptions options;
  options.units = Units::mm;
  options.reader = reader;
  return import_mesh(file.string(), options);
}

struct FormatCase {
  std::string file;
  std::string (*make)(const TriMesh&);
};

class EveryFormat : public ::testing::TestWithParam<FormatCase> {};

TEST_P(EveryFormat, ImportsTheSoleToTheSameWeldedMesh) {
  const auto dir = test::scratch_dir("import_format_" + GetParam().file);
  const auto file = dir / GetParam().file;
  write(file, GetParam().make(sole()));
  const ImportedMesh imported = import_with(file, Reader::automatic);
  expect_same_mesh(sole(), *imported.mesh, test::tol::import_float32_mm, GetParam().file);
  EXPECT_EQ(imported.checks.parts, 1);
  EXPECT_EQ(imported.checks.holes, 0);
  EXPECT_EQ(imported.checks.flipped_faces, 0);
  EXPECT_EQ(imported.removed_triangles, 0);
}

std::string stl_binary_of(const TriMesh& m) { return stl_binary(m, "sole"); }
std::string ply_ascii(const TriMesh& m) { return ply(m, PlyKind::ascii); }
std::string ply_float_le(const TriMesh& m) { return ply(m, PlyKind::float_le); }
std::string ply_double_be(const TriMesh& m) { return ply(m, PlyKind::double_be); }

INSTANTIATE_TEST_SUITE_P(
    Import, EveryFormat,
    ::testing::Values(FormatCase{"sole.stl", stl_binary_of}, FormatCase{"ascii.stl", stl_ascii},
                      FormatCase{"sole.obj", obj}, FormatCase{"ascii.ply", ply_ascii},
                      FormatCase{"float_le.ply", ply_float_le},
                      FormatCase{"double_be.ply", ply_double_be}, FormatCase{"sole.off", off},
                      FormatCase{"sole.gltf", gltf}, FormatCase{"sole.glb", glb},
                      FormatCase{"sole.3mf", three_mf}),
    [](const auto& case_info) {
      std::string name = case_info.param.file;
      for (auto& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name;
    });

/// The native readers against assimp on the same file: binary formats bit for bit, text
/// formats within float precision (assimp parses text to float, we to double).
TEST(Import, NativeReadersEqualAssimp) {
  const auto dir = test::scratch_dir("import_native_vs_assimp");
  const std::vector<std::pair<std::string, std::string>> files = {
      {"binary.stl", stl_binary_of(sole())},
      {"ascii.stl", stl_ascii(sole())},
      {"ascii.ply", ply_ascii(sole())},
      {"float_le.ply", ply_float_le(sole())},
      {"double_be.ply", ply_double_be(sole())}};
  for (const auto& [name, bytes] : files) {
    write(dir / name, bytes);
    const ImportedMesh native = import_with(dir / name, Reader::native);
    const ImportedMesh assimp = import_with(dir / name, Reader::assimp);
    EXPECT_EQ(native.reader, "native");
    EXPECT_EQ(assimp.reader, "assimp");
    ASSERT_EQ(native.mesh->triangles, assimp.mesh->triangles) << name;
    ASSERT_EQ(native.mesh->vertices.size(), assimp.mesh->vertices.size()) << name;
    const bool exact = name == "binary.stl" || name == "float_le.ply";
    double worst = 0;
    for (std::size_t i = 0; i < native.mesh->vertices.size(); ++i) {
      worst = std::max(worst, (native.mesh->vertices[i] - assimp.mesh->vertices[i]).norm());
    }
    if (exact) {
      EXPECT_EQ(worst, 0) << name;
    } else {
      EXPECT_LE(worst, test::tol::import_float32_mm) << name;
    }
    EXPECT_EQ(native.faces_in_file, assimp.faces_in_file) << name;
  }
}

/// The import dump (binary PLY, doubles) reads back bit for bit: a dump can be fed back in.
TEST(Import, DoublePlyDumpReadsBackExactly) {
  const auto dir = test::scratch_dir("import_dump_roundtrip");
  write(dir / "mesh.ply", ply_mesh(sole()));
  const ImportedMesh imported = import_with(dir / "mesh.ply", Reader::automatic);
  expect_same_mesh(sole(), *imported.mesh, 0.0, "dump");
}

/// Binary STL whose header text starts with "solid" (some exporters do that) is still binary.
TEST(Import, BinaryStlStartingWithSolid) {
  const auto dir = test::scratch_dir("import_solid_binary");
  write(dir / "solid.stl", stl_binary(sole(), "solid but binary"));
  const ImportedMesh imported = import_with(dir / "solid.stl", Reader::native);
  expect_same_mesh(sole(), *imported.mesh, test::tol::import_float32_mm, "solid header");
}

}  // namespace
}  // namespace solepath::io
