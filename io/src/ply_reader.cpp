// Native PLY reader (Turk's PLY 1.0: a text header of elements and typed properties, then the
// data as text or binary of either byte order). Positions are kept at the file's precision
// (assimp reads everything as float32), so our own double-precision dumps read back exactly.
#include "readers.hpp"
#include "solepath/io/error.hpp"
#include "solepath/io/message_text.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>

namespace solepath::io::detail {

namespace {

enum class Type { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

std::optional<Type> type_from_name(std::string_view name) {
  static const std::pair<std::string_view, Type> names[] = {
      {"char", Type::int8},     {"int8", Type::int8},       {"uchar", Type::uint8},
      {"uint8", Type::uint8},   {"short", Type::int16},     {"int16", Type::int16},
      {"ushort", Type::uint16}, {"uint16", Type::uint16},   {"int", Type::int32},
      {"int32", Type::int32},   {"uint", Type::uint32},     {"uint32", Type::uint32},
      {"float", Type::float32}, {"float32", Type::float32}, {"double", Type::float64},
      {"float64", Type::float64}};
  for (const auto& [n, t] : names) {
    if (n == name) return t;
  }
  return std::nullopt;
}

std::size_t type_size(Type t) {
  switch (t) {
    case Type::int8:
    case Type::uint8:
      return 1;
    case Type::int16:
    case Type::uint16:
      return 2;
    case Type::int32:
    case Type::uint32:
    case Type::float32:
      return 4;
    case Type::float64:
      return 8;
  }
  return 1;
}

bool is_integer(Type t) { return t != Type::float32 && t != Type::float64; }

struct Property {
  std::string name;
  Type type = Type::float32;  ///< the value type, or the item type of a list
  bool list = false;
  Type count_type = Type::uint8;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
  std::size_t min_bytes() const {  ///< smallest binary size of one element
    std::size_t n = 0;
    for (const auto& p : properties) n += p.list ? type_size(p.count_type) : type_size(p.type);
    return n;
  }
};

enum class Encoding { ascii, little, big };

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

/// Reads the data section value by value, as text or binary.
class DataCursor {
 public:
  DataCursor(std::string_view data, Encoding encoding, const std::string& path)
      : data_(data), encoding_(encoding), path_(path) {}

