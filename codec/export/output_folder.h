// A folder of output files that appears whole or not at all: files are written into a hidden
// temporary folder beside the target, and Commit() moves them into place (creating the target
// folder if needed). An OutputFolder destroyed without a commit removes what it wrote, so a
// decode that fails half-way leaves no folder and no files behind.
//
// The rule for outputs (every subcommand): the folder that holds an output must exist, except
// that `decode` creates its OUTDIR itself (its parent must exist); an existing file is only
// replaced with -y.
#pragma once

#include <string>
#include <vector>

#include "codec/core/status.h"

namespace edmc {

// The output rule for a single file, checked before any work: kIoError "<path>: folder X does
// not exist" when the folder that would hold `path` is missing, or "<path>: exists (use -y to
// overwrite)" when it exists and overwriting is off.
Status CheckOutputFile(const std::string& path, bool overwrite);

class OutputFolder {
 public:
  // kIoError when the parent of `dir` does not exist or the temporary folder cannot be made.
  static Expected<OutputFolder> Open(const std::string& dir, bool overwrite);
  OutputFolder(OutputFolder&& o) noexcept;
  OutputFolder& operator=(OutputFolder&&) = delete;
  ~OutputFolder();

  // Where to write file `name` now (inside the temporary folder). kIoError if `dir/name`
  // exists and overwriting is off.
  Expected<std::string> PathFor(const std::string& name);
  // Moves every file into `dir`.
  Status Commit();

 private:
  OutputFolder(std::string dir, std::string temp, bool overwrite)
      : dir_(std::move(dir)), temp_(std::move(temp)), overwrite_(overwrite) {}
  std::string dir_, temp_;
  bool overwrite_ = false;
  std::vector<std::string> names_;
};

}  // namespace edmc
