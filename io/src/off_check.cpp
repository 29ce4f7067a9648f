#include "off_check.hpp"

#include "solepath/io/error.hpp"
#include "solepath/io/message_text.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <vector>

namespace solepath::io::detail {

void check_off(std::string_view bytes, const std::string &path) {
  std::size_t pos = 0, line = 1;
  auto fail = [&](const std::string &why) {
    throw FileError(path + ": OFF line " + std::to_string(line) + ": " + why);
  };
  // The words of the next line that has any (comments and blank lines skipped).
  auto next_line = [&]() -> std::vector<std::string_view> {
    std::vector<std::string_view> words;
    while (words.empty() && pos < bytes.size()) {
      std::size_t end = bytes.find('\n', pos);
      if (end == std::string_view::npos)
        end = bytes.size();
      std::string_view text = bytes.substr(pos, end - pos);
      if (const std::size_t hash = text.find('#');
          hash != std::string_view::npos) {
        text = text.substr(0, hash);
      }
      if (words.empty() && pos > 0)
        ++line;
      pos = end + 1;
      std::size_t i = 0;
      while (i < text.size()) {
        while (i < text.size() &&
               std::isspace(static_cast<unsigned char>(text[i])))
          ++i;
        const std::size_t start = i;
        while (i < text.size() &&
               !std::isspace(static_cast<unsigned char>(text[i])))
          ++i;
        if (i > start)
          words.push_back(text.substr(start, i - start));
      }
    }
    return words;
  };
  auto number = [&](std::string_view word) {
    double value = 0;
    const auto [end, ec] =
        std::from_chars(word.data(), word.data() + word.size(), value);
    if (ec != std::errc() || end != word.data() + word.size() ||
        !std::isfinite(value)) {
      fail("'" + one_line(word.substr(0, 32)) + "' is not a finite number");
    }
    return value;
  };
  auto count = [&](std::string_view word, std::uint64_t most) {
    const double value = number(word);
    if (value < 0 || value != std::floor(value) ||
        value > static_cast<double>(most)) {
      fail("'" + one_line(word.substr(0, 32)) + "' is not a count up to " +
           std::to_string(most));
    }
    return static_cast<std::uint64_t>(value);
  };

  std::vector<std::string_view> words = next_line();
  if (words.empty() || words[0] != "OFF")
    fail("an OFF file starts with the word OFF");
  words.erase(words.begin());
  if (words.empty())
    words = next_line();
  if (words.size() != 3)
    fail("expected the counts 'NV NF NE'");
  // Each vertex and face takes a line of at least 2 bytes: larger counts cannot
  // be in the file.
  const std::uint64_t vertices = count(words[0], bytes.size() / 2);
  const std::uint64_t faces = count(words[1], bytes.size() / 2);
  count(words[2], UINT32_MAX);
  for (std::uint64_t v = 0; v < vertices; ++v) {
    words = next_line();
    if (words.size() != 3)
      fail("vertex " + std::to_string(v) + ": expected x y z");
    for (const auto &w : words)
      number(w);
  }
  for (std::uint64_t f = 0; f < faces; ++f) {
    words = next_line();
    if (words.empty())
      fail("the file ends before face " + std::to_string(f));
    const std::uint64_t corners = count(words[0], words.size() - 1);
    // After the corners, an optional colour: 3 or 4 numbers.
    const std::size_t extra = words.size() - 1 - corners;
    if (corners < 3 || (extra != 0 && extra != 3 && extra != 4)) {
      fail("face " + std::to_string(f) +
           ": expected N >= 3, N vertex indices and an optional colour");
    }
    if (vertices == 0)
      fail("face " + std::to_string(f) + " in a file without vertices");
    for (std::size_t k = 1; k <= corners; ++k)
      count(words[k], vertices - 1);
    for (std::size_t k = corners + 1; k < words.size(); ++k)
      number(words[k]);
  }
  if (!next_line().empty())
    fail("text after the last face");
}

} // namespace solepath::io::detail
