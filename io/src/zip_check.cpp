#include "zip_check.hpp"

#include "solepath/io/error.hpp"
#include "solepath/io/message_text.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace solepath::io::detail {

namespace {

std::uint32_t u16(std::string_view b, std::size_t at) {
  return static_cast<unsigned char>(b[at]) | static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 1])) << 8;
}
std::uint32_t u32(std::string_view b, std::size_t at) { return u16(b, at) | u16(b, at + 2) << 16; }

/// CRC-32 and length of an entry's data, inflated in chunks (nothing kept: a small archive may
/// declare gigabytes), stopping once more than `limit` bytes come out.
bool inflate_crc(std::string_view data, bool deflated, std::uint64_t limit, std::uint32_t& crc,
                 std::uint64_t& length) {
  crc = static_cast<std::uint32_t>(crc32(0L, Z_NULL, 0));
  length = 0;
  if (!deflated) {
    crc = static_cast<std::uint32_t>(
        crc32(crc, reinterpret_cast<const Bytef*>(data.data()), static_cast<uInt>(data.size())));
    length = data.size();
    return true;
  }
  z_stream z{};
  if (inflateInit2(&z, -MAX_WBITS) != Z_OK) return false;  // raw deflate, as ZIP stores it
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  z.avail_in = static_cast<uInt>(data.size());
  unsigned char out[1 << 15];
  int status = Z_OK;
  while (status == Z_OK && length <= limit) {
    z.next_out = out;
    z.avail_out = sizeof out;
    status = inflate(&z, Z_NO_FLUSH);
    const std::size_t produced = sizeof out - z.avail_out;
    crc = static_cast<std::uint32_t>(crc32(crc, out, static_cast<uInt>(produced)));
    length += produced;
    if (status == Z_BUF_ERROR && produced == 0) break;  // input ended before the stream did
  }
  inflateEnd(&z);
  return status == Z_STREAM_END;
}

}  // namespace

void check_zip(std::string_view bytes, const std::string& path) {
  auto bad = [&](const std::string& why) {
    throw FileError(path + ": damaged 3MF (ZIP) archive: " + one_line(why));
  };
  // End of central directory: 22 bytes and a comment of at most 65535, at the end of the file.
  constexpr std::size_t kEnd = 22;
  if (bytes.size() < kEnd) bad("too short for a ZIP archive");
  std::size_t end = std::string_view::npos;
  const std::size_t lowest = bytes.size() > kEnd + 0xFFFF ? bytes.size() - kEnd - 0xFFFF : 0;
  for (std::size_t at = bytes.size() - kEnd + 1; at-- > lowest;) {
    if (u32(bytes, at) == 0x06054b50) {
      end = at;
      break;
    }
  }
  if (end == std::string_view::npos) bad("no end of central directory record");
  const std::uint32_t entries = u16(bytes, end + 10);
  const std::uint64_t directory = u32(bytes, end + 16);
  if (entries == 0xFFFF || directory == 0xFFFFFFFF) bad("ZIP64 archives are not supported");
  std::uint64_t at = directory;
  for (std::uint32_t e = 0; e < entries; ++e) {
    if (at + 46 > end || u32(bytes, at) != 0x02014b50) bad("central directory entry " + std::to_string(e) + " is broken");
    const std::uint32_t flags = u16(bytes, at + 8), method = u16(bytes, at + 10);
    const std::uint32_t crc = u32(bytes, at + 16);
    const std::uint64_t packed = u32(bytes, at + 20), size = u32(bytes, at + 24);
    const std::uint32_t name_length = u16(bytes, at + 28);
    const std::uint64_t local = u32(bytes, at + 42);
    if (at + 46 + name_length > end) bad("central directory entry " + std::to_string(e) + " is broken");
    const std::string name(bytes.substr(at + 46, name_length));
    at += 46 + name_length + u16(bytes, at + 30) + u16(bytes, at + 32);
    if (flags & 1) bad("entry '" + name + "' is encrypted");
    if (method != 0 && method != 8) bad("entry '" + name + "' uses compression method " + std::to_string(method));
    if (packed == 0xFFFFFFFF || size == 0xFFFFFFFF) bad("ZIP64 archives are not supported");
    if (local + 30 > bytes.size() || u32(bytes, local) != 0x04034b50) bad("entry '" + name + "' has no local header");
    const std::uint64_t data = local + 30 + u16(bytes, local + 26) + u16(bytes, local + 28);
    if (data + packed > bytes.size()) bad("entry '" + name + "' is truncated");
    std::uint32_t found_crc = 0;
    std::uint64_t found_size = 0;
    const bool complete = inflate_crc(bytes.substr(data, packed), method == 8, size, found_crc, found_size);
    if (!complete || found_size != size || found_crc != crc) bad("entry '" + name + "' fails its CRC-32 or size check");
  }
}

}  // namespace solepath::io::detail
