// libFuzzer target: import_mesh on point-cloud scans, the path through libsolepath_scan (PCL).
// The first byte picks the format - PCD, PLY (a point set when it has no face element), XYZ or
// CSV - and the units (auto, or mm); the rest is the file. The 1e301-coordinate PLY that aborted
// in PCL's kd-tree and the PCD whose header claimed 10^9 points (issue 17) came from such inputs.
#include "fuzz_common.hpp"
#include "solepath/io/error.hpp"
#include "solepath/io/mesh_import.hpp"

using namespace solepath;

namespace {
constexpr const char* kExtensions[] = {"pcd", "ply", "xyz", "csv"};
constexpr std::size_t kExtensionCount = sizeof kExtensions / sizeof kExtensions[0];
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const char* extension = kExtensions[data[0] % kExtensionCount];
  const auto path = fuzz::write_input("scan", std::string("scan.") + extension,
                                      {reinterpret_cast<const char*>(data) + 1, size - 1});
  io::ImportOptions options;
  options.units = (data[0] / kExtensionCount) % 2 == 0 ? io::Units::automatic : io::Units::mm;
  try {
    const io::ImportedMesh mesh = io::import_mesh(path.string(), options);
    if (mesh.mesh->triangles.empty()) {
      std::fprintf(stderr, "import_mesh returned a scan surface without triangles\n");
      std::abort();
    }
  } catch (const io::FileError& e) {
    fuzz::require_one_line(e);
  } catch (const std::runtime_error& e) {
    // Exit 4 (the scan library could not serve a valid cloud) is allowed, in one line.
    fuzz::require_one_line(e);
  } catch (const std::exception& e) {
    fuzz::finding("import_mesh (scan)", e);
  }
  return 0;
}
