// The command-line commands, callable from main() and from tests. Each returns the exit code of
// DESIGN.md (0 done, 2 usage/config, 3 input file, 4 processing failed) and prints one-line
// errors on stderr.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace solepath::pipeline {

struct RunRequest {
  std::string mesh;
  std::optional<std::string> job;
  std::vector<std::string> overrides;   ///< "stage.key=value"
  std::string out = "out";
  bool dump = false;                    ///< also writes report.html
  bool report = false;                  ///< report.html without the dumps
  std::optional<std::string> robot;     ///< overrides the job's robot
  std::optional<std::string> tool;      ///< overrides the job's tool.preset
  int threads = 0;                      ///< 0 = all cores
};

int run_job(const RunRequest& request);

/// `run-stage STAGE --input DIR/debug/NN_prev -o OUT`: re-runs STAGE and every stage after it,
/// loading the stages before it from the dump (docs/dumps.md). The options are the dump's
/// effective config (or `job`) with `overrides`; changing an option of a loaded stage is an error.
/// OUT becomes a complete run folder (report.json, dumps, report.html, programs).
struct RunStageRequest {
  std::string stage;
  std::string input;                    ///< DIR/debug/NN_prev (DIR or DIR/debug also accepted)
  std::optional<std::string> job;       ///< replaces the dump's effective config
  std::vector<std::string> overrides;   ///< "stage.key=value"
  std::string out = "out";
  std::optional<std::string> robot;
};
int run_stage(const RunStageRequest& request);

/// `run-batch DIR_OR_GLOB -c JOB -o OUT`: every mesh in parallel, OUT/NAME/ per mesh and
/// OUT/summary.csv; returns the worst exit code of its files. A failing file never stops the rest.
struct BatchRequest {
  std::string inputs;                   ///< a folder (its mesh files), a glob pattern or one file
  std::optional<std::string> job;
  std::vector<std::string> overrides;
  std::string out = "out";
  bool dump = false;
  bool report = false;
  std::optional<std::string> robot;
  int threads = 0;                      ///< files processed at once; 0 = all cores
};
int run_batch(const BatchRequest& request);
int validate_job(const std::string& job, const std::vector<std::string>& overrides);

/// `watch IN_DIR -c JOB -o OUT_DIR`: processes every mesh that is or appears in IN_DIR, once,
/// with a journal in OUT_DIR/journal.sqlite (docs/watch.md). Returns 0 after SIGINT or SIGTERM,
/// 2 for a usage or configuration error, 3 when the folders cannot be used or another watcher
/// holds IN_DIR.
struct WatchRequest {
  std::string in_dir;
  std::optional<std::string> job;
  std::vector<std::string> overrides;
  std::string out;
  std::optional<std::string> robot;
  int workers = 1;
  double settle_s = 2;
  long long max_bytes = 1'000'000'000;
  bool reprocess = false;
  std::optional<std::string> on_done;   ///< run with the output folder as its argument
};
int run_watch(const WatchRequest& request);

/// `jobs OUT_DIR [--status S] [--since TIME] [--json]`, `jobs OUT_DIR show ID`,
/// `jobs OUT_DIR verify` (exit 1 when a program on disk differs from the journal).
struct JobsRequest {
  std::string out;
  std::vector<std::string> action;      ///< empty (list), {"show", ID} or {"verify"}
  std::string status;
  std::string since;
  bool json = false;
};
int jobs_command(const JobsRequest& request);

/// `help config [SECTION] [--markdown]`: the options from the field tables, one per line.
struct HelpRequest {
  std::string topic;    ///< "config"
  std::string section;  ///< empty = every section
  bool markdown = false;
};
int print_help(const HelpRequest& request);

struct SampleRequest {
  std::string shape = "paper";
  int triangles = 20000;
  double inset_mm = 5;
  double length_mm = 0;
  std::string out;
  bool list = false;
  // --scan: a synthetic scan of the sole (or of --mesh FILE) instead of its mesh; docs/samples.md.
  bool scan = false;
  std::string mesh;              ///< scan this mesh file instead of a sample shape
  double density = 3;            ///< points per mm^2
  double noise_mm = 0.2;
  std::vector<double> view{0, 0, 1};
  double table_mm = 30;          ///< table margin around the part; 0 = no table
  double strays = 0.005;         ///< fraction of stray points
  double tilt_deg = 0;
  std::string units = "mm";      ///< mm, cm, m or in
  unsigned seed = 1;
  bool normals = false;          ///< write the true normals beside the points (PLY, PCD)
};
int make_sample(const SampleRequest& request);

/// `solepath ik`: all 8 IK solutions per pose. Input CSV columns x_mm,y_mm,z_mm,qw,qx,qy,qz: the
/// flange pose in the base frame, or the TCP pose when a tool is given. Output on stdout only, CSV
/// pose,solution,valid,within_limits,j1_deg..j6_deg: exactly 8 rows per pose in the order of
/// kinematics::inverse_kinematics; `valid` 1 when the analytic solution exists (limits ignored);
/// `within_limits` 1 when it or one of its +-360 deg turns lies inside the joint limits, and then
/// the angles printed are that turn (the wrapped angle where it is inside); `nan` joints when not
/// valid. Numbers at full precision.
struct IkRequest {
  std::string robot;
  std::optional<std::string> poses;       ///< CSV file (see above); else stdin
  /// Six numbers, flange -> TCP as [x, y, z, A, B, C] (mm, deg), or one: a tool preset name or
  /// tool file whose TCP is used; empty = the flange.
  std::vector<std::string> tool;
};
int solve_ik_command(const IkRequest& request);

/// `calibrate part --points FILE`, `calibrate tcp --poses FILE [--axis FILE]`, `calibrate
/// scanner --pairs FILE` (docs/calibration.md): on stdout only a YAML snippet for the job
/// (cell.mesh_pose, tool.tcp, cell.scanner_pose) with the controllers' frame data as comments;
/// the residuals on stderr. Exit 3 for a file that cannot be read or has other columns, 2 for a
/// bad --noise-mm, 4 for data that cannot determine the result (too few or collinear points,
/// poses too alike, a residual far above the noise), with nothing on stdout.
struct CalibrateRequest {
  std::string what;                  ///< "part", "tcp" or "scanner"
  std::string points;                ///< part: x_mm,y_mm,z_mm [,part_x_mm,part_y_mm,part_z_mm]
  std::string poses;                 ///< tcp: x_mm,y_mm,z_mm,a_deg,b_deg,c_deg flange poses
  std::optional<std::string> axis;   ///< tcp: axis,x_mm,...,c_deg, axis z or x
  std::string pairs;                 ///< scanner: scanner_x_mm,...,base_z_mm
  double noise_mm = 0.2;             ///< kinematics::CalibrationOptions::noise_mm
};
int calibrate(const CalibrateRequest& request);

int list_robots();
/// `solepath tools`: every tool preset with its TCP, body cylinders, mass and centre of mass.
int list_tools();

/// The version string "X.Y.Z".
const char* version();

}  // namespace solepath::pipeline
