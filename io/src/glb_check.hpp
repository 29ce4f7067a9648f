// Private to io: a check of a GLB (binary glTF) header before assimp reads it.
// assimp 5.2 allocates what the header's length fields declare, 4 GB from a
// 179-byte file (fuzz_import, docs/safety.md "Fuzzing").
#pragma once

#include <string>
#include <string_view>

namespace solepath::io::detail {

/// glTF 2.0 specification, "GLB File Format Specification": the 12-byte header
/// (magic "glTF", version, total length) must give the file's own length, and
/// for version 2 every chunk (length, type, data) must lie inside it, the first
/// being JSON. Throws FileError otherwise.
void check_glb(std::string_view bytes, const std::string &path);

} // namespace solepath::io::detail
