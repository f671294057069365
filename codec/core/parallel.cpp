#include "codec/core/parallel.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

#if defined(__SANITIZE_THREAD__)
#define EDMC_PLAIN_THREADS 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define EDMC_PLAIN_THREADS 1
#endif
#endif

#ifndef EDMC_PLAIN_THREADS
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#endif

namespace edmc {

size_t ChunkCount(size_t n, size_t grain) {
  grain = std::max<size_t>(grain, 1);
  return (n + grain - 1) / grain;
}

int HardwareThreads() {
  const unsigned hw = std::thread::hardware_concurrency();
  return hw > 0 ? int(hw) : 1;
}

namespace {
void RunChunk(size_t c, size_t n, size_t grain,
              const std::function<void(size_t, size_t, size_t)>& fn) {
  fn(c, c * grain, std::min(n, (c + 1) * grain));
}
}  // namespace

#ifndef EDMC_PLAIN_THREADS

void ForEachChunk(size_t n, size_t grain, const std::function<void(size_t, size_t, size_t)>& fn) {
  grain = std::max<size_t>(grain, 1);
  const size_t chunks = ChunkCount(n, grain);
  if (chunks == 1) return RunChunk(0, n, grain, fn);  // no task overhead for small inputs
  tbb::parallel_for(tbb::blocked_range<size_t>(0, chunks, 1), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t c = r.begin(); c != r.end(); ++c) RunChunk(c, n, grain, fn);
  });
}

void RunWithThreads(int threads, const std::function<void()>& fn) {
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  arena.execute(fn);
}

#else  // ThreadSanitizer: the same chunks on std::threads, handed out by an atomic counter.

namespace {
thread_local int g_thread_limit = 0;
}

void ForEachChunk(size_t n, size_t grain, const std::function<void(size_t, size_t, size_t)>& fn) {
  grain = std::max<size_t>(grain, 1);
  const size_t chunks = ChunkCount(n, grain);
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t c = next++; c < chunks; c = next++) RunChunk(c, n, grain, fn);
  };
  const int limit = g_thread_limit > 0 ? g_thread_limit : HardwareThreads();
  std::vector<std::thread> pool;
  for (size_t i = 1; i < std::min<size_t>(size_t(limit), chunks); ++i) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
}

void RunWithThreads(int threads, const std::function<void()>& fn) {
  const int saved = g_thread_limit;
  g_thread_limit = threads;
  fn();
  g_thread_limit = saved;
}

#endif

}  // namespace edmc
