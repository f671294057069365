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

// A file written in pieces that appears at `path` only when committed: the bytes go to
// "path.tmp-XXXX" in the same folder, Commit() flushes and renames it into place, and a writer
// destroyed without a commit removes the temporary file. Open fails with kIoError if `path`
// exists and !overwrite, or if its folder does not exist.
class AtomicFile {
 public:
  static Expected<AtomicFile> Open(const std::string& path, bool overwrite);
  AtomicFile(AtomicFile&& o) noexcept;
  AtomicFile& operator=(AtomicFile&&) = delete;
  ~AtomicFile();
  Status Write(const void* data, size_t size);
  Status Commit();

 private:
  AtomicFile(std::string path, std::string tmp, int fd) : path_(std::move(path)), tmp_(std::move(tmp)), fd_(fd) {}
  std::string path_, tmp_;
  int fd_ = -1;
};

// Writes `bytes` to `path` through "path.tmp-XXXX" + rename, so a crash never leaves a partial
// file. With overwrite=false an existing `path` is an error (kIoError) and is left untouched.
Status WriteFileAtomic(const std::string& path, std::string_view bytes, bool overwrite);
inline Status WriteFileAtomic(const std::string& path, const std::vector<uint8_t>& bytes,
                              bool overwrite) {
  return WriteFileAtomic(path, std::string_view(reinterpret_cast<const char*>(bytes.data()),
                                                bytes.size()), overwrite);
}

}  // namespace edmc
