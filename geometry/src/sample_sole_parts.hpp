// Private to the sample sole's files: sample_sole.cpp (the options and the analytic shape),
// sample_rim.cpp (its true rim) and sample_mesh.cpp (the ring mesh of the solid).
#pragma once

#include "solepath/geometry/sample_sole.hpp"

#include <numbers>
#include <sstream>
#include <string>

namespace solepath::geometry::detail {

inline constexpr double kTwoPi = 2 * std::numbers::pi;

/// A number in an error message: up to 10 significant digits.
inline std::string number(double value) {
  std::ostringstream text;
  text.precision(10);
  text << value;
  return text.str();
}

/// The structured ring mesh of `shape`'s solid with about `triangles` triangles (sample_mesh.cpp).
TriMesh sample_mesh(const SampleShape& shape, int triangles);

}  // namespace solepath::geometry::detail