  double value(Type type, const char* what) {
    if (encoding_ == Encoding::ascii) return text_value(type, what);
    const std::size_t n = type_size(type);
    if (pos_ + n > data_.size()) end_of_file(what);
    unsigned char b[8];
    std::memcpy(b, data_.data() + pos_, n);
    pos_ += n;
    if (encoding_ == Encoding::big) std::reverse(b, b + n);
    switch (type) {
      case Type::int8: return static_cast<std::int8_t>(b[0]);
      case Type::uint8: return b[0];
      case Type::int16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
      case Type::uint16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
      case Type::int32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
      case Type::uint32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
      case Type::float32: { float v; std::memcpy(&v, b, 4); return v; }
      case Type::float64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0;
  }

  std::size_t remaining() const { return data_.size() - pos_; }

  /// Which element is being read, for the messages.
  void at(const std::string& element, std::uint64_t index, std::uint64_t count) {
    element_ = &element;
    index_ = index;
    count_ = count;
  }

  [[noreturn]] void end_of_file(const char*) const {
    throw FileError(path_ + ": the PLY data ends in " + where() + " (truncated, or the header " +
                    "declares more elements than the file has)");
  }

 private:
  std::string_view data_;
  Encoding encoding_;
  const std::string& path_;
  std::size_t pos_ = 0;
  const std::string* element_ = nullptr;
  std::uint64_t index_ = 0, count_ = 0;

  std::string where() const {
    if (!element_) return "the data";
    return *element_ + " " + std::to_string(index_) + " of " + std::to_string(count_);
  }

  double text_value(Type type, const char* what) {
    while (pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
    if (pos_ >= data_.size()) end_of_file(what);
    const char* begin = data_.data() + pos_;
    const char* end = data_.data() + data_.size();
    double v = 0;
    auto result = std::from_chars(begin, end, v);
    if (result.ec != std::errc()) {
      // The word that is not a number (at most 16 bytes), made printable: the message is one line.
      std::size_t shown = 0;
      while (shown < 16 && begin + shown < end &&
             !std::isspace(static_cast<unsigned char>(begin[shown]))) {
        ++shown;
      }
      throw FileError(path_ + ": PLY: '" + one_line({begin, shown}) + "' in " + where() +
                      " is not a number");
    }
    if (is_integer(type) && v != std::floor(v)) {
      throw FileError(path_ + ": PLY: a non-integer value in " + where() + " (" + what + ")");
    }
    pos_ = static_cast<std::size_t>(result.ptr - data_.data());
    return v;
  }
};

/// The header: how the data is encoded, its elements, and where the data starts.
struct PlyHeader {
  Encoding encoding = Encoding::ascii;
  std::vector<Element> elements;
  std::size_t data_start = 0;  ///< offset of the first data byte (may be the file's size)
};

/// A `property` line's words; `where` starts the message for a bad one ("FILE: PLY header line
/// N: ").
Property parse_property(const std::vector<std::string_view>& words, const std::string& where) {
  auto bad = [&](const std::string& why) { throw FileError(where + why); };
  Property p;
  if (words.size() == 5 && words[1] == "list") {
    const auto count_type = type_from_name(words[2]);
    const auto item_type = type_from_name(words[3]);
    if (!count_type || !item_type || !is_integer(*count_type)) bad("bad list types");
    p.list = true;
    p.count_type = *count_type;
    p.type = *item_type;
    p.name = words[4];
  } else if (words.size() == 3) {
    const auto type = type_from_name(words[1]);
    if (!type) bad("unknown type '" + std::string(words[1]) + "'");
    p.type = *type;
    p.name = words[2];
  } else {
    bad("expected 'property TYPE NAME' or 'property list TYPE TYPE NAME'");
  }
  return p;
}

PlyHeader parse_header(std::string_view bytes, const std::string& path) {
  const std::size_t header_end = bytes.find("end_header");
  if (bytes.substr(0, 3) != "ply" || header_end == std::string_view::npos) {
    throw FileError(path + ": not a PLY file (no 'ply' ... 'end_header' header)");
  }
  PlyHeader header;
  header.data_start = bytes.find('\n', header_end);
  if (header.data_start == std::string_view::npos) {
    throw FileError(path + ": PLY: no data after the header");
  }
  ++header.data_start;

  bool have_format = false;
  std::size_t line_start = 0, line_number = 0;
  while (line_start < header_end) {
    ++line_number;
    std::size_t line_end = bytes.find('\n', line_start);
    const std::string_view line = bytes.substr(line_start, line_end - line_start);
    line_start = line_end + 1;
    const auto words = split_words(line);
    const std::string where = path + ": PLY header line " + std::to_string(line_number) + ": ";
    auto bad = [&](const std::string& why) { throw FileError(where + why); };
    if (words.empty() || words[0] == "comment" || words[0] == "obj_info" || words[0] == "ply") {
      continue;
    }
    if (words[0] == "format") {
      if (words.size() < 2) bad("format without a name");
      if (words[1] == "ascii") header.encoding = Encoding::ascii;
      else if (words[1] == "binary_little_endian") header.encoding = Encoding::little;
      else if (words[1] == "binary_big_endian") header.encoding = Encoding::big;
      else bad("unknown format '" + std::string(words[1]) + "'");
      have_format = true;
    } else if (words[0] == "element") {
      if (words.size() != 3) bad("expected 'element NAME COUNT'");
      Element e;
      e.name = words[1];
      const auto [end, ec] = std::from_chars(words[2].data(), words[2].data() + words[2].size(), e.count);
      if (ec != std::errc() || end != words[2].data() + words[2].size()) {
        bad("element count '" + std::string(words[2]) + "' is not a count");
      }
      header.elements.push_back(std::move(e));
    } else if (words[0] == "property") {
      if (header.elements.empty()) bad("a property before any element");
      header.elements.back().properties.push_back(parse_property(words, where));
    } else {
      bad("unknown keyword '" + std::string(words[0].substr(0, 32)) + "'");
    }
  }
  if (!have_format) throw FileError(path + ": PLY header has no 'format' line");
  return header;
}

/// The elements and properties a mesh is made of.
struct MeshLayout {
  const Element* vertex = nullptr;
  const Element* face = nullptr;     ///< null for a point set
  int xyz[3] = {-1, -1, -1};         ///< indices of the vertex's x, y, z properties
  int index_list = -1;               ///< index of the face's vertex_indices list
};

MeshLayout find_layout(const std::vector<Element>& elements, const std::string& path) {
  MeshLayout layout;
  for (const auto& e : elements) {
    if (e.name == "vertex" && !layout.vertex) layout.vertex = &e;
    if (e.name == "face" && !layout.face) layout.face = &e;
  }
  if (!layout.vertex) throw FileError(path + ": PLY without a vertex element");
  for (std::size_t i = 0; i < layout.vertex->properties.size(); ++i) {
    const auto& p = layout.vertex->properties[i];
    for (int k = 0; k < 3; ++k) {
      if (!p.list && p.name == std::string(1, static_cast<char>('x' + k))) {
        layout.xyz[k] = static_cast<int>(i);
      }
    }
  }
  if (layout.xyz[0] < 0 || layout.xyz[1] < 0 || layout.xyz[2] < 0) {
    throw FileError(path + ": PLY vertex element has no x, y, z properties");
  }
  if (layout.face) {
    for (std::size_t i = 0; i < layout.face->properties.size(); ++i) {
      const auto& p = layout.face->properties[i];
      if (p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) {
        layout.index_list = static_cast<int>(i);
        break;
      }
    }
    if (layout.index_list < 0) throw FileError(path + ": PLY face element has no vertex_indices list");
    if (!is_integer(layout.face->properties[layout.index_list].type)) {
      throw FileError(path + ": PLY vertex_indices are not integers");
    }
  }
  return layout;
}

/// The counts must fit in the file before anything is reserved.
void require_counts_fit(const PlyHeader& header, std::size_t data_bytes, const std::string& path) {
  for (const auto& e : header.elements) {
    // Binary: the fixed part of every element; text: at least one digit and a separator per value.
    const std::size_t per_element = header.encoding == Encoding::ascii
                                        ? 2 * std::max<std::size_t>(1, e.properties.size())
                                        : e.min_bytes();
    if (per_element > 0 && e.count > data_bytes / per_element) {
      throw FileError(path + ": PLY declares " + std::to_string(e.count) + " " + e.name +
                      " elements but its " + std::to_string(data_bytes) +
                      " data bytes hold at most " + std::to_string(data_bytes / per_element));
    }
  }
}

/// Reads the data section into a mesh (or a point set), element by element.
class DataReader {
 public:
  DataReader(std::string_view data, const PlyHeader& header, const MeshLayout& layout,
             const std::string& path)
      : cursor_(data, header.encoding, path), header_(header), layout_(layout), path_(path),
        point_set_(!layout.face || layout.face->count == 0),
        welder_(point_set_ ? 0 : static_cast<std::size_t>(layout.vertex->count)) {}

  RawMesh read() {
    for (const auto& e : header_.elements) {
      // An element without properties has no data, however large its count (a loop over 2^64
      // empty elements would never end).
      if (e.properties.empty()) continue;
      reserve(e);
      for (std::uint64_t i = 0; i < e.count; ++i) read_element(e, i);
    }
    raw_.faces_in_file = layout_.face ? static_cast<std::size_t>(layout_.face->count) : 0;
    if (!point_set_) raw_.mesh.vertices = welder_.take_vertices();
    if (short_faces_ > 0) {
      raw_.warnings.push_back(std::to_string(short_faces_) + " faces with fewer than 3 corners dropped");
    }
    return std::move(raw_);
  }

 private:
  DataCursor cursor_;
  const PlyHeader& header_;
  const MeshLayout& layout_;
  const std::string& path_;
  const bool point_set_;
  Welder welder_;
  RawMesh raw_;
  std::vector<std::int32_t> remap_;  ///< file vertex -> welded vertex
  std::size_t short_faces_ = 0;

  void reserve(const Element& e) {
    if (&e == layout_.vertex) {
      if (e.count > 0x7FFFFFFEu) throw FileError(path_ + ": PLY has more than 2^31 vertices");
      if (point_set_) raw_.points.reserve(e.count);
      else remap_.reserve(e.count);
    }
    if (&e == layout_.face) raw_.mesh.triangles.reserve(e.count);
  }

  void read_element(const Element& e, std::uint64_t i) {
    const bool is_vertex = &e == layout_.vertex, is_face = &e == layout_.face;
    cursor_.at(e.name, i, e.count);
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const Property& prop = e.properties[k];
      if (prop.list) {
        read_list(e, i, prop, is_face && static_cast<int>(k) == layout_.index_list);
        continue;
      }
      const double v = cursor_.value(prop.type, e.name.c_str());
      if (is_vertex) {
        for (int c = 0; c < 3; ++c) {
          if (layout_.xyz[c] == static_cast<int>(k)) p[c] = v;
        }
      }
    }
    if (!is_vertex) return;
    if (!p.allFinite()) {
      throw FileError(path_ + ": PLY vertex " + std::to_string(i) +
                      " has a coordinate that is not a finite number");
    }
    if (point_set_) raw_.points.push_back(p);
    else remap_.push_back(welder_.add(p));
  }

  /// A list property; for a face's corners (`corners`), its triangles.
  void read_list(const Element& e, std::uint64_t i, const Property& prop, bool corners) {
    const double n = cursor_.value(prop.count_type, e.name.c_str());
    if (n < 0) throw FileError(path_ + ": PLY: a negative list length in " + e.name);
    // Compared as a double first: an ASCII length such as 1e300 does not fit a size_t.
    if (n > static_cast<double>(cursor_.remaining())) cursor_.end_of_file(e.name.c_str());
    const auto count = static_cast<std::size_t>(n);
    std::int32_t first = 0, previous = 0;
    for (std::size_t j = 0; j < count; ++j) {
      const double v = cursor_.value(prop.type, e.name.c_str());
      if (!corners) continue;
      if (v < 0 || v >= static_cast<double>(remap_.size())) {
        // Shortest form of the value (to_chars): an ASCII index may be far outside long long.
        char shown[32];
        const auto written = std::to_chars(shown, shown + sizeof shown, v).ptr;
        throw FileError(path_ + ": PLY face " + std::to_string(i) + " refers to vertex " +
                        std::string(shown, written) + " (the file has " +
                        std::to_string(remap_.size()) + ")");
      }
      const std::int32_t index = remap_[static_cast<std::size_t>(v)];
      // Polygons become fans (0, j-1, j), as assimp's triangulation does for convex ones.
      if (j == 0) first = index;
      else if (j >= 2) raw_.mesh.triangles.emplace_back(first, previous, index);
      previous = index;
    }
    if (corners && count < 3) ++short_faces_;
  }
};

}  // namespace

RawMesh read_ply(std::string_view bytes, const std::string& path) {
  const PlyHeader header = parse_header(bytes, path);
  const MeshLayout layout = find_layout(header.elements, path);
  const std::size_t data_start = std::min(bytes.size(), header.data_start);
  require_counts_fit(header, bytes.size() - data_start, path);
  return DataReader(bytes.substr(data_start), header, layout, path).read();
}

}  // namespace solepath::io::detail
