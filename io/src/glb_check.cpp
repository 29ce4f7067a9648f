#include "glb_check.hpp"

#include "solepath/io/error.hpp"

#include <cstdint>
#include <cstring>

namespace solepath::io::detail {

void check_glb(std::string_view bytes, const std::string &path) {
  auto u32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at,
                4); // little-endian, as the host (static_assert in stl_reader)
    return v;
  };
  auto bad = [&](const std::string &why) {
    throw FileError(path + ": not a valid GLB file: " + why);
  };
  if (bytes.size() < 12 || bytes.substr(0, 4) != "glTF")
    bad("no 12-byte header starting with 'glTF'");
  const std::uint32_t version = u32(4), length = u32(8);
  if (length != bytes.size()) {
    bad("the header gives a length of " + std::to_string(length) +
        " bytes, the file has " + std::to_string(bytes.size()));
  }
  if (version != 2)
    return; // glTF 1.0 binary: one content block, its length checked by assimp
  std::uint64_t at = 12;
  for (int chunk = 0; at < length; ++chunk) {
    if (at + 8 > length)
      bad("chunk " + std::to_string(chunk) + " has no complete header");
    const std::uint64_t size = u32(at);
    if (chunk == 0 && u32(at + 4) != 0x4E4F534Au)
      bad("the first chunk is not JSON");
    if (at + 8 + size > length)
      bad("chunk " + std::to_string(chunk) + " runs past the end of the file");
    at += 8 + size;
  }
}

} // namespace solepath::io::detail
