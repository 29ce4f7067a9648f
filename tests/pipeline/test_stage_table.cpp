// The stage table itself: names in chain order, one dump folder each, and for every stage whose
// output run-stage reloads, a round trip through its saved state that gives back everything:
// the report summary recomputed from the loaded output equals the one the run wrote (so no field
// the report shows is left out of the state), and saving the loaded output again gives the same
// state and the same files (so no saved field is left unread).
#include "pipeline/run_cli.hpp"
#include "stages/stage.hpp"

#include "solepath/io/robot_file.hpp"

namespace solepath::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

TEST(StageTable, NamesFoldersAndSectionsAreInChainOrder) {
  const auto& table = pipeline::stage_table();
  const char* expected[] = {"import", "orient",     "extract_rim", "resample", "frames",
                            "ik",     "trajectory", "simulate",    "export"};
  std::set<std::string_view> sections;
  for (std::size_t i = 0; i < table.size(); ++i) {
    EXPECT_EQ(table[i]->name(), expected[i]);
    EXPECT_EQ(pipeline::stage_index(expected[i]), static_cast<int>(i));
    EXPECT_FALSE(table[i]->sections().empty()) << expected[i];
    for (const auto section : table[i]->sections()) {
      EXPECT_TRUE(sections.insert(section).second) << section << " written by two stages";
    }
  }
  EXPECT_EQ(pipeline::stage_folder_name(3), "04_resample");
  EXPECT_EQ(pipeline::stage_index("nowhere"), -1);
}

TEST(StageTable, EverySavedStateGivesBackTheWholeOutput) {
  const fs::path run = scratch_dir("stage_table_run");
  const CliResult r = run_cli("run samples/paper_sole.stl -c samples/paper.yaml --dump -o '" +
                                  run.string() + "'",
                              "stage_table_run");
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path scratch = scratch_dir("stage_table_again");
  pipeline::ChainRequest request;
  request.out = scratch;
  Json report = Json::object();
  pipeline::ChainState state(request, report);
  state.config = pipeline::load_job((source_dir() / "samples/paper.yaml").string(), {});
  state.robot = io::load_robot(state.config.robot);
  const auto& table = pipeline::stage_table();
  for (std::size_t i = 0; i + 1 < table.size(); ++i) {  // export's output is never reloaded
    const pipeline::Stage& stage = *table[i];
    const fs::path folder = run / "debug" / pipeline::stage_folder_name(static_cast<int>(i));
    const Json written = Json::parse(read_file(folder / "stage.json"));
    ASSERT_TRUE(written.contains("state")) << stage.name();
    stage.load(folder, written["state"], state);

    const fs::path again = scratch / pipeline::stage_folder_name(static_cast<int>(i));
    fs::create_directories(again);
    EXPECT_EQ(stage.report(state, again), written["summary"]) << stage.name();
    Json saved = Json::object();
    ASSERT_TRUE(stage.save(state, saved, again)) << stage.name();
    EXPECT_EQ(saved, written["state"]) << stage.name();
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (entry.path().filename() == "stage.json") continue;
      EXPECT_EQ(read_file(again / entry.path().filename()), read_file(entry.path()))
          << stage.name() << ": " << entry.path().filename();
    }
  }
}

}  // namespace
}  // namespace solepath::test
