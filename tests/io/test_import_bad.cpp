// The bad-input list of issue 3: each file (made here, not stored) run through the CLI as a user
// would must exit 3 with one line on stderr that names the file. Then a small fuzz: truncations
// and corrupted bytes of valid files must end in a FileError or a mesh, never a crash.
#include "pipeline/run_cli.hpp"
#include "solepath/geometry/sample_sole.hpp"
#include "solepath/io/error.hpp"
#include "solepath/io/mesh_import.hpp"
#include "solepath/io/writers.hpp"

#include <cstring>
#include <fstream>
#include <random>

namespace solepath::io {
namespace {

using test::write;

const geometry::TriMesh& small_sole() {
  static const geometry::TriMesh mesh = [] {
    geometry::SampleOptions options;
    options.triangles = 1000;
    return geometry::make_sample_sole(options).mesh;
  }();
  return mesh;
}

std::string u32(std::uint32_t v) {
  std::string b(4, '\0');
  std::memcpy(b.data(), &v, 4);
  return b;
}

/// Runs `solepath run FILE` and checks exit code 3 and a one-line message naming the file.
void expect_refused(const std::filesystem::path& file, const std::string& case_name,
                    const std::string& expected_words) {
  const auto out = test::scratch_dir("bad_input_out_" + case_name);
  const test::CliResult r = test::run_cli(
      "run '" + file.string() + "' -o '" + out.string() + "'", "bad_" + case_name);
  EXPECT_EQ(r.code, 3) << case_name << ": " << r.err;
  EXPECT_EQ(test::count_lines(r.err), 1) << case_name << ": " << r.err;
  EXPECT_EQ(r.err.rfind("import: ", 0), 0u) << case_name << ": " << r.err;
  EXPECT_NE(r.err.find(file.filename().string()), std::string::npos) << case_name << ": " << r.err;
  EXPECT_NE(r.err.find(expected_words), std::string::npos)
      << case_name << ": expected '" << expected_words << "' in: " << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

class BadInput : public ::testing::Test {
 protected:
  // One folder per test: ctest runs the tests of this suite in parallel processes.
  std::filesystem::path dir = test::scratch_dir(
      std::string("bad_input_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
};

TEST_F(BadInput, EmptyFile) {
  write(dir / "empty.stl", "");
  expect_refused(dir / "empty.stl", "empty", "empty");
}

TEST_F(BadInput, TruncatedBinaryStl) {
  const std::string bytes = stl_binary(small_sole(), "sole");
  write(dir / "truncated.stl", bytes.substr(0, bytes.size() / 2 + 17));  // mid-triangle
  expect_refused(dir / "truncated.stl", "truncated", "truncated");
}

TEST_F(BadInput, TriangleCountLargerThanTheFileIsNotAllocated) {
  // 200 million triangles would be 10 GB of floats; the program runs under a 4 GB address-space
  // limit, so reserving from the header would fail with another exit code than 3.
  std::string bytes = stl_binary(small_sole(), "sole").substr(0, 84 + 50 * 10);
  bytes.replace(80, 4, u32(200'000'000));
  write(dir / "huge_count.stl", bytes);
  const auto out = test::scratch_dir("bad_input_out_huge");
  const test::CliResult r = test::run_cli(
      "run '" + (dir / "huge_count.stl").string() + "' -o '" + out.string() + "'",
      "bad_huge_count");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("200000000 triangles"), std::string::npos) << r.err;
  // The same under a hard address-space limit (a subshell, so the limit stays there).
  const std::string limited = "(" + std::string(test::kMemoryLimit) + "'" +
                              std::string(SOLEPATH_BINARY) + "' run '" +
                              (dir / "huge_count.stl").string() + "' -o '" + out.string() +
                              "' 2>/dev/null; exit $?)";
  const int status = std::system(limited.c_str());
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 3);
}

TEST_F(BadInput, NanAndInfiniteCoordinates) {
  std::string bytes = stl_binary(small_sole(), "sole");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(bytes.data() + 84 + 50 * 3 + 12 + 4, &nan, 4);  // triangle 3, first corner's y
  write(dir / "nan.stl", bytes);
  expect_refused(dir / "nan.stl", "nan", "not a finite number");
  write(dir / "inf.ply",
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
        "0 0 0\n100 0 0\n0 inf 0\n3 0 1 2\n");
  expect_refused(dir / "inf.ply", "inf", "not a finite number");
  write(dir / "nan.obj", "v 0 0 0\nv 100 0 0\nv 0 nan 0\nf 1 2 3\n");
  expect_refused(dir / "nan.obj", "nan_obj", "nan.obj");
}

TEST_F(BadInput, RandomBytes) {
  std::mt19937 random(3);
  std::string bytes(4096, '\0');
  for (auto& c : bytes) c = static_cast<char>(random() & 0xFF);
  write(dir / "random.stl", bytes);
  expect_refused(dir / "random.stl", "random", "random.stl");
  write(dir / "random.ply", bytes);
  expect_refused(dir / "random.ply", "random_ply", "not a PLY file");
  write(dir / "random.obj", bytes);
  expect_refused(dir / "random.obj", "random_obj", "random.obj");
}

TEST_F(BadInput, PngRenamedStl) {
  std::string png = "\x89PNG\r\n\x1a\n";
  png += std::string("\0\0\0\rIHDR\0\0\0\x10\0\0\0\x10\x08\x06\0\0\0", 21);
  png += std::string(200, '\x42');
  write(dir / "picture.stl", png);
  expect_refused(dir / "picture.stl", "png", "PNG image");
}

TEST_F(BadInput, PlyDeclaringMoreElementsThanItHas) {
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 1000000\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  write(dir / "more_vertices.ply", header + "0 0 0\n100 0 0\n0 100 0\n3 0 1 2\n");
  expect_refused(dir / "more_vertices.ply", "more_vertices", "declares 1000000 vertex");
  // A count the file could hold, but does not: the data ends early.
  write(dir / "short.ply",
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
        "0 0 0\n100 0 0\n0 100 0\n3 0 1 2\n3 0 2 1\n");
  expect_refused(dir / "short.ply", "short", "ends in face 2 of 4");
}

TEST_F(BadInput, ObjFaceIndexOutOfRange) {
  write(dir / "bad_index.obj", "v 0 0 0\nv 100 0 0\nv 0 100 0\nf 1 2 99\n");
  expect_refused(dir / "bad_index.obj", "bad_index", "bad_index.obj");
}

TEST_F(BadInput, FolderOrMissingPath) {
  std::filesystem::create_directories(dir / "folder.stl");
  expect_refused(dir / "folder.stl", "folder", "is a directory");
  expect_refused(dir / "missing.stl", "missing", "no such file");
}

TEST_F(BadInput, AllFacesDegenerate) {
  geometry::TriMesh flat;
  flat.vertices = {{0, 0, 0}, {100, 0, 0}, {200, 0, 0}, {0, 100, 0}};
  flat.triangles = {{0, 1, 2}, {0, 0, 3}, {3, 3, 3}};  // collinear, repeated corners
  write(dir / "degenerate.stl", stl_binary(flat, "degenerate"));
  expect_refused(dir / "degenerate.stl", "degenerate", "all 3 faces are degenerate");
}

TEST_F(BadInput, PairOfSoles) {
  geometry::TriMesh pair = small_sole();
  const std::size_t n = pair.vertices.size();
  for (std::size_t i = 0; i < n; ++i) pair.vertices.push_back(pair.vertices[i] + Eigen::Vector3d(0, 150, 0));
  const std::size_t faces = pair.triangles.size();
  for (std::size_t f = 0; f < faces; ++f) {
    pair.triangles.push_back(pair.triangles[f] + Eigen::Vector3i::Constant(static_cast<int>(n)));
  }
  write(dir / "pair.stl", stl_binary(pair, "pair"));
  expect_refused(dir / "pair.stl", "pair", "2 parts of similar size - a pair of soles? split the file");
}

/// Every prefix (at a stride) and seeded byte corruptions of valid STL, PLY and OBJ files: the
/// import ends in a mesh or a FileError, never another exception or a crash.
TEST(ImportFuzz, TruncationsAndCorruptionsEndInFileErrorOrMesh) {
  const auto dir = test::scratch_dir("import_fuzz");
  const geometry::TriMesh& m = small_sole();
  std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex " +
                    std::to_string(m.vertices.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                    std::to_string(m.triangles.size()) +
                    "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : m.vertices) {
    for (int k = 0; k < 3; ++k) {
      const auto f = static_cast<float>(v[k]);
      ply.append(reinterpret_cast<const char*>(&f), 4);
    }
  }
  for (const auto& t : m.triangles) {
    ply += '\3';
    ply.append(reinterpret_cast<const char*>(t.data()), 12);
  }
  std::string obj;
  for (const auto& v : m.vertices) {
    obj += "v " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
  }
  for (const auto& t : m.triangles) {
    obj += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
           std::to_string(t[2] + 1) + "\n";
  }
  const std::vector<std::pair<std::string, std::string>> files = {
      {"fuzz.stl", stl_binary(m, "fuzz")}, {"fuzz.ply", ply}, {"fuzz.obj", obj}};
  std::mt19937 random(11);
  int meshes = 0, errors = 0;
  ImportOptions options;
  options.units = Units::mm;
  for (const auto& [name, bytes] : files) {
    std::vector<std::string> variants;
    for (std::size_t cut = 0; cut < bytes.size(); cut += bytes.size() / 40 + 1) {
      variants.push_back(bytes.substr(0, cut));
    }
    for (int trial = 0; trial < 40; ++trial) {
      std::string corrupt = bytes;
      for (int k = 0; k < 8; ++k) corrupt[random() % corrupt.size()] = static_cast<char>(random());
      variants.push_back(corrupt);
    }
    for (std::size_t i = 0; i < variants.size(); ++i) {
      write(dir / name, variants[i]);
      try {
        const ImportedMesh imported = import_mesh((dir / name).string(), options);
        EXPECT_FALSE(imported.mesh->triangles.empty());
        ++meshes;
      } catch (const FileError& e) {
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
        ++errors;
      } catch (const std::exception& e) {
        ADD_FAILURE() << name << " variant " << i << ": " << typeid(e).name() << ": " << e.what();
      }
    }
  }
  EXPECT_GT(errors, 0);
  EXPECT_GT(meshes, 0);
}

}  // namespace
}  // namespace solepath::io
