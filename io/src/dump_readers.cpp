#include "solepath/io/dump_readers.hpp"

#include "solepath/io/error.hpp"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

namespace solepath::io {

std::string read_file_bytes(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw FileError(file.string() + ": no such file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FileError(file.string() + ": cannot open");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw FileError(file.string() + ": read failed");
  return bytes.str();
}

// ---------------------------------------------------------------------------------------------
// CSV

namespace {

/// Splits the text into rows of cells. A quoted cell may hold ',', '"' (doubled) and newlines.
std::vector<std::vector<std::string>> split_csv(std::string_view text, const std::string& origin) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false, cell_started = false;
  std::size_t line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          cell += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        cell += c;
      }
      continue;
    }
    if (c == '"' && !cell_started) {
      quoted = true;
      cell_started = true;
    } else if (c == ',') {
      row.push_back(std::move(cell));
      cell.clear();
      cell_started = false;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      row.push_back(std::move(cell));
      cell.clear();
      cell_started = false;
      rows.push_back(std::move(row));
      row.clear();
      ++line;
    } else {
      cell += c;
      cell_started = true;
    }
  }
  if (quoted) throw FileError(origin + ": line " + std::to_string(line) + ": unterminated quote");
  if (cell_started || !row.empty()) {  // a last row without its newline
    row.push_back(std::move(cell));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

CsvTable CsvTable::parse(std::string_view text, const std::string& origin) {
  CsvTable table;
  table.origin_ = origin;
  auto rows = split_csv(text, origin);
  if (rows.empty()) throw FileError(origin + ": empty CSV (no header row)");
  table.header_ = std::move(rows.front());
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (rows[r].size() != table.header_.size()) {
      throw FileError(origin + ": line " + std::to_string(r + 1) + " has " +
                      std::to_string(rows[r].size()) + " cells, the header " +
                      std::to_string(table.header_.size()));
    }
    table.cells_.push_back(std::move(rows[r]));
  }
  return table;
}

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t c = 0; c < header_.size(); ++c) {
    if (header_[c] == name) return c;
  }
  throw FileError(origin_ + ": no column '" + name + "'");
}

void CsvTable::fail(std::size_t row, std::size_t column, const std::string& problem) const {
  // Line numbers count the header as line 1, as an editor shows them.
  throw FileError(origin_ + ": line " + std::to_string(row + 2) + ", column '" + header_[column] +
                  "': " + problem);
}

const std::string& CsvTable::text(std::size_t row, std::size_t column) const {
  if (row >= cells_.size() || column >= header_.size()) {
    throw FileError(origin_ + ": cell " + std::to_string(row) + "," + std::to_string(column) +
                    " is outside the table");
  }
  return cells_[row][column];
}

double CsvTable::number(std::size_t row, std::size_t column) const {
  const std::string& cell = text(row, column);
  // from_chars reads "nan", "inf" and "-inf" too, and never depends on the locale.
  double value = 0;
  const char* end = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(cell.data(), end, value);
  if (ec != std::errc() || ptr != end || cell.empty()) fail(row, column, "'" + cell + "' is not a number");
  return value;
}

long long CsvTable::integer(std::size_t row, std::size_t column) const {
  const std::string& cell = text(row, column);
  long long value = 0;
  const char* end = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(cell.data(), end, value);
  if (ec != std::errc() || ptr != end || cell.empty()) fail(row, column, "'" + cell + "' is not an integer");
  return value;
}

std::vector<double> CsvTable::numbers(const std::string& name) const {
  const std::size_t c = column(name);
  std::vector<double> values(rows());
  for (std::size_t r = 0; r < rows(); ++r) values[r] = number(r, c);
  return values;
}

CsvTable read_csv(const std::filesystem::path& file) {
  return CsvTable::parse(read_file_bytes(file), file.string());
}

// ---------------------------------------------------------------------------------------------
// PLY

