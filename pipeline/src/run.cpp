// `solepath run`: the chain runner. It walks the stage table (stages/stage_table.cpp) in order,
// times each stage, logs a line per stage, wraps errors with the stage's name and exit code, and
// writes each stage's dump folder (its own files, then the exact state run-stage reloads) when
// dumping. run-stage enters the same chain at a later stage (the stages before it are loaded
// from their dumps); run-batch runs it once per file.
#include "exit_code.hpp"
#include "run_stage.hpp"
#include "stages/stage.hpp"
#include "solepath/io/dump_readers.hpp"
#include "solepath/io/error.hpp"
#include "solepath/io/robot_file.hpp"
#include "solepath/io/writers.hpp"
#include "solepath/pipeline/commands.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace solepath::pipeline {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

namespace {

/// A failure inside a stage (or the set-up before the chain), carrying its name and exit code.
struct StageError : std::runtime_error {
  StageError(std::string_view stage_name, int exit_code, const std::string& message)
      : std::runtime_error(std::string(stage_name) + ": " + message), code(exit_code) {}
  int code;
};

/// Runs f, turning any error into a StageError of `name` with the error's exit code.
template <typename F>
auto guarded(std::string_view name, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const StageError&) {
    throw;
  } catch (const std::exception& e) {
    throw StageError(name, exit_code_for(e), e.what());
  }
}

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::string format_ms(double ms) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f ms", ms);
  return text;
}

/// Stage `index` run afresh: timed, logged, reported, dumped with its state.
void run_stage_now(const Stage& stage, int index, ChainState& state) {
  const std::string_view name = stage.name();
  const auto start = std::chrono::steady_clock::now();
  guarded(name, [&] { stage.run(state); });
  const double ms = ms_since(start);
  state.report[names::kTimingsSection][name] = ms;
  *state.request.log << name << ": " << format_ms(ms) << "\n";
  Json stage_json = Json::object();
  stage_json["stage"] = name;
  if (state.effective.contains(name)) stage_json["options"] = state.effective[name];
  fs::path folder;
  if (state.request.dump) folder = state.request.out / "debug" / stage_folder_name(index);
  guarded(name, [&] {
    stage_json["summary"] = stage.report(state, folder);
    if (state.request.dump) {
      Json saved = Json::object();
      if (stage.save(state, saved, folder)) stage_json["state"] = saved;
      io::write_file_atomic(folder / "stage.json", stage_json.dump(2) + "\n");
    }
  });
}

/// Stage `index` loaded from the dump run-stage reads, its folder copied into OUT's.
void load_stage(const Stage& stage, int index, ChainState& state) {
  const std::string_view name = stage.name();
  const ChainRequest& request = state.request;
  const fs::path from = request.dump_in / stage_folder_name(index);
  const auto start = std::chrono::steady_clock::now();
  guarded(name, [&] {
    const fs::path file = from / "stage.json";
    Json stage_json;
    try {
      stage_json = Json::parse(io::read_file_bytes(file));
    } catch (const Json::parse_error& e) {
      throw io::FileError(file.string() + ": not valid JSON (" + e.what() + ")");
    }
    if (!stage_json.contains("state") || !stage_json["state"].is_object()) {
      throw io::FileError(file.string() + ": no state to reload (dump it again with run --dump)");
    }
    stage.load(from, stage_json["state"], state);
    if (request.dump) copy_dump_folder(from, request.out / "debug" / stage_folder_name(index));
  });
  *request.log << name << ": loaded from " << from.string() << " (" << format_ms(ms_since(start))
               << ")\n";
}

/// The job, its effective config, the robot and the tool, before the first stage.
void set_up(ChainState& state) {
  try {
    state.config = state.request.load_config();
  } catch (const std::exception& e) {
    throw StageError("config", exit_code_for(e), e.what());
  }
  state.effective = Json::parse(effective_config_json(state.config));
  io::write_file_atomic(state.request.out / "config.effective.json", state.effective.dump(2) + "\n");
  state.page.effective = state.effective;
  state.robot = guarded("robot", [&] { return io::load_robot(state.config.robot); });
  state.page.robot = state.robot;
  state.cell.T_flange_tcp = pose_from_xyzabc(state.config.tool.tcp, "tool.tcp");
}

