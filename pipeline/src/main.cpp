// solepath's command line (DESIGN.md "Command line").
#include "solepath/io/writers.hpp"
#include "solepath/pipeline/commands.hpp"

#include <CLI/CLI.hpp>

#include <malloc.h>

#include <csignal>
#include <filesystem>
#include <iostream>
#include <unistd.h>

namespace {

// SIGINT and SIGTERM: delete what the run has in flight - temporaries, and
// the programs of a run that has not finished - then exit 130 or 143 (128 + the signal, as a
// shell reports it). Only async-signal-safe calls: unlink, rmdir, write, _exit.
extern "C" void on_interrupt(int signal_number) {
  solepath::io::remove_unfinished_outputs();
  static const char sigint[] = "run: interrupted (SIGINT); temporaries and unfinished programs removed\n";
  static const char sigterm[] = "run: interrupted (SIGTERM); temporaries and unfinished programs removed\n";
  const bool is_int = signal_number == SIGINT;
  [[maybe_unused]] const ssize_t written =
      ::write(STDERR_FILENO, is_int ? sigint : sigterm, (is_int ? sizeof sigint : sizeof sigterm) - 1);
  ::_exit(128 + signal_number);
}

void install_interrupt_handlers() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  sigaddset(&action.sa_mask, SIGINT);  // a second signal waits for the first one's cleanup
  sigaddset(&action.sa_mask, SIGTERM);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

/// Runs a command that writes OUT/programs with that folder guarded: until it returns, an
/// interrupt removes the programs it wrote along with the temporaries.
template <typename Command>
int with_programs_guarded(const std::string& out, Command&& command) {
  solepath::io::guard_unfinished_outputs(std::filesystem::path(out) / "programs");
  const int code = command();
  solepath::io::release_unfinished_outputs();
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace solepath::pipeline;
  install_interrupt_handlers();
  // Buffers of several MB come and go stage by stage (the import's checks, the ray caster's
  // copy, the sections); glibc would hand each back to the kernel and fault it in again, page by
  // page, at the next one. Kept in the heap instead (mallopt(3): M_MMAP_THRESHOLD at its 32 MiB
  // maximum, no trimming below 1 GiB): about 10 % less CPU on a 1M-triangle sole, peak memory
  // up from 2.2 to 2.5 times the file (bench/run_scaling.sh).
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  CLI::App app{"solepath: shoe-sole meshes to robot gluing programs"};
  app.set_version_flag("--version", std::string("solepath ") + version());
  app.require_subcommand(1);

  RunRequest run;
  auto* run_cmd = app.add_subcommand("run", "run the whole pipeline on a mesh");
  run_cmd->add_option("mesh", run.mesh, "sole mesh file (STL, OBJ, PLY, glTF, 3MF, ...)")->required();
  run_cmd->add_option("-c,--config", run.job, "job file (YAML or JSON)");
  run_cmd->add_option("--set", run.overrides, "override an option: STAGE.KEY=VALUE (repeatable)");
  run_cmd->add_option("-o,--out", run.out, "output folder")->capture_default_str();
  run_cmd->add_flag("--dump", run.dump,
                    "write each stage's output to OUT/debug/NN_stage/, and OUT/report.html");
  run_cmd->add_flag("--report", run.report, "write OUT/report.html (plots and views, offline)");
  run_cmd->add_option("--robot", run.robot, "robot preset name or YAML file");
  run_cmd->add_option("--tool", run.tool, "tool preset name or YAML file (tool.preset)");
  run_cmd->add_option("--threads", run.threads, "worker threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber);

  RunStageRequest stage;
  auto* stage_cmd = app.add_subcommand(
      "run-stage", "re-run one stage and the rest of the chain from a dump, with changed options");
  stage_cmd->add_option("stage", stage.stage, "the stage to start at (orient ... export)")->required();
  stage_cmd->add_option("--input", stage.input,
                        "the dump of the stage before it: DIR/debug/NN_stage (of run --dump)")
      ->required();
  stage_cmd->add_option("-c,--config", stage.job, "job file instead of the dump's effective config");
  stage_cmd->add_option("--set", stage.overrides, "override an option: STAGE.KEY=VALUE (repeatable)");
  stage_cmd->add_option("-o,--out", stage.out, "output folder (a complete run folder)")
      ->capture_default_str();
  stage_cmd->add_option("--robot", stage.robot, "robot preset name or YAML file");

  BatchRequest batch;
  auto* batch_cmd = app.add_subcommand("run-batch", "run many soles in parallel");
  batch_cmd->add_option("inputs", batch.inputs, "a folder of meshes, a glob pattern or one file")
      ->required();
  batch_cmd->add_option("-c,--config", batch.job, "job file (YAML or JSON)");
  batch_cmd->add_option("--set", batch.overrides, "override an option: STAGE.KEY=VALUE (repeatable)");
  batch_cmd->add_option("-o,--out", batch.out, "output folder: OUT/NAME/ per mesh, OUT/summary.csv")
      ->capture_default_str();
  batch_cmd->add_flag("--dump", batch.dump, "dump every stage of every file (and report.html)");
  batch_cmd->add_flag("--report", batch.report, "write report.html for every file");
  batch_cmd->add_option("--robot", batch.robot, "robot preset name or YAML file");
  batch_cmd->add_option("--threads", batch.threads, "files processed at once (0 = all cores)")
      ->check(CLI::NonNegativeNumber);

  WatchRequest watch;
  auto* watch_cmd = app.add_subcommand(
      "watch", "process every mesh put into a folder, exactly once, with a job journal");
  watch_cmd->add_option("in_dir", watch.in_dir, "the folder to watch")->required();
  watch_cmd->add_option("-c,--config", watch.job, "job file (YAML or JSON)");
  watch_cmd->add_option("--set", watch.overrides, "override an option: STAGE.KEY=VALUE (repeatable)");
  watch_cmd->add_option("-o,--out", watch.out,
                        "output folder: NAME-SHA8-CFG8/ per job, journal.sqlite, watch.log")
      ->required();
  watch_cmd->add_option("--robot", watch.robot, "robot preset name or YAML file");
  watch_cmd->add_option("--workers", watch.workers, "jobs run at once")->capture_default_str();
  watch_cmd->add_option("--settle-s", watch.settle_s,
                        "a file not renamed in is taken once its size and time are this old")
      ->capture_default_str();
  watch_cmd->add_option("--max-bytes", watch.max_bytes, "larger files are refused")
      ->capture_default_str();
  watch_cmd->add_flag("--reprocess", watch.reprocess, "run files already done with this config again");
  watch_cmd->add_option("--on-done", watch.on_done, "command run with each output folder as argument");

  JobsRequest jobs;
  auto* jobs_cmd = app.add_subcommand("jobs", "the watcher's journal: list, show ID, verify");
  jobs_cmd->add_option("out", jobs.out, "the watcher's output folder")->required();
  jobs_cmd->add_option("action", jobs.action, "show ID | verify (default: list)");
  jobs_cmd->add_option("--status", jobs.status, "only jobs of this status");
  jobs_cmd->add_option("--since", jobs.since, "only jobs seen at or after this ISO 8601 time (UTC)");
  jobs_cmd->add_flag("--json", jobs.json, "one JSON array of objects");

  std::string validate_job_file;
  std::vector<std::string> validate_overrides;
  auto* validate_cmd = app.add_subcommand("validate", "parse and validate a job file; run nothing");
  validate_cmd->add_option("-c,--config", validate_job_file, "job file")->required();
  validate_cmd->add_option("--set", validate_overrides, "override an option: STAGE.KEY=VALUE");

  SampleRequest sample;
  auto* sample_cmd = app.add_subcommand("sample", "write a procedural sole and its true rim");
  sample_cmd->add_option("--shape", sample.shape, "shape name (--list shows them)")
      ->capture_default_str();
  sample_cmd->add_option("--triangles", sample.triangles, "approximate triangle count")
      ->capture_default_str();
  sample_cmd->add_option("--inset-mm", sample.inset_mm, "glue margin of the true rim, mm")
      ->capture_default_str();
  sample_cmd->add_option("--length-mm", sample.length_mm, "heel-to-toe length, mm (0 = shape's)");
  sample_cmd->add_option("-o,--out", sample.out, "output FILE.stl (FILE.rim.csv beside it)");
  sample_cmd->add_flag("--list", sample.list, "list the shapes");
  sample_cmd->add_flag("--scan", sample.scan,
                       "write a synthetic scan (FILE.ply, .pcd or .xyz) instead of the mesh");
  sample_cmd->add_option("--mesh", sample.mesh, "--scan: scan this mesh file instead of a shape");
  sample_cmd->add_option("--density", sample.density, "--scan: points per mm^2")->capture_default_str();
  sample_cmd->add_option("--noise-mm", sample.noise_mm, "--scan: Gaussian noise sigma, mm")
      ->capture_default_str();
  sample_cmd->add_option("--view", sample.view, "--scan: direction toward the scanner, x y z")
      ->expected(3)->delimiter(',');
  sample_cmd->add_option("--table-mm", sample.table_mm, "--scan: table margin around the part (0 = none)")
      ->capture_default_str();
  sample_cmd->add_option("--strays", sample.strays, "--scan: stray points, fraction of the others")
      ->capture_default_str();
  sample_cmd->add_option("--tilt-deg", sample.tilt_deg, "--scan: part turned about its x axis")
      ->capture_default_str();
  sample_cmd->add_option("--units", sample.units, "--scan: the file's unit: mm, cm, m or in")
      ->capture_default_str();
  sample_cmd->add_option("--seed", sample.seed, "--scan: random seed")->capture_default_str();
  sample_cmd->add_flag("--normals", sample.normals, "--scan: write the true normals (PLY, PCD)");

  IkRequest ik;
  auto* ik_cmd = app.add_subcommand("ik", "all IK solutions for TCP poses (CSV in, CSV out)");
  ik_cmd->add_option("--robot", ik.robot, "robot preset name or YAML file")->required();
  ik_cmd->add_option("--poses", ik.poses,
                     "CSV with header x_mm,y_mm,z_mm,qw,qx,qy,qz: flange poses in the base frame, "
                     "TCP poses with --tool (default stdin)");
  ik_cmd->add_option("--tool", ik.tool,
                     "flange -> TCP as x y z A B C (mm, deg), or a tool preset name or YAML file "
                     "(default: the flange)")
      ->expected(1, 6);

  CalibrateRequest calibration;
  auto* calibrate_cmd = app.add_subcommand(
      "calibrate", "measure the cell: part, tcp or scanner; prints a YAML snippet for the job");
  calibrate_cmd->require_subcommand(1);
  const std::string noise_help = "per-axis standard deviation of a measured point, mm";
  auto* calibrate_part = calibrate_cmd->add_subcommand(
      "part", "cell.mesh_pose from 3 touched points (origin, +x, xy plane) or known points");
  calibrate_part->add_option("--points", calibration.points,
                             "CSV x_mm,y_mm,z_mm (base) [,part_x_mm,part_y_mm,part_z_mm (mesh)]")
      ->required();
  auto* calibrate_tcp = calibrate_cmd->add_subcommand(
      "tcp", "tool.tcp from >= 4 flange poses touching one point (4-point; 6-point with --axis)");
  calibrate_tcp->add_option("--poses", calibration.poses, "CSV x_mm,y_mm,z_mm,a_deg,b_deg,c_deg")
      ->required();
  calibrate_tcp->add_option("--axis", calibration.axis,
                            "CSV axis,x_mm,y_mm,z_mm,a_deg,b_deg,c_deg: the point on the tool's +z / +x");
  auto* calibrate_scanner = calibrate_cmd->add_subcommand(
      "scanner", "cell.scanner_pose from >= 3 points measured by the scanner and the robot");
  calibrate_scanner->add_option(
      "--pairs", calibration.pairs,
      "CSV scanner_x_mm,scanner_y_mm,scanner_z_mm,base_x_mm,base_y_mm,base_z_mm")->required();
  for (auto* command : {calibrate_part, calibrate_tcp, calibrate_scanner}) {
    command->add_option("--noise-mm", calibration.noise_mm, noise_help)->capture_default_str();
  }

  auto* robots_cmd = app.add_subcommand("robots", "list the robot presets with their parameters and limits");
  auto* tools_cmd = app.add_subcommand("tools", "list the tool presets with their TCP, body and mass");

  HelpRequest help;
  auto* help_cmd = app.add_subcommand("help", "reference: `help config [SECTION]` lists every option");
  help_cmd->add_option("topic", help.topic, "config")->required();
  help_cmd->add_option("section", help.section, "a stage, robot, cell or tool (default: all)");
  help_cmd->add_flag("--markdown", help.markdown, "one section as the Markdown table of docs/");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "usage: " << e.what() << " (see solepath --help)\n";
    return 2;
  }

  if (run_cmd->parsed()) return with_programs_guarded(run.out, [&] { return run_job(run); });
  if (stage_cmd->parsed()) return with_programs_guarded(stage.out, [&] { return run_stage(stage); });
  // run-batch: temporaries only (a sole's programs are complete once its run has finished).
  if (batch_cmd->parsed()) return run_batch(batch);
  // watch: its own stop (signalfd), a requested stop exits 0.
  if (watch_cmd->parsed()) return run_watch(watch);
  if (jobs_cmd->parsed()) return jobs_command(jobs);
  if (validate_cmd->parsed()) return validate_job(validate_job_file, validate_overrides);
  if (sample_cmd->parsed()) return make_sample(sample);
  if (ik_cmd->parsed()) return solve_ik_command(ik);
  if (help_cmd->parsed()) return print_help(help);
  if (calibrate_cmd->parsed()) {
    calibration.what = calibrate_part->parsed() ? "part" : calibrate_tcp->parsed() ? "tcp" : "scanner";
    return calibrate(calibration);
  }
  if (tools_cmd->parsed()) return list_tools();
  (void)robots_cmd;
  return list_robots();
}