namespace {

enum class Scalar { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

bool scalar_from_name(const std::string& name, Scalar& type) {
  static constexpr struct {
    const char* name;
    Scalar type;
  } kNames[] = {{"char", Scalar::int8},     {"int8", Scalar::int8},       {"uchar", Scalar::uint8},
                {"uint8", Scalar::uint8},   {"short", Scalar::int16},     {"int16", Scalar::int16},
                {"ushort", Scalar::uint16}, {"uint16", Scalar::uint16},   {"int", Scalar::int32},
                {"int32", Scalar::int32},   {"uint", Scalar::uint32},     {"uint32", Scalar::uint32},
                {"float", Scalar::float32}, {"float32", Scalar::float32}, {"double", Scalar::float64},
                {"float64", Scalar::float64}};
  for (const auto& entry : kNames) {
    if (name == entry.name) {
      type = entry.type;
      return true;
    }
  }
  return false;
}

std::size_t scalar_size(Scalar type) {
  switch (type) {
    case Scalar::int8:
    case Scalar::uint8: return 1;
    case Scalar::int16:
    case Scalar::uint16: return 2;
    case Scalar::int32:
    case Scalar::uint32:
    case Scalar::float32: return 4;
    case Scalar::float64: return 8;
  }
  return 0;
}

struct Property {
  std::string name;
  Scalar type = Scalar::float64;
  bool list = false;
  Scalar count_type = Scalar::uint8;
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

/// Reads binary little-endian values with bounds checks.
class Body {
 public:
  Body(std::string_view bytes, std::size_t offset, const std::string& origin)
      : bytes_(bytes), at_(offset), origin_(origin) {}

  double read(Scalar type) {
    static_assert(std::endian::native == std::endian::little);
    const std::size_t size = scalar_size(type);
    if (at_ + size > bytes_.size()) throw FileError(origin_ + ": the PLY body is truncated");
    const char* p = bytes_.data() + at_;
    at_ += size;
    switch (type) {
      case Scalar::int8: return get<std::int8_t>(p);
      case Scalar::uint8: return get<std::uint8_t>(p);
      case Scalar::int16: return get<std::int16_t>(p);
      case Scalar::uint16: return get<std::uint16_t>(p);
      case Scalar::int32: return get<std::int32_t>(p);
      case Scalar::uint32: return get<std::uint32_t>(p);
      case Scalar::float32: return get<float>(p);
      case Scalar::float64: return get<double>(p);
    }
    return 0;
  }

