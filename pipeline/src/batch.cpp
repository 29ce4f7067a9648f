// `solepath run-batch DIR_OR_GLOB -c JOB -o OUT`: the chain once per mesh, on a pool of threads
// (one file per thread; the stages are pure and share nothing), OUT/NAME/ per mesh, and
// OUT/summary.csv. A file's failure is its own: it is reported and the rest go on. Each file's
// progress is buffered and printed as one block when the file ends, every line prefixed with the
// file's name, so the blocks of files running at the same time never interleave.
#include "exit_code.hpp"
#include "run_stage.hpp"
#include "stages/names.hpp"

#include "solepath/io/dump_readers.hpp"
#include "solepath/io/error.hpp"
#include "solepath/io/robot_file.hpp"
#include "solepath/io/writers.hpp"
#include "solepath/pipeline/commands.hpp"

#include <glob.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <string_view>
#include <thread>

namespace solepath::pipeline {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

namespace {


/// The files of a folder (by extension), of a glob pattern, or the one file named; sorted.
std::vector<fs::path> find_inputs(const std::string& inputs) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (fs::is_directory(inputs, ec)) {
    for (const auto& entry : fs::directory_iterator(inputs, ec)) {
      if (entry.is_regular_file(ec) && is_input_file_name(entry.path().filename().string())) {
        files.push_back(entry.path());
      }
    }
  } else if (inputs.find_first_of("*?[") != std::string::npos) {
    glob_t matches{};
    if (::glob(inputs.c_str(), 0, nullptr, &matches) == 0) {
      for (std::size_t i = 0; i < matches.gl_pathc; ++i) {
        if (!fs::is_directory(matches.gl_pathv[i], ec)) files.emplace_back(matches.gl_pathv[i]);
      }
    }
    ::globfree(&matches);
  } else {
    files.emplace_back(inputs);  // one file; if it is missing, its run says so (exit 3)
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// One output folder name per file: the stem, then the stem with the extension, then a number.
std::vector<std::string> folder_names(const std::vector<fs::path>& files) {
  std::map<std::string, int> stems;
  for (const auto& f : files) ++stems[f.stem().string()];
  std::vector<std::string> names;
  std::set<std::string> used;
  for (const auto& f : files) {
    std::string name = f.stem().string();
    if (stems[name] > 1) name += "_" + lower_case(f.extension().string().substr(f.extension().empty() ? 0 : 1));
    std::string unique = name;
    for (int k = 2; used.count(unique); ++k) unique = name + "_" + std::to_string(k);
    used.insert(unique);
    names.push_back(unique);
  }
  return names;
}

struct FileResult {
  int code = -1;
  double seconds = 0;
  std::string error;
  Json report = Json::object();
};

/// The first line of the report's "error", or what a file's log ended with.
std::string error_of(const Json& report) {
  if (report.contains(names::kErrorKey) && report[names::kErrorKey].is_string()) {
    return report[names::kErrorKey].get<std::string>();
  }
  return "";
}

/// A number from report.json, or nan when the run did not get that far.
double report_number(const Json& report, std::string_view section, const char* key) {
  if (report.contains(section) && report[section].contains(key) && report[section][key].is_number()) {
    return report[section][key].get<double>();
  }
  return std::nan("");
}

}  // namespace

std::string lower_case(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool is_input_file_name(const std::string& name) {
  const std::string low = lower_case(name);
  return std::any_of(kInputExtensions.begin(), kInputExtensions.end(),
                     [&](std::string_view e) { return low.size() > e.size() && low.ends_with(e); });
}

int run_batch(const BatchRequest& request) {
  // The job is the same for every file: check it once, so a typo is one error, not one per file.
  std::vector<std::string> overrides = request.overrides;
  if (request.robot) overrides.push_back("robot=" + *request.robot);
  try {
    const JobConfig config = load_job(request.job, overrides);
    io::load_robot(config.robot);
  } catch (const std::exception& e) {
    std::cerr << "config: " << e.what() << "\n";
    return exit_code_for(e);
  }

  const std::vector<fs::path> files = find_inputs(request.inputs);
  if (files.empty()) {
    std::cerr << "run-batch: no mesh files in '" << request.inputs << "'\n";
    return kExitInputFile;
  }
  const std::vector<std::string> names = folder_names(files);
  const fs::path out = request.out;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) {
    std::cerr << "run-batch: " << out.string() << ": cannot create the output folder\n";
    return kExitInputFile;
  }

  unsigned threads = request.threads > 0 ? static_cast<unsigned>(request.threads)
                                         : std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, static_cast<unsigned>(files.size()));

