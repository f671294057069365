#include "bench/process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>

extern char** environ;

namespace edmc::bench {

namespace {

using Clock = std::chrono::steady_clock;

pid_t Spawn(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  if (posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

}  // namespace

ProcessStats RunProcess(const std::vector<std::string>& argv) {
  ProcessStats s;
  const auto t0 = Clock::now();
  const pid_t pid = Spawn(argv);
  if (pid < 0) return s;
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid) return s;
  s.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  s.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  s.cpu_seconds = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                  1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  s.peak_rss_kb = usage.ru_maxrss;
  return s;
}

double RunBatch(const std::vector<std::vector<std::string>>& commands, int concurrency, int* failed) {
  const auto t0 = Clock::now();
  *failed = 0;
  std::map<pid_t, size_t> running;
  size_t next = 0;
  while (next < commands.size() || !running.empty()) {
    while (next < commands.size() && int(running.size()) < concurrency) {
      const pid_t pid = Spawn(commands[next]);
      if (pid < 0) ++*failed;
      else running[pid] = next;
      ++next;
    }
    if (running.empty()) continue;
    int status = 0;
    const pid_t done = wait(&status);
    if (done < 0) break;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) ++*failed;
    running.erase(done);
  }
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace edmc::bench
