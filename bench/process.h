// Child processes for the speed benchmark: wall time, CPU time and peak memory (ru_maxrss) of
// each, from wait4(), so edmc and Draco's own tools are timed the same way in the same run.
#pragma once

#include <string>
#include <vector>

namespace edmc::bench {

struct ProcessStats {
  int exit_code = -1;
  double wall_seconds = 0;
  double cpu_seconds = 0;  // user + system
  long peak_rss_kb = 0;
};

// Runs argv[0] (looked up in PATH) with stdout and stderr sent to /dev/null.
ProcessStats RunProcess(const std::vector<std::string>& argv);

// Runs every command, at most `concurrency` at a time; returns the wall time of the whole batch
// (and in *failed the number of commands that did not exit 0).
double RunBatch(const std::vector<std::vector<std::string>>& commands, int concurrency, int* failed);

}  // namespace edmc::bench
