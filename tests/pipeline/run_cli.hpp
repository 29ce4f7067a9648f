// Runs the solepath executable as a user would and captures its exit code, stdout and stderr.
#pragma once

#include "test_common.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace solepath::test {

struct CliResult {
  int code = -1;
  std::string out, err;
};

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A shell command run from the source folder, its stdout and stderr kept in
/// solepath_tests/cli/NAME.out and NAME.err (for a look after a failure) and returned.
inline CliResult run_shell(const std::string& command, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "solepath_tests" / "cli";
  std::filesystem::create_directories(dir);
  const auto out = dir / (name + ".out"), err = dir / (name + ".err");
  const std::string line = "cd '" + source_dir().string() + "' && " + command + " > '" +
                           out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(line.c_str());
  CliResult result;
  result.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read_file(out);
  result.err = read_file(err);
  return result;
}

/// The solepath executable with `args` (shell text), run from the source folder.
inline CliResult run_cli(const std::string& args, const std::string& name) {
  return run_shell("'" + std::string(SOLEPATH_BINARY) + "' " + args, name);
}

/// run_cli with this process's own log names (own(name)).
inline CliResult cli(const std::string& args, const std::string& name) {
  return run_cli(args, own(name));
}

inline int count_lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

}  // namespace solepath::test
