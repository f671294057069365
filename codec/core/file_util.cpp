#include "codec/core/file_util.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <system_error>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace edmc {

namespace fs = std::filesystem;

Expected<std::vector<uint8_t>> ReadFileBytes(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return BadInput(path + ": no such file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return BadInput(path + ": cannot open: " + std::strerror(errno));
  in.seekg(0, std::ios::end);
  std::streamoff size = in.tellg();
  if (size < 0) return BadInput(path + ": cannot read size");
  in.seekg(0);
  std::vector<uint8_t> bytes(static_cast<size_t>(size));
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size))
    return BadInput(path + ": read failed");
  return bytes;
}

Expected<MappedFile> MappedFile::Open(const std::string& path, uint64_t max_bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return BadInput(path + (errno == ENOENT ? ": no such file" : ": cannot open: " + std::string(std::strerror(errno))));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return BadInput(path + ": not a regular file");
  }
  if (uint64_t(st.st_size) > max_bytes) {
    ::close(fd);
    return BadInput(path + ": " + std::to_string(st.st_size) + " bytes, more than the " + std::to_string(max_bytes) +
                    " a file may have (docs/hardening.md)");
  }
  void* p = nullptr;
  if (st.st_size > 0) {
    p = ::mmap(nullptr, size_t(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
    if (p == MAP_FAILED) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      return BadInput(path + ": cannot map: " + why);
    }
    ::madvise(p, size_t(st.st_size), MADV_SEQUENTIAL);  // readers go front to back
  }
  ::close(fd);  // the mapping keeps the file
  return MappedFile(static_cast<const uint8_t*>(p), size_t(st.st_size));
}

MappedFile::MappedFile(MappedFile&& o) noexcept : data_(o.data_), size_(o.size_) {
  o.data_ = nullptr;
  o.size_ = 0;
}

MappedFile::~MappedFile() {
  if (data_) ::munmap(const_cast<uint8_t*>(data_), size_);
}

Expected<AtomicFile> AtomicFile::Open(const std::string& path, bool overwrite, bool sync) {
  std::error_code ec;
  if (!overwrite && fs::exists(path, ec)) return IoError(path + ": exists (use -y to overwrite)");
  fs::path target(path);
  fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) return IoError(path + ": folder " + dir.string() + " does not exist");
  std::string tmp = path + ".tmp-XXXXXX";
  int fd = mkstemp(tmp.data());
  if (fd < 0) return IoError(path + ": cannot create temporary file: " + std::strerror(errno));
  return AtomicFile(path, tmp, fd, sync);
}

AtomicFile::AtomicFile(AtomicFile&& o) noexcept
    : path_(std::move(o.path_)), tmp_(std::move(o.tmp_)), fd_(o.fd_), sync_(o.sync_) {
  o.fd_ = -1;
}

AtomicFile::~AtomicFile() {
  if (fd_ < 0) return;
  ::close(fd_);
  ::unlink(tmp_.c_str());
}

Status AtomicFile::Write(const void* data, size_t size) {
  if (fd_ < 0) return InternalError(path_ + ": write after commit");
  const auto* p = static_cast<const char*>(data);
  size_t done = 0;
  while (done < size) {
    ssize_t n = ::write(fd_, p + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return IoError(path_ + ": write failed: " + std::strerror(errno));
    done += size_t(n);
  }
  return Status::Ok();
}

Status AtomicFile::Commit() {
  if (fd_ < 0) return InternalError(path_ + ": committed twice");
  fchmod(fd_, 0644);
  const int fd = fd_;
  fd_ = -1;
  if ((sync_ && ::fsync(fd) != 0) || ::close(fd) != 0) {
    ::unlink(tmp_.c_str());
    return IoError(path_ + ": cannot flush: " + std::strerror(errno));
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    std::string why = std::strerror(errno);
    ::unlink(tmp_.c_str());
    return IoError(path_ + ": cannot rename into place: " + why);
  }
  return Status::Ok();
}

Status WriteFileAtomic(const std::string& path, std::string_view bytes, bool overwrite, bool sync) {
  EDMC_ASSIGN_OR_RETURN(AtomicFile file, AtomicFile::Open(path, overwrite, sync));
  EDMC_RETURN_IF_ERROR(file.Write(bytes.data(), bytes.size()));
  return file.Commit();
}

}  // namespace edmc
