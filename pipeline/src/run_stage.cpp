// `solepath run-stage STAGE --input DIR/debug/NN_prev -o OUT [--set ...]`: re-runs STAGE and every
// stage after it from a dump, with changed options; the stages before STAGE are loaded from their
// dump folders instead of being run (docs/dumps.md). Each stage's saved state is in its own file
// under stages/; which stage writes which report section and result file, and which stage first
// uses an option, come from the stage table.
//
// Why STAGE and the rest, not STAGE alone: every later stage consumes the changed output, so an
// OUT holding a new rim with the old trajectory and programs would contradict itself; and the
// later stages are cheap next to an import of a large scan, which is what run-stage saves.
#include "run_stage.hpp"

#include "exit_code.hpp"
#include "stages/stage.hpp"

#include "solepath/io/dump_readers.hpp"
#include "solepath/io/error.hpp"
#include "solepath/io/writers.hpp"
#include "solepath/pipeline/commands.hpp"

#include <cmath>
#include <cstdio>

namespace solepath::pipeline {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

void copy_dump_folder(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::remove_all(to, ec);
  fs::create_directories(to.parent_path(), ec);
  // Hard links cost nothing for a large mesh.ply; dump files are only ever replaced by rename,
  // never written in place, so sharing the inode is safe.
  fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::create_hard_links, ec);
  if (ec) {
    fs::remove_all(to, ec);
    ec.clear();
    fs::copy(from, to, fs::copy_options::recursive, ec);
  }
  if (ec) throw io::FileError(to.string() + ": cannot copy the dump of " + from.string() + " (" + ec.message() + ")");
}

// ---------------------------------------------------------------------------------------------
// The command

namespace {

/// An error of the command itself, before the chain runs.
struct CommandError : std::runtime_error {
  CommandError(int exit_code, const std::string& message) : std::runtime_error(message), code(exit_code) {}
  int code;
};

Json read_json_file(const fs::path& file) {
  const std::string text = io::read_file_bytes(file);
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw io::FileError(file.string() + ": not valid JSON (" + e.what() + ")");
  }
}

/// Which stage first uses an option of the job (its dotted key); -1 when unknown: the stage whose
/// section holds it, or whose options derive a field from it (tool.body_radius_mm into frames),
/// or that reads its section as an input (robot, cell and tool into ik).
int owner_stage(const std::string& dotted) {
  const std::string section = dotted.substr(0, dotted.find('.'));
  const auto& table = stage_table();
  for (std::size_t i = 0; i < table.size(); ++i) {
    const std::vector<std::string> derived = derived_sources(std::string(table[i]->name()));
    const bool derives = std::find(derived.begin(), derived.end(), dotted) != derived.end();
    const auto inputs = table[i]->inputs();
    const bool reads = std::find(inputs.begin(), inputs.end(), section) != inputs.end();
    if (table[i]->name() == section || derives || reads) return static_cast<int>(i);
  }
  return -1;
}

/// Dotted keys of every leaf that differs between the two trees (present in either).
void changed_keys(const Json& a, const Json& b, const std::string& prefix, std::vector<std::string>& out) {
  if (a.is_object() && b.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
      const auto other = b.find(it.key());
      if (other == b.end()) out.push_back(key);
      else changed_keys(*it, *other, key, out);
    }
    for (auto it = b.begin(); it != b.end(); ++it) {
      if (!a.contains(it.key())) out.push_back(prefix.empty() ? it.key() : prefix + "." + it.key());
    }
    return;
  }
  if (a != b) out.push_back(prefix);
}

/// The job as overrides "key=value" (the value as JSON, which the YAML reader takes as it is).
void flatten(const Json& tree, const std::string& prefix, std::vector<std::string>& out) {
  for (auto it = tree.begin(); it != tree.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) flatten(*it, key, out);
    else out.push_back(key + "=" + it->dump());
  }
}

std::string override_key(const std::string& assignment) {
  return assignment.substr(0, assignment.find('='));
}

/// The dump's effective config as overrides, then the user's. Of the pairs where only one may be
/// set (config.cpp), the effective config holds both, the unused one as 0: drop that one, or both
/// when the user sets either, so the user's choice decides as in a job file.
std::vector<std::string> dump_overrides(Json effective, const std::vector<std::string>& user) {
  for (const ExclusivePair& pair : exclusive_pairs()) {
    if (!effective.contains(pair.section) || !effective[pair.section].is_object()) continue;
    Json& section = effective[pair.section];
    bool user_sets = false;
    for (const auto& assignment : user) {
      const std::string key = override_key(assignment);
      user_sets |= key == pair.section + "." + pair.a || key == pair.section + "." + pair.b;
    }
    for (const std::string& key : {pair.a, pair.b}) {
      const auto it = section.find(key);
      if (it == section.end()) continue;
      if (user_sets || (it->is_number() && it->get<double>() == 0)) section.erase(key);
    }
  }
  std::vector<std::string> overrides;
  flatten(effective, "", overrides);
  overrides.insert(overrides.end(), user.begin(), user.end());
  return overrides;
}

struct DumpLocation {
  fs::path debug;    ///< the folder holding NN_stage/
  fs::path run_dir;  ///< the run's output folder (report.json, config.effective.json)
};