  std::vector<FileResult> results(files.size());
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> finished{0};
  std::mutex print;
  auto worker = [&] {
    for (std::size_t i = next++; i < files.size(); i = next++) {
      const std::string label = files[i].filename().string();
      std::ostringstream log;
      FileResult& result = results[i];
      const auto start = std::chrono::steady_clock::now();
      try {
        ChainRequest chain;
        chain.mesh = files[i].string();
        chain.out = out / names[i];
        chain.dump = request.dump;
        chain.report_html = request.dump || request.report;
        chain.log = &log;
        chain.load_config = [&] { return load_job(request.job, overrides); };
        result.code = run_chain(chain);
        const fs::path report_file = out / names[i] / "report.json";
        if (fs::exists(report_file)) result.report = Json::parse(io::read_file_bytes(report_file));
        result.error = error_of(result.report);
        io::write_file_atomic(out / names[i] / "log.txt", log.str());
      } catch (const std::exception& e) {
        // run_chain never throws; anything here is about the batch's own files. The file fails,
        // the others go on.
        if (result.code <= 0) result.code = kExitPipeline;
        result.error = e.what();
        log << "run-batch: " << e.what() << "\n";
      }
      result.seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::ostringstream block;
      std::istringstream lines(log.str());
      for (std::string line; std::getline(lines, line);) block << label << ": " << line << "\n";
      char status[96];
      std::snprintf(status, sizeof status, "%s (exit %d, %.2f s) [%zu/%zu]",
                    result.code == 0 ? "done" : "FAILED", result.code, result.seconds,
                    ++finished, files.size());
      block << label << ": " << status << "\n";
      const std::lock_guard<std::mutex> lock(print);
      std::cerr << block.str() << std::flush;
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& thread : pool) thread.join();

  // The summary, in input order.
  io::CsvWriter csv({"file", "out", "exit_code", "status", "points", "rim_length_mm",
                     "duration_s", "max_joint_speed_ratio", "max_position_error_mm", "time_s",
                     "error"});
  int worst = 0, failed = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const FileResult& r = results[i];
    worst = std::max(worst, r.code);
    failed += r.code != 0;
    csv.add(files[i].string()).add(names[i]).add(r.code).add(std::string(r.code == 0 ? "ok" : "failed"));
    csv.add(report_number(r.report, names::kPathSection, "points"));
    csv.add(report_number(r.report, names::kRimSection, "length_mm"));
    csv.add(report_number(r.report, names::kTrajectorySection, "duration_s"));
    csv.add(report_number(r.report, names::kTrajectorySection, "max_joint_speed_ratio"));
    csv.add(report_number(r.report, names::kSimulationSection, "max_position_error_mm"));
    csv.add(std::round(r.seconds * 1000) / 1000);
    csv.add(r.error);
    csv.end_row();
  }
  try {
    io::write_file_atomic(out / "summary.csv", csv.text());
  } catch (const io::FileError& e) {
    std::cerr << "run-batch: " << e.what() << "\n";
    return std::max<int>(worst, kExitInputFile);
  }
  std::cerr << "run-batch: " << files.size() - failed << " of " << files.size() << " files done, "
            << failed << " failed; " << (out / "summary.csv").string() << "\n";
  return worst;
}

}  // namespace solepath::pipeline
