// The small CSV files the commands read (csv_table.hpp).
#include "csv_table.hpp"

#include "solepath/io/error.hpp"
#include "solepath/io/message_text.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace solepath::pipeline {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(0, 1);
    cells.push_back(cell);
  }
  return cells;
}

std::optional<double> parse_finite_number(const std::string& cell) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(cell, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used == 0 || used != cell.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<std::size_t> CsvTable::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) return std::nullopt;
  return static_cast<std::size_t>(it - header.begin());
}

std::string CsvTable::where(std::size_t row) const {
  return origin + ": line " + std::to_string(lines[row]);
}

double CsvTable::number(std::size_t row, std::size_t column) const {
  const std::string& cell = rows[row][column];
  const std::optional<double> value = parse_finite_number(cell);
  if (!value) {
    throw io::FileError(where(row) + ": " + header[column] + " '" + io::one_line(cell) +
                        "' is not a finite number");
  }
  return *value;
}

CsvTable read_csv_table(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw io::FileError(path + ": cannot open");
  CsvTable table;
  table.origin = path;
  std::string line;
  std::size_t line_number = 0;
  while (table.header.empty() && std::getline(file, line)) {
    ++line_number;
    if (line.find_first_not_of(" \r\t") != std::string::npos) table.header = split_csv_line(line);
  }
  if (table.header.empty()) throw io::FileError(path + ": empty, expected a header row");
  std::set<std::string> names;
  for (const std::string& name : table.header) {
    if (!names.insert(name).second) {
      throw io::FileError(path + ": the header names column '" + io::one_line(name) + "' twice");
    }
  }
  while (std::getline(file, line)) {
    ++line_number;
    if (line.find_first_not_of(" \r\t") == std::string::npos) continue;
    std::vector<std::string> cells = split_csv_line(line);
    if (cells.size() != table.header.size()) {
      throw io::FileError(path + ": line " + std::to_string(line_number) + ": " +
                          std::to_string(cells.size()) + " cells, the header has " +
                          std::to_string(table.header.size()));
    }
    table.rows.push_back(std::move(cells));
    table.lines.push_back(line_number);
  }
  if (file.bad()) throw io::FileError(path + ": read error");
  return table;
}

}  // namespace solepath::pipeline
