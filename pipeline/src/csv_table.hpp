// Private to pipeline/: the small CSV files the commands read (ik's poses, the calibrations'
// points and poses): a header row naming the columns, then one row of cells per line.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace solepath::pipeline {

/// The cells of one CSV line, spaces and a trailing '\r' trimmed.
std::vector<std::string> split_csv_line(const std::string& line);

/// `cell` as a finite number, the whole cell used; nullopt otherwise.
std::optional<double> parse_finite_number(const std::string& cell);

struct CsvTable {
  std::string origin;                          ///< the file's name, for messages
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  ///< as many cells as the header, each row
  std::vector<std::size_t> lines;              ///< the file line of each row (from 1)

  /// The column's index, or nullopt when the header has none of that name.
  std::optional<std::size_t> column(const std::string& name) const;
  /// Row `row`'s cell in `column` as a finite number; io::FileError naming the file, the line and
  /// the column otherwise.
  double number(std::size_t row, std::size_t column) const;
  /// "FILE: line N" of a row, for messages.
  std::string where(std::size_t row) const;
};

/// Reads a CSV file with a header row; blank lines are skipped. io::FileError when it cannot be
/// opened, has no header, repeats a column name or has a row of another length than the header.
CsvTable read_csv_table(const std::string& path);

}  // namespace solepath::pipeline
