// Internal to the kinematics module: how its messages print a number.
#pragma once

#include <iomanip>
#include <sstream>
#include <string>

namespace solepath::kinematics::detail {

/// `value` with six significant digits, as every option and failure message of the module
/// prints it (std::ostream's default format: 0.01, 41.4237, 1e+06).
inline std::string number(double value) {
  std::ostringstream out;
  out << std::setprecision(6) << value;
  return out.str();
}

}  // namespace solepath::kinematics::detail
