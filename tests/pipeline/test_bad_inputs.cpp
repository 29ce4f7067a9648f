// The bad-input corpus of issue 10 (tests/bad_inputs/README.md): every file is made here, in a
// scratch folder, and run through the command line as a user would. Each case must end with its
// documented exit code (DESIGN.md: 2 config or robot content, 3 unusable file, 4 valid input the
// pipeline cannot serve), one line naming the problem (and the key or the file) as the last line
// on stderr, no crash, no file in OUT/programs/, no temporary left behind, within seconds (a
// `timeout 60` around every run; no timing assertion).
#include "pipeline/run_cli.hpp"
#include "solepath/geometry/sample_sole.hpp"
#include "solepath/io/writers.hpp"

#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <regex>
#include <vector>

namespace solepath::test {
namespace {

namespace fs = std::filesystem;

// ---- running ----------------------------------------------------------------------------------

/// run_cli with hard limits: `timeout` stops a run that hangs (exit 124) and the address-space
/// limit one that allocates without bound, so a regression shows as a failure, not as a stuck
/// test suite or a machine out of memory.
CliResult run_limited(const std::string& args, const std::string& name, int seconds = 60) {
  return run_shell("(" + std::string(kMemoryLimit) + "exec timeout -k 5 " +
                       std::to_string(seconds) + " '" + SOLEPATH_BINARY + "' " + args + ")",
                   name);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// Progress lines of the stages that ran ("extract_rim: 12.3 ms"); everything else on stderr is a
/// message the user has to read.
bool is_progress_line(const std::string& line) {
  static const std::regex progress(R"(^[a-z_]+: [0-9]+\.[0-9] ms$)");
  return std::regex_match(line, progress);
}

/// Files anywhere under `dir` whose name marks a temporary of write_file_atomic (NAME.tmp-PID).
std::vector<std::string> temporaries_under(const fs::path& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return found;
  for (const auto& entry : fs::recursive_directory_iterator(dir, ec)) {
    if (entry.path().filename().string().find(".tmp-") != std::string::npos) {
      found.push_back(entry.path().string());
    }
  }
  return found;
}

// ---- the cases --------------------------------------------------------------------------------

struct Case {
  std::string name;
  std::string args;                 ///< command line after the executable; OUT is appended
  int code = 0;                     ///< documented exit code
  std::string prefix;               ///< the error line starts with this ("import: ", ...)
  std::vector<std::string> words;   ///< each must appear in the error line
  int seconds = 60;                 ///< the run is stopped after this long
};

/// Runs one case and checks everything the issue asks of a failure.
void expect_safe_failure(const Case& c, const fs::path& out) {
  SCOPED_TRACE("case " + c.name + ": solepath " + c.args);
  // A case that names its own output folder (the folder is the bad input) keeps it.
  const bool own_out = c.args.find(" -o ") != std::string::npos;
  const CliResult r = run_limited(own_out ? c.args : c.args + " -o '" + out.string() + "'",
                                  "corpus_" + c.name, c.seconds);
  EXPECT_NE(r.code, 124) << "timed out after " << c.seconds << " s";
  EXPECT_GE(r.code, 0) << "killed by a signal (a crash)";
  EXPECT_LT(r.code, 128) << "died of a signal (a crash)";
  EXPECT_EQ(r.code, c.code) << r.err;
  EXPECT_TRUE(r.out.empty()) << "stdout: " << r.out;
  const std::vector<std::string> lines = lines_of(r.err);
  std::vector<std::string> messages;
  for (const auto& line : lines) {
    if (!is_progress_line(line)) messages.push_back(line);
  }
  ASSERT_EQ(messages.size(), 1u) << "expected one message line, stderr:\n" << r.err;
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back(), messages.front()) << "the message is not the last line";
  const std::string& message = messages.front();
  EXPECT_EQ(message.rfind(c.prefix, 0), 0u) << "expected prefix '" << c.prefix << "': " << message;
  for (const auto& word : c.words) {
    EXPECT_NE(message.find(word), std::string::npos) << "'" << word << "' not in: " << message;
  }
  std::error_code ec;
  EXPECT_TRUE(!fs::exists(out / "programs", ec) || fs::is_empty(out / "programs", ec))
      << "files left in " << (out / "programs");
  EXPECT_TRUE(temporaries_under(out).empty()) << temporaries_under(out).front();
}

std::string u32(std::uint32_t v) {
  std::string b(4, '\0');
  std::memcpy(b.data(), &v, 4);
  return b;
}

geometry::TriMesh sample_mesh(double length_mm, int triangles) {
  geometry::SampleOptions options;
  options.shape = "classic";
  options.length_mm = length_mm;
  options.triangles = triangles;
  return geometry::make_sample_sole(options).mesh;
}

// The job every mesh case runs with: the paper's cell at a coarse spacing (few points, fast),
// written out here so the corpus does not depend on the samples' job files.
constexpr const char* kJob = R"(robot: paper2014
orient:
  up: "+z"
  toe: "+x"
extract_rim:
  inset_mm: 5
resample:
  spacing_mm: 8
frames:
  spin: fixed
trajectory:
  speed_mm_s: 40
cell:
  part_pose: [300, 0, 200, 90, 0, 0]
)";

// A robot file as users write one (the paper's arm, docs/robots.md), for the robot cases.
std::string robot_yaml(const std::string& lower_deg) {
  return "name: my_arm\nvendor: \"\"\nopw: {a1: 150, a2: -60, b: 0, c1: 300, c2: 260, c3: 260, "
         "c4: 195}\noffsets_deg: [0, 0, -90, 0, 0, 0]\nsigns: [1, 1, 1, 1, 1, 1]\nlower_deg: " +
         lower_deg +
         "\nupper_deg: [170, 120, 150, 185, 120, 350]\nmax_speed_deg_s: [250, 250, 250, 400, 400, "
         "600]\nmax_accel_deg_s2: [1000, 1000, 1000, 2000, 2000, 3000]\n";
}

/// Writes the corpus into `dir` and returns its cases. `good` is the valid sole and job the
/// cases start from (a control case checks that they run).
std::vector<Case> make_corpus(const fs::path& dir) {
  const auto q = [&](const std::string& file) { return "'" + (dir / file).string() + "'"; };
  const geometry::TriMesh sole = sample_mesh(0, 2000);
  const std::string stl = io::stl_binary(sole, "corpus sole");
  write(dir / "sole.stl", stl);
  write(dir / "job.yaml", kJob);
  const std::string job = " -c " + q("job.yaml");
  const std::string base = "run " + q("sole.stl") + job;
  std::vector<Case> cases;
  auto mesh_case = [&](const std::string& name, const std::string& file, int code,
                       const std::string& prefix, std::vector<std::string> words) {
    cases.push_back({name, "run " + q(file) + job, code, prefix, std::move(words)});
  };

  // -- issue 3's bad-input list: exit 3, the file named ---------------------------------------
  write(dir / "empty.stl", "");
  mesh_case("empty_file", "empty.stl", 3, "import: ", {"empty.stl", "empty"});
  write(dir / "truncated.stl", stl.substr(0, stl.size() / 2 + 17));  // mid-triangle
  mesh_case("truncated_stl", "truncated.stl", 3, "import: ", {"truncated.stl", "truncated"});
  {
    // 200 million triangles claimed, ten present: must be refused, not allocated (10 GB).
    std::string bytes = stl.substr(0, 84 + 50 * 10);
    bytes.replace(80, 4, u32(200'000'000));
    write(dir / "huge_count.stl", bytes);
    mesh_case("triangle_count_too_large", "huge_count.stl", 3, "import: ",
              {"huge_count.stl", "200000000"});
  }
  {
    std::string bytes = stl;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(bytes.data() + 84 + 50 * 3 + 12 + 4, &nan, 4);  // triangle 3, first corner's y
    write(dir / "nan.stl", bytes);
    mesh_case("nan_coordinate", "nan.stl", 3, "import: ", {"nan.stl", "not a finite number"});
    write(dir / "inf.ply",
          "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
          "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
          "0 0 0\n100 0 0\n0 inf 0\n3 0 1 2\n");
    mesh_case("infinite_coordinate", "inf.ply", 3, "import: ", {"inf.ply", "not a finite number"});
  }
  {
    std::mt19937 random(10);
    std::string bytes(4096, '\0');
    for (auto& c : bytes) c = static_cast<char>(random() & 0xFF);
    for (const char* ext : {"stl", "ply", "obj"}) {
      const std::string file = std::string("random.") + ext;
      write(dir / file, bytes);
      mesh_case(std::string("random_bytes_") + ext, file, 3, "import: ", {file});
    }
  }
  {
    std::string png = "\x89PNG\r\n\x1a\n";
    png += std::string("\0\0\0\rIHDR\0\0\0\x10\0\0\0\x10\x08\x06\0\0\0", 21);
    png += std::string(200, '\x42');
    write(dir / "picture.stl", png);
    mesh_case("png_renamed_stl", "picture.stl", 3, "import: ", {"picture.stl", "PNG"});
  }
  write(dir / "more_vertices.ply",
        "ply\nformat ascii 1.0\nelement vertex 1000000\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
        "0 0 0\n100 0 0\n0 100 0\n3 0 1 2\n");
  mesh_case("ply_more_elements_than_present", "more_vertices.ply", 3, "import: ",
            {"more_vertices.ply", "1000000"});
  write(dir / "bad_index.obj", "v 0 0 0\nv 100 0 0\nv 0 100 0\nf 1 2 99\n");
  mesh_case("obj_index_out_of_range", "bad_index.obj", 3, "import: ", {"bad_index.obj", "index"});
  fs::create_directories(dir / "folder.stl");
  mesh_case("mesh_is_a_folder", "folder.stl", 3, "import: ", {"folder.stl", "directory"});
  mesh_case("mesh_missing", "missing.stl", 3, "import: ", {"missing.stl", "no such file"});
  {
    geometry::TriMesh flat;
    flat.vertices = {{0, 0, 0}, {100, 0, 0}, {200, 0, 0}, {0, 100, 0}};
    flat.triangles = {{0, 1, 2}, {0, 0, 3}, {3, 3, 3}};  // collinear, repeated corners
    write(dir / "degenerate.stl", io::stl_binary(flat, "degenerate"));
    mesh_case("all_faces_degenerate", "degenerate.stl", 3, "import: ",
              {"degenerate.stl", "degenerate"});
  }
  {
    geometry::TriMesh pair = sole;
    const auto n = static_cast<int>(pair.vertices.size());
    for (int i = 0; i < n; ++i) pair.vertices.push_back(pair.vertices[i] + Eigen::Vector3d(0, 150, 0));
    const std::size_t faces = pair.triangles.size();
    for (std::size_t f = 0; f < faces; ++f) {
      pair.triangles.push_back(pair.triangles[f] + Eigen::Vector3i::Constant(n));
    }
    write(dir / "pair.stl", io::stl_binary(pair, "pair"));
    mesh_case("pair_of_soles", "pair.stl", 3, "import: ", {"pair.stl", "pair of soles"});
  }

  // -- meshes that are files, but no sole this pipeline can serve: exit 4 ----------------------
  {
    // An open trough (half a tube, 250 mm long): a surface with no closed outline anywhere.
    geometry::TriMesh trough;
    constexpr int along = 20, around = 24;
    for (int i = 0; i <= along; ++i) {
      for (int j = 0; j <= around; ++j) {
        const double a = std::numbers::pi * j / around;
        trough.vertices.emplace_back(250.0 * i / along, 45 * std::cos(a), -45 * std::sin(a));
      }
    }
    for (int i = 0; i < along; ++i) {
      for (int j = 0; j < around; ++j) {
        const int a = i * (around + 1) + j, b = a + 1, c = a + around + 1, d = c + 1;
        trough.triangles.emplace_back(a, c, b);
        trough.triangles.emplace_back(b, c, d);
      }
    }
    write(dir / "trough.stl", io::stl_binary(trough, "open trough"));
    mesh_case("open_mesh_without_rim", "trough.stl", 4, "extract_rim: ", {"no closed outline"});
  }
  {
    // A sole 400 mm long (the longest a sole may be) on the Staubli TX40 where a 270 mm sole is
    // reachable (the control case below): the toe and heel lie beyond the arm's reach.
    write(dir / "long_sole.stl", io::stl_binary(sample_mesh(400, 3000), "long sole"));
    // (The default 150 mm gun lengthens the arm's reach: the sole lies further out than the
    // control's 370 mm.)
    const std::string cell = " --robot staubli_tx40 --set 'cell.part_pose=[520, 0, 130, 90, 0, 0]'";
    cases.push_back({"sole_too_large_for_the_robot", "run " + q("long_sole.stl") + job + cell, 4,
                     "ik: ", {"out of reach"}});
  }
  {
    // Units no sole explains: 1033 units long is no sole in mm, cm, m or inches.
    geometry::TriMesh big = sole;
    for (auto& v : big.vertices) v *= 4;
    write(dir / "no_unit.stl", io::stl_binary(big, "no unit"));
    mesh_case("units_no_size_explains", "no_unit.stl", 3, "import: ",
              {"no_unit.stl", "no unit explains"});
    cases.push_back({"units_unknown_name", base + " --set import.units=furlong", 2, "config: ",
                     {"import.units", "furlong"}});
    // A sole in mm declared in inches is 6.6 m long: a valid file no robot reaches.
    cases.push_back({"units_declared_wrong", base + " --set import.units=in", 4, "ik: ",
                     {"out of reach"}});
  }

  // -- job files: exit 2 for content (naming the key), 3 for a file that cannot be read ---------
  write(dir / "syntax.yaml", "resample:\n  spacing_mm: [1\n");
  cases.push_back({"job_syntax_error", "run " + q("sole.stl") + " -c " + q("syntax.yaml"), 2,
                   "config: ", {"syntax.yaml", "syntax error", "line"}});
  write(dir / "syntax.json", "{\"resample\": {\"spacing_mm\": 3,}}");
  cases.push_back({"job_json_syntax_error", "run " + q("sole.stl") + " -c " + q("syntax.json"), 2,
                   "config: ", {"syntax.json", "syntax error"}});
  {
    std::mt19937 random(7);
    std::string bytes(3000, '\0');
    for (auto& c : bytes) c = static_cast<char>(random() & 0xFF);
    write(dir / "random_job.yaml", bytes);
    cases.push_back({"job_random_bytes", "run " + q("sole.stl") + " -c " + q("random_job.yaml"),
                     2, "config: ", {"random_job.yaml"}});
  }
  write(dir / "list.yaml", "- resample\n- frames\n");
  cases.push_back({"job_not_a_mapping", "run " + q("sole.stl") + " -c " + q("list.yaml"), 2,
                   "config: ", {"list.yaml", "mapping"}});
  write(dir / "wrong_type.yaml", std::string(kJob) + "export:\n  force: maybe\n");
  cases.push_back({"option_wrong_type", "run " + q("sole.stl") + " -c " + q("wrong_type.yaml"), 2,
                   "config: ", {"export.force", "true or false"}});
  cases.push_back({"option_wrong_type_set", base + " --set resample.spacing_mm=wide", 2,
                   "config: ", {"resample.spacing_mm", "number"}});
  write(dir / "unknown.yaml", std::string(kJob) + "frames_typo:\n  lead_deg: 3\n");
  cases.push_back({"unknown_section", "run " + q("sole.stl") + " -c " + q("unknown.yaml"), 2,
                   "config: ", {"unknown key", "frames_typo"}});
  cases.push_back({"unknown_option", base + " --set extract_rim.insert_mm=5", 2, "config: ",
                   {"unknown key", "extract_rim.insert_mm"}});
  cases.push_back({"negative_spacing", base + " --set resample.spacing_mm=-2", 2, "config: ",
                   {"resample.spacing_mm", "-2"}});
  cases.push_back({"zero_max_step", base + " --set ik.max_step_deg=0", 2, "config: ",
                   {"ik.max_step_deg"}});
  cases.push_back({"set_without_value", base + " --set resample.spacing_mm", 2, "config: ",
                   {"resample.spacing_mm", "STAGE.KEY=VALUE"}});
  cases.push_back({"job_missing", "run " + q("sole.stl") + " -c " + q("no_such_job.yaml"), 3,
                   "config: ", {"no_such_job.yaml"}});
  cases.push_back({"inset_larger_than_the_sole", base + " --set extract_rim.inset_mm=200", 4,
                   "extract_rim: ", {"inset_mm", "200"}});
  // extract_rim.method boundary is for open patches; the corpus's sole is closed.
  cases.push_back({"boundary_of_a_closed_mesh", base + " --set extract_rim.method=boundary", 4,
                   "extract_rim: ", {"no boundary loop", "closed mesh", "outline"}});

  // -- robot files ---------------------------------------------------------------------------
  write(dir / "limits.yaml", robot_yaml("[-170, 130, -150, -185, -120, -350]"));  // j2: 130 > 120
  cases.push_back({"robot_inconsistent_limits", base + " --robot " + q("limits.yaml"), 2,
                   "robot: ", {"limits.yaml", "lower_deg[1]", "upper_deg[1]"}});
  write(dir / "robot_syntax.yaml", "name: x\nopw: {a1: 1\n");
  cases.push_back({"robot_syntax_error", base + " --robot " + q("robot_syntax.yaml"), 2, "robot: ",
                   {"robot_syntax.yaml", "YAML"}});
  write(dir / "robot_unknown.yaml", robot_yaml("[-170, -120, -150, -185, -120, -350]") +
                                        "payload_kg: 3\n");
  cases.push_back({"robot_unknown_key", base + " --robot " + q("robot_unknown.yaml"), 2, "robot: ",
                   {"robot_unknown.yaml", "payload_kg"}});
  cases.push_back({"robot_file_missing", base + " --robot " + q("no_such_robot.yaml"), 3,
                   "robot: ", {"no_such_robot.yaml"}});
  cases.push_back({"robot_preset_unknown", base + " --robot no_such_preset", 3, "robot: ",
                   {"no_such_preset"}});

  // -- the output folder -----------------------------------------------------------------------
  write(dir / "a_file", "not a folder");
  cases.push_back({"output_folder_below_a_file", base + " -o " + q("a_file/out"), 3, "run: ",
                   {"a_file/out", "cannot create the output folder"}});
  return cases;
}

// ---- tests ------------------------------------------------------------------------------------

class BadInputs : public ::testing::Test {
 protected:
  // One folder per test: ctest runs the tests of this fixture in parallel processes, and a
  // shared folder would be wiped by one while another reads it.
  fs::path dir = scratch_dir(std::string("bad_inputs_corpus_") +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
};

/// The control: the corpus's sole and job run cleanly, and the 270 mm sole fits the TX40 cell
/// that the 400 mm sole is too large for. Without this the failures below could have any cause.
TEST_F(BadInputs, TheCorpusStartsFromARunThatWorks) {
  make_corpus(dir);
  const std::string job = " -c '" + (dir / "job.yaml").string() + "'";
  for (const std::string& extra :
       {std::string(), std::string(" --robot staubli_tx40 --set 'cell.part_pose=[370, 0, 130, 90, "
                                   "0, 0]'")}) {
    const auto out = scratch_dir("bad_inputs_control");
    const CliResult r = run_limited("run '" + (dir / "sole.stl").string() + "'" + job + extra +
                                        " -o '" + out.string() + "'",
                                    "corpus_control");
    ASSERT_EQ(r.code, 0) << extra << ": " << r.err;
    EXPECT_FALSE(fs::is_empty(out / "programs")) << extra;
  }
}

/// One test runs them all (issue 10, Deliver 1).
TEST_F(BadInputs, EveryCaseFailsSafelyWithItsExitCodeAndOneLine) {
  const std::vector<Case> cases = make_corpus(dir);
  ASSERT_GE(cases.size(), 30u);
  for (const Case& c : cases) expect_safe_failure(c, scratch_dir("bad_inputs_out"));
  RecordProperty("cases", static_cast<int>(cases.size()));
}

/// Inputs found by fuzzing and by hand that broke a reader once, stored small in
/// tests/bad_inputs/regressions/ and listed with their expectations in cases.txt there.
TEST_F(BadInputs, StoredRegressionInputs) {
  const fs::path folder = source_dir() / "tests/bad_inputs/regressions";
  const std::string manifest = read_file(folder / "cases.txt");
  ASSERT_FALSE(manifest.empty()) << "no " << (folder / "cases.txt");
  write(dir / "job.yaml", kJob);
  write(dir / "sole.stl", io::stl_binary(sample_mesh(0, 2000), "corpus sole"));
  int count = 0;
  for (const std::string& line : lines_of(manifest)) {
    if (line.empty() || line[0] == '#') continue;
    // file | role (mesh, mesh_assimp, job, robot) | exit code | prefix | words separated by ';'
    std::vector<std::string> fields;
    std::istringstream row(line);
    for (std::string field; std::getline(row, field, '|');) {
      const auto first = field.find_first_not_of(' '), last = field.find_last_not_of(' ');
      fields.push_back(first == std::string::npos ? "" : field.substr(first, last - first + 1));
    }
    ASSERT_EQ(fields.size(), 5u) << line;
    const std::string file = "'" + (folder / fields[0]).string() + "'";
    const std::string job = " -c '" + (dir / "job.yaml").string() + "'";
    const std::string sole = "'" + (dir / "sole.stl").string() + "'";
    Case c;
    c.name = "regression_" + std::to_string(count++);
    if (fields[1] == "mesh") c.args = "run " + file + job;
    else if (fields[1] == "mesh_assimp") c.args = "run " + file + job + " --set import.reader=assimp";
    else if (fields[1] == "job") c.args = "run " + sole + " -c " + file;
    else if (fields[1] == "robot") c.args = "run " + sole + job + " --robot " + file;
    else FAIL() << "unknown role '" << fields[1] << "' in: " << line;
    c.code = std::stoi(fields[2]);
    c.prefix = fields[3] + " ";
    std::istringstream words(fields[4]);
    for (std::string word; std::getline(words, word, ';');) {
      if (!word.empty()) c.words.push_back(word);
    }
    expect_safe_failure(c, scratch_dir("bad_inputs_regression_out"));
  }
  EXPECT_GT(count, 0);
}

/// Job values the configuration refuses before any stage runs: a job path that is a folder, a
/// spacing or point count that would plan hundreds of millions of points (hours and gigabytes),
/// and a tool value checked in another section, named by the key the user wrote.
TEST_F(BadInputs, JobFolderHugePathsAndCopiedToolKeysAreRefusedUpFront) {
  write(dir / "job.yaml", kJob);
  write(dir / "sole.stl", io::stl_binary(sample_mesh(0, 2000), "corpus sole"));
  const std::string base =
      "run '" + (dir / "sole.stl").string() + "' -c '" + (dir / "job.yaml").string() + "'";
  fs::create_directories(dir / "job_folder.yaml");
  const std::vector<Case> cases = {
      // A folder is not a job (not an empty one run on defaults).
      {"job_is_a_folder", "run '" + (dir / "sole.stl").string() + "' -c '" +
                              (dir / "job_folder.yaml").string() + "'",
       3, "config: ", {"job_folder.yaml"}},
      // resample.spacing_mm has a lower bound and resample.points an upper one.
      {"spacing_absurdly_small", base + " --set resample.spacing_mm=0.000001", 2, "config: ",
       {"resample.spacing_mm"}, 20},
      {"points_absurdly_many", base + " --set resample.spacing_mm=0 --set resample.points=100000000",
       2, "config: ", {"resample.points"}, 20},
      // tool.standoff_mm is validated as the frames stage's option, but the message names the
      // key the user wrote.
      {"standoff_named_by_its_key", base + " --set tool.standoff_mm=-1", 2, "config: ",
       {"tool.standoff_mm"}},
  };
  for (const Case& c : cases) expect_safe_failure(c, scratch_dir("bad_inputs_job_values_out"));
}

}  // namespace
}  // namespace solepath::test
