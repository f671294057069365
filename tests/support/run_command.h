// Runs a shell command for the tests of the real binaries: exit code and output.
#pragma once

#include <string>

namespace edmc::test {

struct CommandRun {
  int code = -1;       // the exit code, 128 if the process did not exit normally
  std::string output;  // stdout (and stderr too with merge_stderr)
};

CommandRun RunCommand(const std::string& command, bool merge_stderr = true);

}  // namespace edmc::test
