// Private to pipeline/: the chain as run, run-stage and run-batch call it (docs/dumps.md).
#pragma once

#include "report_html.hpp"
#include "solepath/pipeline/config.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string>
#include <string_view>

namespace solepath::pipeline {

/// Index of the stage of that name in stage_table(), or -1 for an unknown name.
int stage_index(std::string_view name) noexcept;
/// "04_resample" for index 3.
std::string stage_folder_name(int index);

/// One run of the chain.
struct ChainRequest {
  /// run: the mesh file as given. run-stage: the file name the dump was made from (the import
  /// stage is loaded, never read again; export names the programs after it).
  std::string mesh;
  /// Reads the job; throws io::FileError (exit 3) or std::invalid_argument (exit 2).
  std::function<JobConfig()> load_config;
  std::filesystem::path out = "out";
  bool dump = false;          ///< write OUT/debug/NN_stage/ (and report.html)
  bool report_html = false;   ///< write OUT/report.html
  std::ostream* log = &std::cerr;  ///< progress and the one-line error

  // run-stage: the stages before `first_stage` are loaded from the dump folders in `dump_in`
  // (copied into OUT/debug) instead of being run; their report.json sections come from
  // `seed_report`.
  int first_stage = 0;
  std::filesystem::path dump_in;
  nlohmann::ordered_json seed_report = nlohmann::ordered_json::object();
  nlohmann::ordered_json run_stage_note;  ///< written as report.json's "run_stage" when set
};

/// Runs the chain; returns the exit code of DESIGN.md and never throws.
int run_chain(const ChainRequest& request);

/// Copies a dump folder (hard links where the file system allows, else copies).
void copy_dump_folder(const std::filesystem::path& from, const std::filesystem::path& to);

/// Extensions of the files run-batch takes from a folder and watch takes from its own (lower
/// case): the meshes and scans import reads. CSV is left out on purpose: `solepath sample` writes
/// NAME.rim.csv beside every sample (a CSV scan can still be named by a glob pattern).
inline constexpr std::array<std::string_view, 12> kInputExtensions{
    ".stl", ".obj", ".ply", ".off", ".gltf", ".glb", ".3mf", ".fbx", ".dae", ".amf", ".pcd", ".xyz"};
/// ASCII lower case.
std::string lower_case(std::string text);
/// Whether a file name ends in one of them (any case).
bool is_input_file_name(const std::string& name);

/// Removes the program files an earlier run left in OUT/programs, so a failed run leaves none.
void clear_programs(const std::filesystem::path& out);

}  // namespace solepath::pipeline
