// Import of a 1,000,000-triangle binary STL (issue 3, Performance): our reader and welder against
// assimp with aiProcess_JoinIdenticalVertices on the same file, side by side in one run, plus the
// peak memory of our import measured in a child process (so assimp's run does not count).
//   bench_import --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Target: native read+weld <= 0.15 x assimp; peak memory <= 3 x the file size.
#include "readers.hpp"
#include "solepath/geometry/sample_sole.hpp"
#include "solepath/io/mesh_import.hpp"
#include "solepath/io/writers.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <benchmark/benchmark.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

/// The file, written once per process: the paper sample at 1,000,000 triangles.
const fs::path& stl_file() {
  static const fs::path path = [] {
    const fs::path file = fs::temp_directory_path() / "solepath_bench_1M.stl";
    solepath::geometry::SampleOptions options;
    options.triangles = 1'000'000;
    const auto sole = solepath::geometry::make_sample_sole(options);
    std::ofstream(file, std::ios::binary) << solepath::io::stl_binary(sole.mesh, "bench");
    return file;
  }();
  return path;
}

void BM_NativeReadWeld(benchmark::State& state) {
  const std::string path = stl_file().string();
  std::size_t vertices = 0;
  for (auto _ : state) {
    const solepath::io::detail::MappedFile file(path);
    const auto raw = solepath::io::detail::read_stl(file.bytes(), path);
    vertices = raw.mesh.vertices.size();
    benchmark::DoNotOptimize(raw.mesh.triangles.data());
  }
  state.counters["vertices"] = static_cast<double>(vertices);
}

void BM_NativeReadWeldCheck(benchmark::State& state) {
  const std::string path = stl_file().string();
  for (auto _ : state) {
    const solepath::io::detail::MappedFile file(path);
    auto raw = solepath::io::detail::read_stl(file.bytes(), path);
    solepath::io::detail::check_mesh(raw.mesh, path);
    benchmark::DoNotOptimize(raw.mesh.triangles.data());
  }
}

void BM_AssimpJoinIdenticalVertices(benchmark::State& state) {
  const std::string path = stl_file().string();
  std::size_t vertices = 0;
  for (auto _ : state) {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path, aiProcess_JoinIdenticalVertices);
    if (!scene || scene->mNumMeshes == 0) {
      state.SkipWithError("assimp could not read the file");
      return;
    }
    vertices = scene->mMeshes[0]->mNumVertices;
    benchmark::DoNotOptimize(scene);
  }
  state.counters["vertices"] = static_cast<double>(vertices);
}

/// The whole stage as the pipeline runs it (SHA-256, checks, units, Embree BVH), for reference.
void BM_ImportStage(benchmark::State& state) {
  const std::string path = stl_file().string();
  solepath::io::ImportOptions options;
  options.units = io::Units::mm;
  for (auto _ : state) {
    const auto imported = solepath::io::import_mesh(path, options);
    benchmark::DoNotOptimize(imported.mesh.get());
  }
}

long status_kb(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(field, 0) == 0) return std::stol(line.substr(std::strlen(field)));
  }
  return -1;
}

/// Peak resident memory of read+weld+checks, in a child process: the peak is reset
/// (/proc/self/clear_refs, "5"), then VmHWM minus the resident size before is the import's own.
void BM_NativePeakMemory(benchmark::State& state) {
  const std::string path = stl_file().string();
  const double file_mb = static_cast<double>(fs::file_size(stl_file())) / (1 << 20);
  double peak_mb = 0;
  for (auto _ : state) {
    int pipe_fd[2];
    if (pipe(pipe_fd) != 0) {
      state.SkipWithError("pipe failed");
      return;
    }
    const pid_t child = fork();
    if (child == 0) {
      close(pipe_fd[0]);
      std::ofstream("/proc/self/clear_refs") << "5";
      const long before = status_kb("VmRSS:");
      {
        const solepath::io::detail::MappedFile file(path);
        auto raw = solepath::io::detail::read_stl(file.bytes(), path);
        solepath::io::detail::check_mesh(raw.mesh, path);
      }
      const long peak = status_kb("VmHWM:") - before;
      (void)!write(pipe_fd[1], &peak, sizeof peak);
      _exit(0);
    }
    close(pipe_fd[1]);
    long peak_kb = 0;
    (void)!read(pipe_fd[0], &peak_kb, sizeof peak_kb);
    close(pipe_fd[0]);
    waitpid(child, nullptr, 0);
    peak_mb = static_cast<double>(peak_kb) / 1024;
  }
  state.counters["file_MB"] = file_mb;
  state.counters["peak_MB"] = peak_mb;
  state.counters["peak_over_file"] = peak_mb / file_mb;
}

}  // namespace

BENCHMARK(BM_NativeReadWeld)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NativeReadWeldCheck)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AssimpJoinIdenticalVertices)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ImportStage)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NativePeakMemory)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
