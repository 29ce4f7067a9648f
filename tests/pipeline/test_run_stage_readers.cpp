// The dump readers (io/dump_readers.hpp) give back exactly what the writers wrote: every double
// bit for bit (run-stage's exactness rests on it), quoted CSV text, PLY meshes and point sets;
// malformed files are errors that name the file and the place.
#include "test_common.hpp"

#include "solepath/io/dump_readers.hpp"
#include "solepath/io/error.hpp"
#include "solepath/io/writers.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

namespace solepath::test {
namespace {

std::uint64_t bits(double value) { return std::bit_cast<std::uint64_t>(value); }

/// parse_ply_data's error message for `bytes`, or "no error".
std::string ply_error(const std::string& bytes) {
  try {
    io::parse_ply_data(bytes, "bad.ply");
  } catch (const io::FileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(DumpReaders, CsvNumbersReadBackBitForBit) {
  std::mt19937_64 random(20260101);
  std::vector<double> values{0.0, 1.0, -1.5, 0.1, 1e-300, 5e-324, -2.2250738585072014e-308,
                             std::numeric_limits<double>::max(), 581.9, 1.0 / 3.0,
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity()};
  std::uniform_int_distribution<std::uint64_t> any_bits;
  while (values.size() < 5000) {
    const double v = std::bit_cast<double>(any_bits(random));
    if (std::isfinite(v)) values.push_back(v);
  }
  io::CsvWriter csv({"i", "value_mm"});
  for (std::size_t i = 0; i < values.size(); ++i) {
    csv.add(i).add(values[i]);
    csv.end_row();
  }
  csv.add(values.size()).add(std::numeric_limits<double>::quiet_NaN());
  csv.end_row();
  const io::CsvTable table = io::CsvTable::parse(csv.text(), "values.csv");
  ASSERT_EQ(table.rows(), values.size() + 1);
  EXPECT_EQ(table.header(), (std::vector<std::string>{"i", "value_mm"}));
  const std::vector<double> back = table.numbers("value_mm");
  for (std::size_t i = 0; i < values.size(); ++i) {
    // -0 is written "0" by design (format_number); every other value keeps its bits.
    if (values[i] == 0) {
      EXPECT_EQ(back[i], 0.0) << i;
    } else {
      EXPECT_EQ(bits(back[i]), bits(values[i])) << "row " << i << ": " << io::format_number(values[i]);
    }
    EXPECT_EQ(table.integer(i, table.column("i")), static_cast<long long>(i));
  }
  EXPECT_TRUE(std::isnan(back.back()));
}

TEST(DumpReaders, CsvTextCellsAndErrors) {
  io::CsvWriter csv({"name", "note"});
  csv.add(std::string("plain")).add(std::string("a, b and \"c\"\nsecond line"));
  csv.end_row();
  const io::CsvTable table = io::CsvTable::parse(csv.text(), "notes.csv");
  ASSERT_EQ(table.rows(), 1u);
  EXPECT_EQ(table.text(0, 0), "plain");
  EXPECT_EQ(table.text(0, 1), "a, b and \"c\"\nsecond line");

  auto message = [](const std::string& text) {
    try {
      const io::CsvTable t = io::CsvTable::parse(text, "bad.csv");
      t.numbers("x_mm");
    } catch (const io::FileError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("x_mm,y_mm\n1,2\n3\n").find("bad.csv: line 3"), std::string::npos);
  EXPECT_NE(message("x_mm\n1\n1,5\n").find("line 3"), std::string::npos);
  EXPECT_NE(message("x_mm\n1\nwide\n").find("column 'x_mm': 'wide' is not a number"), std::string::npos);
  EXPECT_NE(message("x_mm\n1.5e\n").find("is not a number"), std::string::npos);
  EXPECT_NE(message("y_mm\n1\n").find("no column 'x_mm'"), std::string::npos);
  EXPECT_NE(message("").find("empty CSV"), std::string::npos);
  EXPECT_NE(message("x_mm\n\"open\n").find("unterminated quote"), std::string::npos);
  // The last row may lack its newline; CRLF line ends are read too.
  EXPECT_EQ(io::CsvTable::parse("x_mm\r\n1\r\n2", "crlf.csv").numbers("x_mm"), (std::vector<double>{1, 2}));
}

TEST(DumpReaders, PlyMeshAndPointsReadBackExactly) {
  geometry::TriMesh mesh;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-300, 300);
  for (int k = 0; k < 50; ++k) mesh.vertices.emplace_back(coordinate(random), coordinate(random), coordinate(random));
  for (int k = 0; k + 2 < 50; ++k) mesh.triangles.emplace_back(k, k + 1, k + 2);
  const io::PlyData ply = io::parse_ply_data(io::ply_mesh(mesh), "mesh.ply");
  ASSERT_EQ(ply.points.size(), mesh.vertices.size());
  ASSERT_EQ(ply.triangles.size(), mesh.triangles.size());
  EXPECT_TRUE(ply.normals.empty());
  for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
    for (int c = 0; c < 3; ++c) EXPECT_EQ(bits(ply.points[k][c]), bits(mesh.vertices[k][c])) << k;
  }
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k) EXPECT_EQ(ply.triangles[k], mesh.triangles[k]) << k;

  std::vector<Eigen::Vector3d> normals;
  for (const auto& v : mesh.vertices) normals.push_back(v.normalized());
  const io::PlyData points = io::parse_ply_data(io::ply_points(mesh.vertices, normals), "rim.ply");
  ASSERT_EQ(points.normals.size(), normals.size());
  EXPECT_TRUE(points.triangles.empty());
  for (std::size_t k = 0; k < normals.size(); ++k) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(bits(points.points[k][c]), bits(mesh.vertices[k][c]));
      EXPECT_EQ(bits(points.normals[k][c]), bits(normals[k][c]));
    }
  }
}

