// The orient stage (docs/stages/orient.md).
#include "stage.hpp"

#include "saved_state.hpp"

namespace solepath::pipeline {

namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;
using namespace state;

class OrientStage final : public Stage {
 public:
  std::string_view name() const override { return names::kOrient; }
  std::vector<std::string_view> sections() const override { return {names::kOrientSection}; }

  void run(ChainState& state) const override {
    state.frame = geometry::orient(*state.imported.mesh, state.config.orient);
  }

  Json report(ChainState& state, const fs::path&) const override {
    const geometry::SoleFrame& f = state.frame;
    Json summary;

    // The evidence is measured for the frame whichever way it was chosen, so a configured
    // axis the mesh contradicts shows up in the report.
    const geometry::OrientEvidence e = geometry::orient_evidence(*state.imported.mesh, f);
    state.report[names::kOrientSection] = {{"up_mesh", vec(f.T_mesh_sole.linear().col(2))},
                                           {"toe_mesh", vec(f.T_mesh_sole.linear().col(0))},
                                           {"up", state.config.orient.up},
                                           {"toe", state.config.orient.toe},
                                           {"method", f.method},
                                           {"confidence", f.confidence},
                                           {"T_mesh_sole", pose_json(f.T_mesh_sole)},
                                           {"evidence",
                                            {{"flat_up", e.flat_up},
                                             {"flat_down", e.flat_down},
                                             {"width_toe_mm", e.width_toe_mm},
                                             {"width_heel_mm", e.width_heel_mm},
                                             {"thickness_ratio", e.thickness_ratio},
                                             {"length_ratio", e.length_ratio},
                                             {"up_confidence", e.up_confidence},
                                             {"toe_confidence", e.toe_confidence}}},
                                           {"reason", e.reason}};
    summary = state.report[names::kOrientSection];
    return summary;
  }

  bool save(const ChainState& chain, Json& state, const fs::path&) const override {
    const geometry::SoleFrame& f = chain.frame;

    state = {{"T_mesh_sole", transform_json(f.T_mesh_sole)},
             {"method", f.method},
             {"confidence", number(f.confidence)}};
    return true;
  }

  void load(const fs::path& dir, const Json& state, ChainState& chain) const override {
    geometry::SoleFrame& f = chain.frame;

    f.T_mesh_sole = get_transform(state, "T_mesh_sole", dir);
    f.method = read<std::string>(state, "method", dir);
    f.confidence = get_number(state, "confidence", dir);
  }

  void show(const ChainState& state, ReportData& page) const override { page.add(state.frame); }
};

}  // namespace

const Stage& orient_stage() {
  static const OrientStage stage;
  return stage;
}

}  // namespace solepath::pipeline
