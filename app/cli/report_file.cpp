#include "app/cli/report_file.h"

#include <cstdarg>
#include <cstdio>

#include "codec/core/file_util.h"
#include "codec/export/output_folder.h"

namespace edmc::cli {

Status CheckReportTarget(const std::string& target, bool overwrite) {
  if (target.empty() || target == "-") return Status::Ok();
  return CheckOutputFile(target, overwrite);
}

Status WriteReport(const std::string& target, const std::string& text, bool overwrite) {
  if (target.empty()) return Status::Ok();
  if (target == "-") {
    if (std::fputs(text.c_str(), stdout) < 0 || std::fflush(stdout) != 0) return IoError("cannot write to stdout");
    return Status::Ok();
  }
  return WriteFileAtomic(target, text, overwrite);
}

std::string Format(const char* fmt, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  return buf;
}

}  // namespace edmc::cli
