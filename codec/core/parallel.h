// Deterministic data parallelism. Work over [0, n) is cut into chunks of a fixed `grain`, never
// into "one piece per thread": the chunk boundaries do not depend on the thread count, each
// chunk writes its own results, and callers combine them in chunk order. Every result is then
// bit-identical for any number of threads (tests/codec/test_parallel.cpp checks 1 against 2+).
// Built on oneTBB (a task arena bounds the threads); under ThreadSanitizer it uses plain
// std::threads instead, so the sanitizer sees every synchronisation (TBB is not instrumented).
#pragma once

#include <cstddef>
#include <functional>

namespace edmc {

// Number of chunks of `grain` items in [0, n) (grain 0 counts as 1).
size_t ChunkCount(size_t n, size_t grain);

// Calls fn(chunk, begin, end) once for every chunk of [0, n), concurrently, and returns when all
// have finished. fn must not throw and must only write what belongs to its chunk.
void ForEachChunk(size_t n, size_t grain, const std::function<void(size_t chunk, size_t begin, size_t end)>& fn);

// Runs fn with at most `threads` threads for the ForEachChunk calls it makes (0 = every core).
// Scopes nest; the innermost wins.
void RunWithThreads(int threads, const std::function<void()>& fn);

// Cores of this machine (at least 1).
int HardwareThreads();

}  // namespace edmc
