#include "saved_state.hpp"

#include <cmath>
#include <numbers>

#include "solepath/io/error.hpp"

namespace solepath::pipeline::state {

Json vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json pose_json(const Eigen::Isometry3d& T) {
  Eigen::Quaterniond q(T.linear());
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d t = T.translation();
  return Json::array({t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()});
}

Json joints_deg(const kinematics::Joints& q) {
  constexpr double kDeg = 180 / std::numbers::pi;
  Json out = Json::array();
  for (double v : q) out.push_back(v * kDeg);
  return out;
}

Json number(double value) {
  if (std::isfinite(value)) return value;
  return io::format_number(value);
}

double get_number(const Json& state, const char* key, const fs::path& dir) {
  const auto it = state.find(key);
  if (it != state.end()) {
    if (it->is_number()) return it->get<double>();
    if (it->is_string()) {
      const std::string text = it->get<std::string>();
      if (text == "nan") return std::nan("");
      if (text == "inf") return INFINITY;
      if (text == "-inf") return -INFINITY;
    }
  }
  throw io::FileError((dir / "stage.json").string() + ": state." + key +
                      " is missing or not a number");
}

template <typename T>
T read(const Json& state, const char* key, const fs::path& dir) {
  try {
    return state.at(key).get<T>();
  } catch (const Json::exception&) {
    throw io::FileError((dir / "stage.json").string() + ": state." + key + " is missing or not " +
                        StateType<T>::kWord);
  }
}

template long long read<long long>(const Json&, const char*, const fs::path&);
template bool read<bool>(const Json&, const char*, const fs::path&);
template std::string read<std::string>(const Json&, const char*, const fs::path&);
template std::vector<std::string> read<std::vector<std::string>>(const Json&, const char*,
                                                                 const fs::path&);
template std::array<int, 6> read<std::array<int, 6>>(const Json&, const char*, const fs::path&);
template std::vector<int> read<std::vector<int>>(const Json&, const char*, const fs::path&);

Json vector_json(const Eigen::Vector3d& v) {
  return Json::array({number(v.x()), number(v.y()), number(v.z())});
}

Eigen::Vector3d get_vector(const Json& state, const char* key, const fs::path& dir) {
  const auto it = state.find(key);
  if (it == state.end() || !it->is_array() || it->size() != 3) {
    throw io::FileError((dir / "stage.json").string() + ": state." + key +
                        " must be three numbers");
  }
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) v[k] = get_number(Json::object({{"v", (*it)[k]}}), "v", dir);
  return v;
}

/// A transform as its top three rows, [[r00, r01, r02, t0], ...], every number exact.
Json transform_json(const Eigen::Isometry3d& T) {
  Json rows = Json::array();
  for (int r = 0; r < 3; ++r) {
    Json row = Json::array();
    for (int c = 0; c < 4; ++c) row.push_back(T.matrix()(r, c));
    rows.push_back(row);
  }
  return rows;
}

Eigen::Isometry3d get_transform(const Json& state, const char* key, const fs::path& dir) {
  const auto it = state.find(key);
  bool ok = it != state.end() && it->is_array() && it->size() == 3;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int r = 0; ok && r < 3; ++r) {
    const Json& row = (*it)[r];
    ok = row.is_array() && row.size() == 4;
    for (int c = 0; ok && c < 4; ++c) {
      ok = row[c].is_number();
      if (ok) T.matrix()(r, c) = row[c].get<double>();
    }
  }
  if (!ok) {
    throw io::FileError((dir / "stage.json").string() + ": state." + key +
                        " must be a transform's three rows of four numbers");
  }
  return T;
}

/// Columns of a pose: position, then the rotation's columns (the tool's x, y and z axes).
std::vector<std::string> pose_columns() {
  return {"x_mm", "y_mm", "z_mm", "xx", "xy", "xz", "yx", "yy", "yz", "zx", "zy", "zz"};
}

void add_pose(io::CsvWriter& csv, const Eigen::Isometry3d& T) {
  csv.add(Eigen::Vector3d(T.translation()));
  for (int c = 0; c < 3; ++c) csv.add(Eigen::Vector3d(T.linear().col(c)));
}

Eigen::Isometry3d read_pose(const io::CsvTable& table, std::size_t row, std::size_t first) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int k = 0; k < 3; ++k) T.translation()[k] = table.number(row, first + k);
  for (int c = 0; c < 3; ++c) {
    for (int k = 0; k < 3; ++k) T.linear()(k, c) = table.number(row, first + 3 + 3 * c + k);
  }
  return T;
}

/// The first column of a run of `names`, checked to follow each other in the header.
std::size_t columns_of(const io::CsvTable& table, const std::vector<std::string>& names,
                       const fs::path& file) {
  const std::size_t first = table.column(names.front());
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (first + k >= table.header().size() || table.header()[first + k] != names[k]) {
      throw io::FileError(file.string() + ": expected column '" + names[k] + "' after '" +
                          names.front() + "'");
    }
  }
  return first;
}

std::vector<std::string> joint_columns(const std::string& prefix) {
  std::vector<std::string> names;
  for (int j = 1; j <= 6; ++j) names.push_back(prefix + "j" + std::to_string(j) + "_rad");
  return names;
}

void add_joints(io::CsvWriter& csv, const kinematics::Joints& q) {
  for (double v : q) csv.add(v);
}

kinematics::Joints read_joints(const io::CsvTable& table, std::size_t row, std::size_t first) {
  kinematics::Joints q{};
  for (int j = 0; j < 6; ++j) q[j] = table.number(row, first + j);
  return q;
}

std::string loop2_csv(const geometry::Polyline2& loop) {
  io::CsvWriter csv({"i", "x_mm", "y_mm"});
  for (std::size_t i = 0; i < loop.points.size(); ++i) {
    csv.add(i).add(loop.points[i].x()).add(loop.points[i].y());
    csv.end_row();
  }
  return csv.text();
}

geometry::Polyline2 read_loop2(const fs::path& file, bool closed) {
  const io::CsvTable table = io::read_csv(file);
  const std::size_t x = table.column("x_mm"), y = table.column("y_mm");
  geometry::Polyline2 loop;
  loop.closed = closed;
  for (std::size_t r = 0; r < table.rows(); ++r)
    loop.points.emplace_back(table.number(r, x), table.number(r, y));
  return loop;
}

/// Writes a file the stage's own dump did not already write.
void write_if_missing(const fs::path& file, const std::function<std::string()>& text) {
  std::error_code ec;
  if (!fs::exists(file, ec)) io::write_file_atomic(file, text());
}

}  // namespace solepath::pipeline::state