TEST(DumpReaders, PlyOtherTypesPolygonsAndErrors) {
  // float vertices and a quad with uint indices: the quad becomes a fan of two triangles.
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n";
  const float xyz[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  ply.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
  ply.push_back(4);
  const std::uint32_t quad[4] = {0, 1, 2, 3};
  ply.append(reinterpret_cast<const char*>(quad), sizeof quad);
  const io::PlyData data = io::parse_ply_data(ply, "quad.ply");
  ASSERT_EQ(data.triangles.size(), 2u);
  EXPECT_EQ(data.triangles[0], Eigen::Vector3i(0, 1, 2));
  EXPECT_EQ(data.triangles[1], Eigen::Vector3i(0, 2, 3));
  EXPECT_EQ(data.points[2], Eigen::Vector3d(1, 1, 0));

  EXPECT_NE(ply_error(ply.substr(0, ply.size() - 3)).find("truncated"), std::string::npos);
  EXPECT_NE(ply_error("ply\nformat ascii 1.0\nelement vertex 0\nend_header\n").find("ascii"), std::string::npos);
  EXPECT_NE(ply_error("solid x\n").find("not a PLY"), std::string::npos);
  std::string out_of_range = ply;
  const std::uint32_t bad = 9;
  std::memcpy(out_of_range.data() + out_of_range.size() - 4, &bad, 4);
  EXPECT_NE(ply_error(out_of_range).find("does not exist"), std::string::npos);
  EXPECT_THROW(io::read_ply_data("/no/such/file.ply"), io::FileError);
  EXPECT_THROW(io::read_csv("/no/such/file.csv"), io::FileError);
}

/// Inputs from fuzz_dump_readers (docs/safety.md, "Fuzzing") that once hung the reader or, under
/// UBSan, converted an out-of-range double to int.
TEST(DumpReaders, PlyFuzzFindings) {
  // 2^64 - 1 elements without properties hold no bytes: nothing to read, and no endless loop.
  const io::PlyData empty = io::parse_ply_data(
      "ply\nformat binary_little_endian 1.0\nelement junk 18446744073709551615\nend_header\n",
      "junk.ply");
  EXPECT_TRUE(empty.points.empty());
  EXPECT_TRUE(empty.triangles.empty());

  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
      "property double z\nelement face 1\nproperty list CT double vertex_indices\nend_header\n";
  auto face = [&](const std::string& count_type, const std::string& count, double last_index) {
    std::string ply = header;
    ply.replace(ply.find("CT"), 2, count_type);
    const double xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    ply.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
    ply += count;
    const double indices[3] = {0, 1, last_index};
    ply.append(reinterpret_cast<const char*>(indices), sizeof indices);
    return ply;
  };
  EXPECT_EQ(io::parse_ply_data(face("uchar", "\x03", 2), "ok.ply").triangles.size(), 1u);
  EXPECT_NE(ply_error(face("uchar", "\x03", 1e300)).find("does not exist"), std::string::npos);
  EXPECT_NE(ply_error(face("uchar", "\x03", -1e300)).find("does not exist"), std::string::npos);
  EXPECT_NE(ply_error(face("uchar", "\x03", std::nan(""))).find("does not exist"), std::string::npos);
  const float nan_count = std::nanf("");
  EXPECT_NE(ply_error(face("float", std::string(reinterpret_cast<const char*>(&nan_count), 4), 2))
                .find("bad list length"),
            std::string::npos);
}

}  // namespace
}  // namespace solepath::test
