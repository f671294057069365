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

// A file mapped read-only into memory: readers parse it in place, so a big input costs no
// copy (and no RSS beyond the pages actually read). Open refuses with kBadInput a missing
// file, something that is not a regular file, or one larger than `max_bytes` before reading
// a byte of it (docs/hardening.md: the input size guard).
class MappedFile {
 public:
  static Expected<MappedFile> Open(const std::string& path, uint64_t max_bytes);
  MappedFile(MappedFile&& o) noexcept;
  MappedFile& operator=(MappedFile&&) = delete;
  ~MappedFile();
  const uint8_t* data() const { return data_; }
  size_t size() const { return size_; }
  std::string_view text() const { return {reinterpret_cast<const char*>(data_), size_}; }

 private:
  MappedFile(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  const uint8_t* data_ = nullptr;  // null for an empty file
  size_t size_ = 0;
};

// The largest mesh file a reader opens (1 GiB: about 25 million vertices of OBJ text, 100x
// the largest capture frame we know of); past it a file is refused before it is read.
inline constexpr uint64_t kMaxMeshFileBytes = 1ull << 30;

// A file written in pieces that appears at `path` only when committed: the bytes go to
// "path.tmp-XXXX" in the same folder, Commit() flushes and renames it into place, and a writer
// destroyed without a commit removes the temporary file. Open fails with kIoError if `path`
// exists and !overwrite, or if its folder does not exist.
class AtomicFile {
 public:
  // sync = false skips the fsync at Commit: for files inside a folder that is itself put in
  // place at the end and synced once (the decoder's OutputFolder; 4000 fsyncs cost 10 s).
  static Expected<AtomicFile> Open(const std::string& path, bool overwrite, bool sync = true);
  AtomicFile(AtomicFile&& o) noexcept;
  AtomicFile& operator=(AtomicFile&&) = delete;
  ~AtomicFile();
  Status Write(const void* data, size_t size);
  Status Commit();

 private:
  AtomicFile(std::string path, std::string tmp, int fd, bool sync)
      : path_(std::move(path)), tmp_(std::move(tmp)), fd_(fd), sync_(sync) {}
  std::string path_, tmp_;
  int fd_ = -1;
  bool sync_ = true;
};

// Writes `bytes` to `path` through "path.tmp-XXXX" + rename, so a crash never leaves a partial
// file. With overwrite=false an existing `path` is an error (kIoError) and is left untouched.
Status WriteFileAtomic(const std::string& path, std::string_view bytes, bool overwrite, bool sync = true);
inline Status WriteFileAtomic(const std::string& path, const std::vector<uint8_t>& bytes,
                              bool overwrite, bool sync = true) {
  return WriteFileAtomic(path, std::string_view(reinterpret_cast<const char*>(bytes.data()),
                                                bytes.size()), overwrite, sync);
}

}  // namespace edmc
