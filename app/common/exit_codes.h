// The exit codes of edmc and edmc-studio (README.md documents them).
#pragma once

#include <cstdio>

#include "codec/core/status.h"

namespace edmc::cli {

enum ExitCode : int {
  kExitOk = 0,
  kExitUsage = 1,          // wrong flags or arguments
  kExitBadInput = 2,       // unreadable or malformed sequence / mesh
  kExitCorruptStream = 3,  // truncated, corrupt or unsupported .edm
  kExitCannotWrite = 4,    // output exists (without -y) or cannot be written
  kExitCancelled = 5,      // interrupted
  kExitInternal = 6,       // a bug: please report
};

inline int ExitCodeFor(const Status& s) {
  switch (s.code()) {
    case ErrorCode::kOk: return kExitOk;
    case ErrorCode::kUsage: return kExitUsage;
    case ErrorCode::kBadInput: return kExitBadInput;
    case ErrorCode::kCorruptStream: return kExitCorruptStream;
    case ErrorCode::kIoError: return kExitCannotWrite;
    case ErrorCode::kCancelled: return kExitCancelled;
    case ErrorCode::kInternal: return kExitInternal;
  }
  return kExitInternal;
}

// Prints "edmc: <message>" on stderr and returns the exit code for it.
inline int Fail(const Status& s, const char* program = "edmc") {
  std::fprintf(stderr, "%s: error: %s\n", program, s.message().c_str());
  return ExitCodeFor(s);
}

}  // namespace edmc::cli