DumpLocation locate_dump(const fs::path& input, int index, const std::string& stage) {
  std::error_code ec;
  DumpLocation where;
  const std::string previous = stage_folder_name(index - 1);
  if (fs::exists(input / "stage.json", ec)) {
    const fs::path normal = input.lexically_normal();
    const std::string name = (normal.has_filename() ? normal : normal.parent_path()).filename().string();
    if (name != previous) {
      throw CommandError(kExitUsage, "--input " + input.string() + ": run-stage " + stage +
                                " starts from the dump of the stage before it, " + previous +
                                " (got " + name + ")");
    }
    where.debug = (normal.has_filename() ? normal : normal.parent_path()).parent_path();
  } else if (fs::is_directory(input / "debug", ec)) {
    where.debug = input / "debug";
  } else if (fs::exists(input / stage_folder_name(0) / "stage.json", ec)) {
    where.debug = input;
  } else {
    throw CommandError(kExitInputFile, "--input " + input.string() + ": not a dump folder (no stage.json; make one with run --dump)");
  }
  if (where.debug.empty()) where.debug = ".";
  where.run_dir = where.debug.parent_path();
  if (where.run_dir.empty()) where.run_dir = ".";
  for (int i = 0; i < index; ++i) {
    const fs::path folder = where.debug / stage_folder_name(i);
    if (!fs::exists(folder / "stage.json", ec)) {
      throw CommandError(kExitInputFile, folder.string() + ": missing from the dump (run-stage " + stage +
                                " needs every stage before it)");
    }
  }
  return where;
}

}  // namespace

int run_stage(const RunStageRequest& request) {
  try {
    const int index = stage_index(request.stage);
    const auto& table = stage_table();
    if (index < 0) {
      std::string names;
      for (std::size_t i = 1; i < table.size(); ++i) {
        if (i > 1) names += ", ";
        names += table[i]->name();
      }
      throw CommandError(kExitUsage, "unknown stage '" + request.stage + "' (one of " + names + ")");
    }
    if (index == 0) throw CommandError(kExitUsage, "import starts from the mesh file, not a dump: use solepath run");
    const DumpLocation where = locate_dump(request.input, index, request.stage);

    std::error_code ec;
    if (fs::exists(fs::path(request.out) / "debug", ec) &&
        fs::equivalent(fs::path(request.out) / "debug", where.debug, ec)) {
      throw CommandError(kExitUsage, "-o " + request.out + " is the run being read; write to another folder");
    }

    const Json old_effective = read_json_file(where.run_dir / "config.effective.json");
    const Json seed = read_json_file(where.run_dir / "report.json");
    const Json import_json = read_json_file(where.debug / stage_folder_name(0) / "stage.json");
    if (!import_json.contains("state") || !import_json["state"].contains("file_name")) {
      throw CommandError(kExitInputFile, (where.debug / stage_folder_name(0) / "stage.json").string() +
                                ": no state (a dump of an older solepath?); run again with --dump");
    }

    ChainRequest chain;
    chain.mesh = import_json["state"]["file_name"].get<std::string>();
    chain.out = request.out;
    chain.dump = true;  // OUT is a complete run folder again, so run-stage can start from it
    chain.report_html = true;
    chain.first_stage = index;
    chain.dump_in = where.debug;
    // report.json's sections of the loaded stages come from the run read; the rest are written anew.
    for (int i = 0; i < index; ++i) {
      for (const std::string_view section : table[i]->sections()) {
        if (seed.contains(section)) chain.seed_report[section] = seed[section];
      }
    }
    chain.run_stage_note = {{"stage", request.stage},
                            {"input", where.debug.string()},
                            {"loaded", Json::array()}};
    for (int i = 0; i < index; ++i) chain.run_stage_note["loaded"].push_back(table[i]->name());
    chain.load_config = [&]() -> JobConfig {
      std::vector<std::string> user = request.overrides;
      if (request.robot) user.push_back("robot=" + *request.robot);
      const JobConfig config = request.job ? load_job(request.job, user)
                                           : load_job(std::nullopt, dump_overrides(old_effective, user));
      // An option of a loaded stage would be silently ignored: refuse instead.
      std::vector<std::string> changed;
      changed_keys(old_effective, Json::parse(effective_config_json(config)), "", changed);
      for (const auto& key : changed) {
        const int owner = owner_stage(key);
        if (owner < 0) {
          throw ConfigError("'" + key + "' changed, and run-stage cannot tell which stage uses it; use solepath run");
        }
        if (owner < index) {
          const std::string owner_name(table[owner]->name());
          throw ConfigError("'" + key + "' changed, but " + owner_name +
                            " is loaded from the dump, not run again: run-stage " + owner_name +
                            " to change it");
        }
      }
      return config;
    };
    // The results a loaded stage's own dump wrote beside report.json come from the run read.
    for (int i = 0; i < index; ++i) {
      for (const std::string_view result : table[i]->results()) {
        const fs::path from = where.run_dir / result;
        if (!fs::exists(from, ec)) throw CommandError(kExitInputFile, from.string() + ": missing from the run read");
        io::write_file_atomic(fs::path(request.out) / result, io::read_file_bytes(from));
      }
    }
    return run_chain(chain);
  } catch (const CommandError& e) {
    std::cerr << "run-stage: " << e.what() << "\n";
    return e.code;
  } catch (const std::exception& e) {
    std::cerr << "run-stage: " << e.what() << "\n";
    return exit_code_for(e);
  }
}

}  // namespace solepath::pipeline