 private:
  std::string_view bytes_;
  std::size_t at_;
  const std::string& origin_;
  template <typename T>
  static double get(const char* p) {
    T value;
    std::memcpy(&value, p, sizeof(T));
    return static_cast<double>(value);
  }
};

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  std::string word;
  while (in >> word) out.push_back(word);
  return out;
}

}  // namespace

PlyData parse_ply_data(std::string_view bytes, const std::string& origin) {
  const std::string_view end_marker = "end_header\n";
  const std::size_t header_end = bytes.find(end_marker);
  if (bytes.substr(0, 4) != "ply\n" || header_end == std::string_view::npos) {
    throw FileError(origin + ": not a PLY file (no 'ply' ... 'end_header' header)");
  }
  std::vector<Element> elements;
  std::istringstream header{std::string(bytes.substr(0, header_end))};
  std::string line;
  bool binary_le = false;
  while (std::getline(header, line)) {
    const auto w = words(line);
    if (w.empty() || w[0] == "ply" || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "format") {
      if (w.size() < 2 || w[1] != "binary_little_endian") {
        throw FileError(origin + ": PLY format '" + (w.size() > 1 ? w[1] : "") +
                        "' is not supported here (solepath's dumps are binary_little_endian)");
      }
      binary_le = true;
    } else if (w[0] == "element" && w.size() == 3) {
      Element element;
      element.name = w[1];
      try {
        element.count = std::stoull(w[2]);
      } catch (const std::exception&) {
        throw FileError(origin + ": bad element count in '" + line + "'");
      }
      elements.push_back(element);
    } else if (w[0] == "property" && !elements.empty()) {
      Property property;
      bool ok = false;
      if (w.size() == 5 && w[1] == "list") {
        property.list = true;
        property.name = w[4];
        ok = scalar_from_name(w[2], property.count_type) && scalar_from_name(w[3], property.type);
      } else if (w.size() == 3) {
        property.name = w[2];
        ok = scalar_from_name(w[1], property.type);
      }
      if (!ok) throw FileError(origin + ": unsupported PLY property line '" + line + "'");
      elements.back().properties.push_back(property);
    } else {
      throw FileError(origin + ": unexpected PLY header line '" + line + "'");
    }
  }
  if (!binary_le) throw FileError(origin + ": PLY header has no format line");

  PlyData data;
  Body body(bytes, header_end + end_marker.size(), origin);
  for (const Element& element : elements) {
    // No properties, no data: skipped, so a huge count cannot spin on nothing.
    if (element.properties.empty()) continue;
    const bool is_vertex = element.name == "vertex", is_face = element.name == "face";
    int xyz[3] = {-1, -1, -1}, nxyz[3] = {-1, -1, -1}, indices = -1;
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const std::string& name = element.properties[p].name;
      static const char* kAxes[3] = {"x", "y", "z"};
      static const char* kNormals[3] = {"nx", "ny", "nz"};
      for (int k = 0; k < 3; ++k) {
        if (name == kAxes[k]) xyz[k] = static_cast<int>(p);
        if (name == kNormals[k]) nxyz[k] = static_cast<int>(p);
      }
      if (element.properties[p].list && indices < 0 &&
          (name == "vertex_indices" || name == "vertex_index")) {
        indices = static_cast<int>(p);
      }
    }
    if (is_vertex && (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0)) {
      throw FileError(origin + ": the vertex element lacks x, y or z");
    }
    const bool with_normals = is_vertex && nxyz[0] >= 0 && nxyz[1] >= 0 && nxyz[2] >= 0;
    if (is_vertex) {
      // A count the body cannot hold is an error before any allocation.
      data.points.reserve(std::min<std::size_t>(element.count, bytes.size() / 3));
      if (with_normals) data.normals.reserve(data.points.capacity());
    }
    std::vector<double> scalars(element.properties.size());
    std::vector<int> polygon;
    for (std::size_t i = 0; i < element.count; ++i) {
      polygon.clear();
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const Property& property = element.properties[p];
        if (!property.list) {
          scalars[p] = body.read(property.type);
          continue;
        }
        const double count = body.read(property.count_type);
        // Negated so that a NaN (a float count type) is refused too.
        if (!(count >= 0 && count <= 1e6)) throw FileError(origin + ": bad list length in the PLY body");
        for (int k = 0; k < static_cast<int>(count); ++k) {
          const double value = body.read(property.type);
          if (!(is_face && static_cast<int>(p) == indices)) continue;
          // Checked before the conversion to int, which a value outside int's range (or a NaN,
          // from a float index type) would make undefined.
          if (!(value >= 0 && value < 2147483647.0)) {
            throw FileError(origin + ": a face refers to a vertex that does not exist");
          }
          polygon.push_back(static_cast<int>(value));
        }
      }
      if (is_vertex) {
        data.points.emplace_back(scalars[xyz[0]], scalars[xyz[1]], scalars[xyz[2]]);
        if (with_normals) data.normals.emplace_back(scalars[nxyz[0]], scalars[nxyz[1]], scalars[nxyz[2]]);
      } else if (is_face) {
        for (std::size_t k = 2; k < polygon.size(); ++k) {
          data.triangles.emplace_back(polygon[0], polygon[k - 1], polygon[k]);
        }
      }
    }
  }
  const auto vertex_count = static_cast<long long>(data.points.size());
  for (const auto& t : data.triangles) {
    if (t.minCoeff() < 0 || t.maxCoeff() >= vertex_count) {
      throw FileError(origin + ": a face refers to a vertex that does not exist");
    }
  }
  return data;
}

PlyData read_ply_data(const std::filesystem::path& file) {
  return parse_ply_data(read_file_bytes(file), file.string());
}

}  // namespace solepath::io