/// An empty output folder for this run: no programs, dumps or page of an earlier one.
void prepare_output(const ChainRequest& request, Json& report) {
  std::error_code ec;
  fs::create_directories(request.out, ec);
  if (ec) throw StageError("run", kExitInputFile, request.out.string() + ": cannot create the output folder");
  clear_programs(request.out);
  if (request.dump) fs::remove_all(request.out / "debug", ec);
  fs::remove(request.out / "report.html", ec);
  for (auto it = request.seed_report.begin(); it != request.seed_report.end(); ++it) {
    report[it.key()] = *it;
  }
  if (!request.run_stage_note.is_null()) report[names::kRunStageSection] = request.run_stage_note;
}

std::string page_of(ChainState& state) {
  state.page.report = state.report;
  state.page.cell = state.cell;
  return report_html(state.page);
}

}  // namespace

const char* version() { return SOLEPATH_VERSION; }

int stage_index(std::string_view name) noexcept {
  const auto& table = stage_table();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table[i]->name() == name) return static_cast<int>(i);
  }
  return -1;
}

std::string stage_folder_name(int index) {
  char prefix[16];
  std::snprintf(prefix, sizeof prefix, "%02d_", index + 1);
  return prefix + std::string(stage_table().at(static_cast<std::size_t>(index))->name());
}

void clear_programs(const fs::path& out) {
  std::error_code ec;
  fs::remove_all(out / "programs", ec);
}

int run_job(const RunRequest& request) {
  ChainRequest chain;
  chain.mesh = request.mesh;
  chain.out = request.out;
  chain.dump = request.dump;
  chain.report_html = request.dump || request.report;
  chain.load_config = [&request] {
    auto overrides = request.overrides;
    if (request.robot) overrides.push_back("robot=" + *request.robot);
    if (request.tool) overrides.push_back("tool.preset=" + yaml_quoted(*request.tool));
    return load_job(request.job, overrides);
  };
  return run_chain(chain);
}

int run_chain(const ChainRequest& request) {
  Json report = Json::object();
  report["solepath_version"] = version();
  ChainState state(request, report);
  state.page.input_name = fs::path(request.mesh).filename().string();
  const bool write_page = request.dump || request.report_html;
  try {
    prepare_output(request, report);
    set_up(state);
    const auto total_start = std::chrono::steady_clock::now();
    const auto& table = stage_table();
    for (int i = 0; i < static_cast<int>(table.size()); ++i) {
      if (i < request.first_stage) {
        load_stage(*table[i], i, state);
      } else {
        run_stage_now(*table[i], i, state);
      }
      table[i]->show(state, state.page);
    }
    report[names::kTimingsSection]["total"] = ms_since(total_start);
    std::string page;
    if (write_page) page = guarded("report", [&] { return page_of(state); });
    io::write_file_atomic(request.out / "report.json", report.dump(2) + "\n");
    if (write_page) guarded("report", [&] { io::write_file_atomic(request.out / "report.html", page); });
    return kExitDone;
  } catch (const StageError& e) {
    *request.log << e.what() << "\n";
    clear_programs(request.out);
    report[names::kErrorKey] = e.what();
    report.erase(names::kProgramsSection);
    try {
      io::write_file_atomic(request.out / "report.json", report.dump(2) + "\n");
      // The page of what the run made before it failed: where the rim was, how far ik got.
      if (write_page) io::write_file_atomic(request.out / "report.html", page_of(state));
    } catch (const std::exception&) {
      // The folder itself is unusable; the message above already says what failed.
    }
    return e.code;
  }
}

int validate_job(const std::string& job, const std::vector<std::string>& overrides) {
  try {
    const JobConfig config = load_job(job, overrides);
    io::load_robot(config.robot);
    std::cout << job << ": valid\n";
    return kExitDone;
  } catch (const std::exception& e) {
    std::cerr << "config: " << e.what() << "\n";
    return exit_code_for(e);
  }
}

int print_help(const HelpRequest& request) {
  try {
    if (request.topic != "config") {
      throw std::invalid_argument("help: unknown topic '" + request.topic + "' (config)");
    }
    if (request.markdown && request.section.empty()) {
      throw std::invalid_argument("help config --markdown: name a section");
    }
    std::cout << (request.markdown ? options_markdown(request.section) : options_help(request.section));
    return kExitDone;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return exit_code_for(e);
  }
}

int exit_code_for(const std::exception& error) noexcept {
  if (dynamic_cast<const io::FileError*>(&error)) return kExitInputFile;
  if (dynamic_cast<const std::invalid_argument*>(&error)) return kExitUsage;
  return kExitPipeline;
}

}  // namespace solepath::pipeline
