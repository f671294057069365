// Whole-file reads and atomic writes (temporary file in the same folder, then rename).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "codec/core/status.h"

namespace edmc {

// kBadInput naming the path when the file is missing or unreadable.
Expected<std::vector<uint8_t>> ReadFileBytes(const std::string& path);

// Writes `bytes` to `path` through "path.tmp-XXXX" + rename, so a crash never leaves a partial
// file. With overwrite=false an existing `path` is an error (kIoError) and is left untouched.
Status WriteFileAtomic(const std::string& path, std::string_view bytes, bool overwrite);
inline Status WriteFileAtomic(const std::string& path, const std::vector<uint8_t>& bytes,
                              bool overwrite) {
  return WriteFileAtomic(path, std::string_view(reinterpret_cast<const char*>(bytes.data()),
                                                bytes.size()), overwrite);
}

}  // namespace edmc
