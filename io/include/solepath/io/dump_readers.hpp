// Readers for what solepath itself writes into its outputs and dumps (docs/dumps.md): CSV with a
// header row (io::CsvWriter) and binary little-endian PLY (io::ply_mesh, io::ply_points). Numbers
// read back bit for bit: the writers print the shortest text that round-trips, and these readers
// parse it with std::from_chars. Errors throw FileError naming the file, and the row and column.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace solepath::io {

/// A whole file's bytes. Throws FileError when it is missing or cannot be read.
std::string read_file_bytes(const std::filesystem::path& file);

/// A CSV table: the header row and the cells of every row, unquoted ('"' quoting as CsvWriter
/// writes it). Every row must have as many cells as the header.
class CsvTable {
 public:
  /// `origin` names the table in errors (usually the file's path).
  static CsvTable parse(std::string_view text, const std::string& origin);

  const std::vector<std::string>& header() const noexcept { return header_; }
  std::size_t rows() const noexcept { return cells_.size(); }
  /// Index of the column; throws FileError when the header has no such column.
  std::size_t column(const std::string& name) const;

  const std::string& text(std::size_t row, std::size_t column) const;
  /// The cell as a double ("nan", "inf" and "-inf" included); throws FileError when it is not one.
  double number(std::size_t row, std::size_t column) const;
  /// The cell as an integer; throws FileError when it is not one.
  long long integer(std::size_t row, std::size_t column) const;
  /// Every row's value of one column, as numbers.
  std::vector<double> numbers(const std::string& name) const;

 private:
  std::string origin_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> cells_;
  [[noreturn]] void fail(std::size_t row, std::size_t column, const std::string& problem) const;
};

/// Reads a CSV file (CsvTable::parse with the path as origin).
CsvTable read_csv(const std::filesystem::path& file);

/// The contents of a PLY file: vertex positions (mm, as stored), vertex normals when the vertex
/// element has nx, ny, nz, and triangles (polygons split into fans) when it has a face element.
struct PlyData {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> normals;   ///< empty when the file has none
  std::vector<Eigen::Vector3i> triangles; ///< empty for a point set
};

/// Binary little-endian PLY 1.0 (the format solepath writes): any scalar property types, a face
/// element with one list property of vertex indices. Throws FileError for another encoding, a
/// truncated body, or an index out of range.
PlyData parse_ply_data(std::string_view bytes, const std::string& origin);
PlyData read_ply_data(const std::filesystem::path& file);

}  // namespace solepath::io
