// What the stage files share: the exact state of a stage's output in its dump folder (scalars in
// stage.json's "state" through the JSON library, per-point data as CSV columns at full
// precision), and the small conversions their report sections use.
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "solepath/geometry/types.hpp"
#include "solepath/io/dump_readers.hpp"
#include "solepath/io/writers.hpp"
#include "solepath/kinematics/robot.hpp"

namespace solepath::pipeline::state {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

// ---- report.json values -----------------------------------------------------------------------

Json vec(const Eigen::Vector3d& v);
/// [x, y, z, qw, qx, qy, qz] with qw >= 0.
Json pose_json(const Eigen::Isometry3d& T);
Json joints_deg(const kinematics::Joints& q);

// ---- stage.json "state" -----------------------------------------------------------------------

/// JSON has no NaN or infinity; they are written as the strings "nan", "inf", "-inf".
Json number(double value);
/// The inverse of number(); throws io::FileError naming DIR/stage.json and the key.
double get_number(const Json& state, const char* key, const fs::path& dir);

/// How read() names a type in its error.
template <typename T>
struct StateType;
template <>
struct StateType<long long> {
  static constexpr const char* kWord = "an integer";
};
template <>
struct StateType<bool> {
  static constexpr const char* kWord = "true/false";
};
template <>
struct StateType<std::string> {
  static constexpr const char* kWord = "a string";
};
template <>
struct StateType<std::vector<std::string>> {
  static constexpr const char* kWord = "a list of strings";
};
template <>
struct StateType<std::array<int, 6>> {
  static constexpr const char* kWord = "six integers";
};
template <>
struct StateType<std::vector<int>> {
  static constexpr const char* kWord = "a list of integers";
};

/// state[key] as T (the JSON library's conversion); throws io::FileError naming DIR/stage.json
/// and the key when it is missing or of another type.
template <typename T>
T read(const Json& state, const char* key, const fs::path& dir);

Json vector_json(const Eigen::Vector3d& v);
Eigen::Vector3d get_vector(const Json& state, const char* key, const fs::path& dir);
/// A transform as its top three rows, [[r00, r01, r02, t0], ...], every number exact.
Json transform_json(const Eigen::Isometry3d& T);
Eigen::Isometry3d get_transform(const Json& state, const char* key, const fs::path& dir);

// ---- per-point files --------------------------------------------------------------------------

/// Columns of a pose: position, then the rotation's columns (the tool's x, y and z axes).
std::vector<std::string> pose_columns();
void add_pose(io::CsvWriter& csv, const Eigen::Isometry3d& T);
Eigen::Isometry3d read_pose(const io::CsvTable& table, std::size_t row, std::size_t first);
/// The first column of a run of `names`, checked to follow each other in the header.
std::size_t columns_of(const io::CsvTable& table, const std::vector<std::string>& names,
                       const fs::path& file);
/// "PREFIXj1_rad" .. "PREFIXj6_rad".
std::vector<std::string> joint_columns(const std::string& prefix);
void add_joints(io::CsvWriter& csv, const kinematics::Joints& q);
kinematics::Joints read_joints(const io::CsvTable& table, std::size_t row, std::size_t first);
/// A 2D loop as i,x_mm,y_mm rows, and back.
std::string loop2_csv(const geometry::Polyline2& loop);
geometry::Polyline2 read_loop2(const fs::path& file, bool closed);
/// Writes a file the stage's own dump did not already write.
void write_if_missing(const fs::path& file, const std::function<std::string()>& text);

}  // namespace solepath::pipeline::state
