// Declarative options. Every options struct of the chain lists its fields once, in a function
// template `visit_fields(options, visitor)` beside the struct: key, member, unit, range or
// choices, one line of help. That one list drives the struct's validate() (check_fields below),
// the job reader and the effective config (pipeline/src/config.cpp), `solepath help config` and
// the docs tables (docs/architecture.md, "Adding an option").
//
// Header-only and free of any library but the standard one, so every module can declare its
// tables with it; it sits in the bottom module's include tree (target solepath::options).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace solepath::options {

/// One field as help and docs show it.
struct Info {
  std::string_view key;   ///< the key inside its section
  std::string_view unit;  ///< "mm", "deg", ...; empty for none
  std::string_view help;  ///< one line
  /// A derived field is not read from its own section: it holds the value of the option named
  /// here by its dotted key (tool.body_radius_mm copied into frames, say), and its errors name
  /// that key. Empty for an option of its own.
  std::string_view source = {};
};

/// The values a number may take: from min to max, either end open, and 0 too with `or_zero`
/// (0 meaning "off" or "use the other option"). Always finite.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;
  bool or_zero = false;

  bool contains(double value) const noexcept {
    if (!std::isfinite(value)) return false;
    if (or_zero && value == 0) return true;
    return (min_open ? value > min : value >= min) && (max_open ? value < max : value <= max);
  }

  /// "from 0 to 1000", "above 0", "0, or from 3 to 100000", ...
  std::string describe() const {
    std::ostringstream text;
    if (or_zero) text << "0, or ";
    const bool low = std::isfinite(min), high = std::isfinite(max);
    if (low && high && !min_open && !max_open) {
      text << "from " << min << " to " << max;
    } else {
      if (low) text << (min_open ? "above " : "at least ") << min;
      if (low && high) text << " and ";
      if (high) text << (max_open ? "below " : "at most ") << max;
      if (!low && !high) text << "finite";
    }
    return text.str();
  }
};

inline constexpr double kInf = std::numeric_limits<double>::infinity();
/// Common ranges.
inline constexpr Range kFinite{};
inline constexpr Range kNonNegative{0, kInf};
inline constexpr Range kPositive{0, kInf, true};

/// What a list field holds: exactly `count` items (0: any number), or none when `may_be_empty`;
/// an empty list is written as `empty_word` when one is given (cell.part_pose: auto).
struct ListShape {
  std::size_t count = 0;
  bool may_be_empty = false;
  std::string_view empty_word = {};
};

/// A number that may be left to the program: std::nullopt is written as `word` (cell.table_z_mm:
/// auto), the scalar counterpart of ListShape's empty_word. Visited by `number_or_word`.
struct NumberOrWord {
  std::string_view word;
};

/// One value of an enum field and the word that names it in job files and reports.
template <typename E>
struct Choice {
  E value;
  std::string_view name;
};

template <typename E, std::size_t N>
using Choices = std::array<Choice<E>, N>;

/// The word of an enum value ("" if the table lacks it, which check_fields refuses).
template <typename E, std::size_t N>
constexpr std::string_view name_of(const Choices<E, N>& choices, E value) noexcept {
  for (const auto& choice : choices) {
    if (choice.value == value) return choice.name;
  }
  return {};
}

/// "a, b or c".
template <typename E, std::size_t N>
std::string list_names(const Choices<E, N>& choices) {
  std::string text;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) text += i + 1 == N ? " or " : ", ";
    text += choices[i].name;
  }
  return text;
}

/// A field's value outside what its table allows. The message starts with the field's key: the
/// key inside its section, or for a derived field the dotted key of the option it comes from
/// (`qualified`), so that the caller knows whether to put the section in front.
class FieldError : public std::invalid_argument {
 public:
  FieldError(const std::string& key, bool qualified, const std::string& problem)
      : std::invalid_argument(key + " " + problem), qualified_(qualified) {}
  bool qualified() const noexcept { return qualified_; }

 private:
  bool qualified_;
};

/// The visitor behind check_fields: every number in its range, every list of its shape, every
/// enum value one the table names.
class Checker {
 public:
  template <typename T>
  void number(const Info& info, const T& value, Range range) const {
    if (!range.contains(static_cast<double>(value))) {
      fail(info, "= " + format(static_cast<double>(value)) + ": must be " + range.describe());
    }
  }
  template <typename T>
  void integer(const Info& info, const T& value, Range range) const {
    number(info, value, range);
  }
  void number_or_word(const Info& info, const std::optional<double>& value, NumberOrWord,
                      Range range) const {
    if (value) number(info, *value, range);
  }
  void flag(const Info&, const bool&) const {}
  void text(const Info&, const std::string&) const {}
  /// A mapping inside a section (export.flow_output): its own struct's validate() checks it.
  template <typename Options>
  void section(std::string_view name, const Options& options) const {
    try {
      options.validate();
    } catch (const FieldError& e) {
      if (e.qualified()) throw;
      throw FieldError(std::string(name) + "." + e.what(), false, "");
    } catch (const std::invalid_argument& e) {
      throw FieldError(std::string(name) + "." + e.what(), false, "");
    }
  }
  template <typename List>
  void numbers(const Info& info, const List& list, ListShape shape, Range range) const {
    const bool empty_ok = shape.may_be_empty && list.size() == 0;
    if (!empty_ok && shape.count > 0 && list.size() != shape.count) {
      fail(info, "must be a list of " + std::to_string(shape.count) + " numbers, not " +
                     std::to_string(list.size()));
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (!range.contains(list[i])) {
        // Built by appending: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
        std::string problem(1, '[');
        problem += std::to_string(i);
        problem += "] = ";
        problem += format(list[i]);
        problem += ": must be ";
        problem += range.describe();
        fail(info, problem);
      }
    }
  }
  void texts(const Info&, const std::vector<std::string>&) const {}
  /// A list of records, each a struct with its own visit_fields table (cell.obstacles): every
  /// item's fields checked, named `key[i].field`.
  template <typename Item>
  void records(const Info& info, const std::vector<Item>& items) const {
    for (std::size_t i = 0; i < items.size(); ++i) {
      Checker inner(prefix_ + std::string(info.key) + "[" + std::to_string(i) + "].");
      visit_fields(items[i], inner);
    }
  }
  template <typename E, std::size_t N>
  void choice(const Info& info, const E& value, const Choices<E, N>& choices) const {
    if (name_of(choices, value).empty()) {
      fail(info, "= " + std::to_string(static_cast<long long>(value)) + ": must be " +
                     list_names(choices));
    }
  }

  static std::string format(double value) {
    std::ostringstream text;
    text << value;
    return text.str();
  }

  Checker() = default;
  explicit Checker(std::string prefix) : prefix_(std::move(prefix)) {}

 private:
  std::string prefix_;  // "obstacles[0]." inside a list of records
  [[noreturn]] void fail(const Info& info, const std::string& problem) const {
    const bool derived = !info.source.empty();
    throw FieldError(derived ? std::string(info.source) : prefix_ + std::string(info.key), derived,
                     problem);
  }
};

/// Checks every field of `options` against its table; throws FieldError naming the first that
/// is out of range. The struct's validate() calls it first, then checks what relates its fields.
template <typename Options>
void check_fields(const Options& options) {
  Checker checker;
  visit_fields(options, checker);
}

}  // namespace solepath::options
