// Mesh import (assimp + weld + units), the writers, and SHA-256, checked against known answers
// and by reading our own output back.
#include "geometry/shapes.hpp"
#include "solepath/io/error.hpp"
#include "solepath/io/mesh_import.hpp"
#include "solepath/io/sha256.hpp"
#include "solepath/io/writers.hpp"
#include "test_common.hpp"

#include <cstring>
#include <fstream>

namespace solepath::io {
namespace {

using test::write;

TEST(Sha256, KnownVectors) {
  // FIPS 180-4 examples and the empty message.
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  // The portable code, whichever path sha256_hex takes on this CPU.
  EXPECT_EQ(sha256_hex_portable("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex_portable(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, CpuAndPortablePathsAgreeOnEveryPaddingCase) {
  // Lengths 0..200 cross every tail case (one or two padding blocks, several full blocks).
  std::string text;
  for (int n = 0; n <= 200; ++n) {
    EXPECT_EQ(sha256_hex(text), sha256_hex_portable(text)) << "length " << n;
    text.push_back(static_cast<char>((n * 131 + 7) & 0xFF));
  }
}

TEST(FormatNumber, ShortestRoundTripLocaleFree) {
  for (double v : {0.1, 1.0 / 3, -123456.789, 1e-300, 2.2250738585072014e-308, 581.9}) {
    const std::string text = format_number(v);
    EXPECT_EQ(std::stod(text), v) << text;
    EXPECT_EQ(text.find(','), std::string::npos);
  }
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(std::nan("")), "nan");
  EXPECT_EQ(format_number(2.5), "2.5");
}

TEST(CsvWriter, QuotesAndCountsColumns) {
  CsvWriter csv({"a_mm", "b"});
  csv.add(1.5).add(std::string("x,y"));
  csv.end_row();
  EXPECT_EQ(csv.text(), "a_mm,b\n1.5,\"x,y\"\n");
  csv.add(1.0);
  EXPECT_THROW(csv.end_row(), std::logic_error);
}

TEST(Import, BinaryStlIsWeldedAndReadBack) {
  const auto dir = test::scratch_dir("import_stl");
  const geometry::TriMesh prism = test::disk_prism(100, 10, 32);
  write(dir / "prism.stl", stl_binary(prism, "test"));
  ImportOptions options;
  options.units = Units::mm;
  const ImportedMesh imported = import_mesh((dir / "prism.stl").string(), options);
  EXPECT_EQ(imported.mesh->vertices.size(), prism.vertices.size());  // welded, not a soup
  EXPECT_EQ(imported.mesh->triangles.size(), prism.triangles.size());
  EXPECT_EQ(imported.format, "stl");
  // Every triangle comes back with the same corners (float precision of STL) and winding.
  for (std::size_t f = 0; f < prism.triangles.size(); ++f) {
    const auto& a = prism.triangles[f];
    const auto& b = imported.mesh->triangles[f];
    for (int k = 0; k < 3; ++k) {
      ASSERT_NEAR((prism.vertices[a[k]] - imported.mesh->vertices[b[k]]).norm(), 0, 1e-4)
          << "triangle " << f;
    }
  }
  EXPECT_EQ(imported.sha256.size(), 64u);
}

TEST(Import, UnitsAutoScalesMetresAndSaysWhy) {
  const auto dir = test::scratch_dir("import_units");
  geometry::TriMesh prism = test::disk_prism(0.12, 0.01, 16);  // a 240 mm sole written in metres
  write(dir / "metres.stl", stl_binary(prism, "m"));
  const ImportedMesh imported = import_mesh((dir / "metres.stl").string(), {});
  EXPECT_EQ(imported.units, "m");
  EXPECT_DOUBLE_EQ(imported.scale_to_mm, 1000);
  const auto box = [&] {
    Eigen::AlignedBox3d b;
    for (const auto& v : imported.mesh->vertices) b.extend(v);
    return b;
  }();
  EXPECT_NEAR(box.sizes().x(), 240, 1e-3);
  ASSERT_FALSE(imported.warnings.empty());
  EXPECT_NE(imported.warnings.back().find("chose m"), std::string::npos);

  prism = test::disk_prism(20000, 10, 16);  // 40 m: no unit explains it
  write(dir / "huge.stl", stl_binary(prism, "x"));
  try {
    import_mesh((dir / "huge.stl").string(), {});
    FAIL() << "expected FileError";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("40000"), std::string::npos) << e.what();
  }
}

TEST(Import, ObjWithTwoObjectsIsMerged) {
  const auto dir = test::scratch_dir("import_obj");
  // One tetrahedron written as two objects of two faces each: merged and welded, it is closed.
  write(dir / "two.obj",
        "o a\nv 0 0 0\nv 100 0 0\nv 0 100 0\nv 0 0 100\nf 1 3 2\nf 1 2 4\n"
        "o b\nf 1 4 3\nf 2 3 4\n");
  ImportOptions options;
  options.units = Units::mm;
  const ImportedMesh imported = import_mesh((dir / "two.obj").string(), options);
  EXPECT_EQ(imported.mesh->triangles.size(), 4u);
  EXPECT_EQ(imported.mesh->vertices.size(), 4u);
  EXPECT_EQ(imported.checks.parts, 1);
  EXPECT_EQ(imported.checks.holes, 0);
}

TEST(Import, SmallPartsAreDroppedAndCounted) {
  const auto dir = test::scratch_dir("import_debris");
  // A tetrahedron of edge 100 and a speck of edge 1 far from it: the speck goes, with a warning.
  write(dir / "debris.obj",
        "v 0 0 0\nv 100 0 0\nv 0 100 0\nv 0 0 100\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
        "v 500 0 0\nv 501 0 0\nv 500 1 0\nv 500 0 1\nf 5 7 6\nf 5 6 8\nf 5 8 7\nf 6 7 8\n");
  ImportOptions options;
  options.units = Units::mm;
  const ImportedMesh imported = import_mesh((dir / "debris.obj").string(), options);
  EXPECT_EQ(imported.mesh->triangles.size(), 4u);
  EXPECT_EQ(imported.checks.parts, 2);
  EXPECT_EQ(imported.checks.dropped_parts, 1);
  bool warned = false;
  for (const auto& w : imported.warnings) warned = warned || w.find("2 separate parts") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(Import, BadFilesGiveFileErrors) {
  const auto dir = test::scratch_dir("import_bad");
  EXPECT_THROW(import_mesh((dir / "missing.stl").string(), {}), FileError);
  write(dir / "empty.stl", "");
  EXPECT_THROW(import_mesh((dir / "empty.stl").string(), {}), FileError);
  write(dir / "garbage.stl", std::string(50, '\x01'));
  EXPECT_THROW(import_mesh((dir / "garbage.stl").string(), {}), FileError);
  EXPECT_THROW(import_mesh(dir.string(), {}), FileError);
  ImportOptions bad;
  bad.units = static_cast<Units>(9);
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(Ply, MeshReadsBackBitExact) {
  const geometry::TriMesh prism = test::disk_prism(50, 10, 8);
  const std::string ply = ply_mesh(prism);
  const auto header_end = ply.find("end_header\n");
  ASSERT_NE(header_end, std::string::npos);
  EXPECT_NE(ply.find("element vertex 18\n"), std::string::npos);
  EXPECT_NE(ply.find("element face 32\n"), std::string::npos);
  const char* body = ply.data() + header_end + std::strlen("end_header\n");
  for (std::size_t i = 0; i < prism.vertices.size(); ++i) {
    double xyz[3];
    std::memcpy(xyz, body + 24 * i, 24);
    for (int k = 0; k < 3; ++k) ASSERT_EQ(xyz[k], prism.vertices[i][k]);
  }
  const char* faces = body + 24 * prism.vertices.size();
  for (std::size_t f = 0; f < prism.triangles.size(); ++f) {
    ASSERT_EQ(faces[13 * f], 3);
    std::int32_t idx[3];
    std::memcpy(idx, faces + 13 * f + 1, 12);
    for (int k = 0; k < 3; ++k) ASSERT_EQ(idx[k], prism.triangles[f][k]);
  }
  EXPECT_EQ(ply.size(), header_end + 11 + 24 * 18 + 13 * 32);
}

TEST(WriteFileAtomic, CreatesFoldersAndLeavesNoTemporary) {
  const auto dir = test::scratch_dir("atomic");
  write_file_atomic(dir / "a" / "b.txt", "hello");
  std::ifstream in(dir / "a" / "b.txt");
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "hello");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "a")) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1);
  EXPECT_THROW(write_file_atomic("/proc/solepath/x.txt", "x"), FileError);
}

}  // namespace
}  // namespace solepath::io
