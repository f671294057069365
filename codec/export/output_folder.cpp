#include "codec/export/output_folder.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace edmc {

namespace fs = std::filesystem;

Status CheckOutputFile(const std::string& path, bool overwrite) {
  std::error_code ec;
  const fs::path target(path);
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec)) return IoError(path + ": folder " + parent.string() + " does not exist");
  if (!overwrite && fs::exists(target, ec)) return IoError(path + ": exists (use -y to overwrite)");
  return Status::Ok();
}

Expected<OutputFolder> OutputFolder::Open(const std::string& dir, bool overwrite) {
  std::error_code ec;
  const fs::path target = fs::path(dir).lexically_normal();
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec)) return IoError(dir + ": folder " + parent.string() + " does not exist");
  if (fs::exists(target, ec) && !fs::is_directory(target, ec)) return IoError(dir + ": exists and is not a folder");
  std::string hidden = ".";  // built in steps: GCC 12 warns (-Wrestrict, falsely) on "." + string
  hidden += target.filename().string();
  hidden += ".partial-XXXXXX";
  std::string temp = (parent / hidden).string();
  if (!mkdtemp(temp.data())) return IoError(dir + ": cannot create a temporary folder in " + parent.string());
  return OutputFolder(target.string(), temp, overwrite);
}

OutputFolder::OutputFolder(OutputFolder&& o) noexcept
    : dir_(std::move(o.dir_)), temp_(std::move(o.temp_)), overwrite_(o.overwrite_), names_(std::move(o.names_)) {
  o.temp_.clear();
}

OutputFolder::~OutputFolder() {
  if (temp_.empty()) return;
  std::error_code ec;
  fs::remove_all(temp_, ec);
}

Expected<std::string> OutputFolder::PathFor(const std::string& name) {
  std::error_code ec;
  if (!overwrite_ && fs::exists(fs::path(dir_) / name, ec))
    return IoError((fs::path(dir_) / name).string() + ": exists (use -y to overwrite)");
  names_.push_back(name);
  return (fs::path(temp_) / name).string();
}

Status OutputFolder::Commit() {
  std::error_code ec;
  // The files were written without a sync each: one syncfs flushes them all before they appear.
  if (const int fd = ::open(temp_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); fd >= 0) {
    const bool synced = ::syncfs(fd) == 0;
    ::close(fd);
    if (!synced) return IoError(dir_ + ": cannot flush the frames: " + std::strerror(errno));
  }
  if (!fs::exists(dir_, ec)) {  // a new folder: one rename puts everything in place
    fs::rename(temp_, dir_, ec);
    if (ec) return IoError(dir_ + ": cannot move the output into place: " + ec.message());
    temp_.clear();
    fs::permissions(dir_, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                              fs::perms::others_read | fs::perms::others_exec, ec);  // mkdtemp made it 0700
    return Status::Ok();
  }
  for (const std::string& name : names_) {
    fs::rename(fs::path(temp_) / name, fs::path(dir_) / name, ec);
    if (ec) return IoError((fs::path(dir_) / name).string() + ": cannot move into place: " + ec.message());
  }
  fs::remove_all(temp_, ec);
  temp_.clear();
  return Status::Ok();
}

}  // namespace edmc
