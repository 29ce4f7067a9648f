// Private to io: a check of a ZIP container (3MF) before assimp opens it. assimp 5.2 reads 3MF
// through its bundled minizip and aborts the process (ai_assert in ZipArchiveIOSystem.cpp:
// unzCloseCurrentFile == UNZ_OK) when an entry's data does not match its CRC-32, as in a damaged
// or truncated download (fuzz_import, docs/safety.md "Fuzzing").
#pragma once

#include <string>
#include <string_view>

namespace solepath::io::detail {

/// Walks the central directory (PKWARE APPNOTE.TXT 6.3, sections 4.3.7, 4.3.12 and 4.3.16) and
/// inflates every entry, stored or deflated, comparing its CRC-32 and size with the directory's.
/// Throws FileError naming the file and the entry for anything that does not check out,
/// including encrypted entries, other compression methods and ZIP64 archives.
void check_zip(std::string_view bytes, const std::string& path);

}  // namespace solepath::io::detail
