// A report (JSON or CSV) a subcommand writes to a file or, for "-", to stdout: the output rule
// (codec/export/output_folder.h) is checked before any work, the file is written atomically.
#pragma once

#include <string>

#include "codec/core/status.h"

namespace edmc::cli {

// Ok for "" (no report) and "-"; CheckOutputFile's errors otherwise.
Status CheckReportTarget(const std::string& target, bool overwrite);
// Nothing for "", stdout for "-", else WriteFileAtomic.
Status WriteReport(const std::string& target, const std::string& text, bool overwrite);

// printf into a string, for the lines of a report's table (at most 511 characters).
std::string Format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

}  // namespace edmc::cli
