// The stage table: one class per stage of the chain, each in its own file (NN_name.cpp), holding
// the stage's call into its module, its report.json sections, its dump files and the exact state
// of its output that run-stage reloads. The runner (run.cpp) walks the table in order; run-stage
// (run_stage.cpp) reads from it which stage writes which section and result file, and which stage
// first uses an option. Adding a stage is adding one file and one row of stage_table().
#pragma once

#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string_view>
#include <vector>

#include "../report_html.hpp"
#include "../run_stage.hpp"
#include "names.hpp"
#include "solepath/pipeline/config.hpp"

namespace solepath::pipeline {

/// What the chain has made so far: the job, the robot and the cell, and every stage's output in
/// chain order (each stage reads the outputs before it and sets its own).
struct ChainState {
  ChainState(const ChainRequest& chain_request, nlohmann::ordered_json& report_json)
      : request(chain_request), report(report_json) {}

  const ChainRequest& request;
  nlohmann::ordered_json& report;  ///< report.json as it grows
  JobConfig config;
  nlohmann::ordered_json effective;  ///< config.effective.json
  kinematics::Robot robot;
  kinematics::Cell cell;  ///< the tool from the job; the part pose once ik has placed the sole
  ReportData page;        ///< what report.html is drawn from

  io::ImportedMesh imported;
  geometry::SoleFrame frame;
  geometry::Rim rim;
  geometry::RimPath path;
  geometry::ToolPath tools;
  kinematics::JointPath joints;
  kinematics::Trajectory trajectory;
  kinematics::TrackingResult tracking;
  std::vector<io::ProgramSet> programs;
  io::SafetyReport safety;
};

class Stage {
 public:
  virtual ~Stage() = default;
  /// The stage's name (names.hpp): its config section, log prefix and dump folder.
  virtual std::string_view name() const = 0;
  /// The report.json sections it writes; run-stage copies them from the run it reads when the
  /// stage is loaded instead of run.
  virtual std::vector<std::string_view> sections() const = 0;
  /// Files it writes beside report.json (path.csv), copied likewise by run-stage.
  virtual std::vector<std::string_view> results() const { return {}; }
  /// Job keys outside its own section that it reads first (ik: robot, cell, tool), besides the
  /// derived fields of its options, which the field tables name.
  virtual std::vector<std::string_view> inputs() const { return {}; }

  /// Calls the module on the outputs before it and keeps the output in `state`.
  virtual void run(ChainState& state) const = 0;
  /// Writes its report.json sections and result files, and with a dump folder `dir` (empty when
  /// not dumping) its dump files; returns the summary for stage.json.
  virtual nlohmann::ordered_json report(ChainState& state,
                                        const std::filesystem::path& dir) const = 0;
  /// The exact state of its output for run-stage: scalars into `saved` (stage.json's "state"),
  /// per-point data into files in `dir`, at full precision in internal units, so that load()
  /// gives back the same bits. False for a stage whose output is never reloaded (export).
  virtual bool save(const ChainState& state, nlohmann::ordered_json& saved,
                    const std::filesystem::path& dir) const = 0;
  /// The inverse; throws io::FileError naming the file when the dump is incomplete or malformed.
  virtual void load(const std::filesystem::path& dir, const nlohmann::ordered_json& saved,
                    ChainState& state) const = 0;
  /// Hands its output to the report page.
  virtual void show(const ChainState& state, ReportData& page) const = 0;
};

/// The stages in chain order; the dump folder of stage i is "%02d_NAME" with i + 1.
const std::array<const Stage*, 9>& stage_table();

// One accessor per stage, defined in its file, for the table.
const Stage& import_stage();
const Stage& orient_stage();
const Stage& extract_rim_stage();
const Stage& resample_stage();
const Stage& frames_stage();
const Stage& ik_stage();
const Stage& trajectory_stage();
const Stage& simulate_stage();
const Stage& export_stage();

}  // namespace solepath::pipeline
