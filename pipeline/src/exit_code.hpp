// Private to pipeline/: the exit codes of DESIGN.md and the one mapping from an error's type to
// its code, used by every command.
#pragma once

#include <exception>

namespace solepath::pipeline {

enum ExitCode : int {
  kExitDone = 0,
  kExitUsage = 2,      ///< usage or configuration error (the message names the key)
  kExitInputFile = 3,  ///< an input file that cannot be read or is not a usable sole
  kExitPipeline = 4,   ///< the pipeline cannot serve a valid input
};

/// io::FileError -> 3, std::invalid_argument (ConfigError among them) -> 2, anything else -> 4.
int exit_code_for(const std::exception& error) noexcept;

}  // namespace solepath::pipeline
