// SHA-256 (FIPS 180-4), for the input file and config hashes written into program headers.
#pragma once

#include <string>
#include <string_view>

namespace solepath::io {

/// Lower-case hex digest of the bytes. Uses the CPU's SHA instructions where it has them.
std::string sha256_hex(std::string_view bytes);

/// The same digest without CPU extensions (so tests cover both paths on any machine).
std::string sha256_hex_portable(std::string_view bytes);

}  // namespace solepath::io
