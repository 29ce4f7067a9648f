// libFuzzer target: the whole import stage (io::import_mesh) on a file, for the formats solepath
// accepts through its own readers and through assimp. The first byte picks the extension and the
// reader (STL and PLY both natively and through assimp) and the units (auto, or mm so that the
// ray caster is built too); the rest is the file.
#include "fuzz_common.hpp"
#include "solepath/io/error.hpp"
#include "solepath/io/mesh_import.hpp"

using namespace solepath;

namespace {
struct Format {
  const char* extension;
  io::Reader reader;
};
using io::Reader;
constexpr Format kFormats[] = {{"stl", Reader::native},    {"ply", Reader::native},
                               {"stl", Reader::assimp},    {"ply", Reader::assimp},
                               {"obj", Reader::automatic}, {"off", Reader::automatic},
                               {"glb", Reader::automatic}, {"3mf", Reader::automatic}};
constexpr std::size_t kFormatCount = sizeof kFormats / sizeof kFormats[0];
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const Format& format = kFormats[data[0] % kFormatCount];
  const auto path = fuzz::write_input("import", std::string("mesh.") + format.extension,
                                      {reinterpret_cast<const char*>(data) + 1, size - 1});
  io::ImportOptions options;
  options.reader = format.reader;
  options.units = (data[0] / kFormatCount) % 2 == 0 ? io::Units::automatic : io::Units::mm;
  try {
    const io::ImportedMesh mesh = io::import_mesh(path.string(), options);
    if (mesh.mesh->triangles.empty()) {
      std::fprintf(stderr, "import_mesh returned a mesh without triangles\n");
      std::abort();
    }
  } catch (const io::FileError& e) {
    fuzz::require_one_line(e);
  } catch (const std::runtime_error& e) {
    // Exit 4 in the pipeline: allowed only for the scan library (a point set), never for a mesh.
    if (std::string(e.what()).find("scan") == std::string::npos) fuzz::finding("import_mesh", e);
  } catch (const std::exception& e) {
    fuzz::finding("import_mesh", e);
  }
  return 0;
}
