// Private to io: a strict check of an OFF file before assimp reads it.
// assimp 5.2's OFF loader crashes (SEGV) on malformed files, such as a vertex
// line run into other text (fuzz_import, docs/safety.md "Fuzzing"); a file that
// passes here is well-formed, and assimp reads it as before.
#pragma once

#include <string>
#include <string_view>

namespace solepath::io::detail {

/// OFF as Geomview defines it (the "OFF" keyword, then "NV NF NE", NV lines of
/// x y z and NF lines of "N i1 .. iN" with an optional colour; '#' starts a
/// comment): every number must read, the counts must match the lines, every
/// face have 3 corners or more and every index be a vertex. Throws FileError
/// naming the file and the line otherwise.
void check_off(std::string_view bytes, const std::string &path);

} // namespace solepath::io::detail
