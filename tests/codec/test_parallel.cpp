// Threads never change a result (issue 10 item 2): fixed chunks, per-chunk results combined in
// chunk order. Checked on the chunking itself, the solver, the metrics and the whole encoder.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <vector>

#include "codec/core/parallel.h"
#include "codec/deform/gof_model.h"
#include "codec/deform/solver.h"
#include "codec/deform/uniform_nodes.h"
#include "codec/encoder.h"
#include "codec/metrics/metro.h"
#include "tests/support/mesh_generators.h"

namespace edmc {
namespace {

TEST(Parallel, EveryIndexOnceInFixedChunks) {
  for (size_t n : {0u, 1u, 7u, 1000u, 4097u}) {
    std::vector<std::atomic<int>> hits(n);
    std::vector<std::pair<size_t, size_t>> chunks(ChunkCount(n, 100));
    ForEachChunk(n, 100, [&](size_t c, size_t begin, size_t end) {
      chunks[c] = {begin, end};
      for (size_t i = begin; i < end; ++i) hits[i]++;
    });
    for (size_t i = 0; i < n; ++i) EXPECT_EQ(hits[i], 1) << "n " << n << " index " << i;
    for (size_t c = 0; c < chunks.size(); ++c) {  // boundaries depend on the grain only
      EXPECT_EQ(chunks[c].first, c * 100);
      EXPECT_EQ(chunks[c].second, std::min(n, (c + 1) * 100));
    }
  }
}

TEST(Parallel, ThreadLimitIsHonoured) {
  std::atomic<int> running{0}, most{0};
  RunWithThreads(1, [&] {
    ForEachChunk(64, 1, [&](size_t, size_t, size_t) {
      const int now = ++running;
      int seen = most.load();
      while (now > seen && !most.compare_exchange_weak(seen, now)) {}
      --running;
    });
  });
  EXPECT_EQ(most.load(), 1);
}

template <typename T>
bool SameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

TEST(Parallel, SolverIsTheSameOnOneAndTwoThreads) {
  const Mesh source = test::MakeFigure(0.1f, 3), target = test::MakeFigure(0.14f, 2);
  const GofModel m = BuildGofModel(source, SampleUniformNodes(source, 60), 4, true);
  auto solve = [&](int threads) {
    Expected<SolveResult> r = InternalError("not run");
    RunWithThreads(threads, [&] { r = SolveDeformation(source, m.node_vertices, m.binding, m.graph, target, {}); });
    EXPECT_TRUE(r.ok()) << r.status().message();
    return r.ok() ? r->transforms : std::vector<NodeTransform>{};
  };
  const std::vector<NodeTransform> one = solve(1), two = solve(2), four = solve(4);
  ASSERT_FALSE(one.empty());
  EXPECT_TRUE(SameBytes(one, two));
  EXPECT_TRUE(SameBytes(one, four));
}

TEST(Parallel, MetricsAreTheSameForAnyThreadCount) {
  const Mesh a = test::MakeFigure(0.1f, 4), b = test::MakeFigure(0.12f, 3);
  MetricOptions o;
  o.threads = 1;
  const FrameError e1 = CompareFrames(a, b, o);
  o.threads = 3;
  const FrameError e3 = CompareFrames(a, b, o);
  EXPECT_EQ(std::memcmp(&e1, &e3, sizeof e1), 0);
}

TEST(Parallel, EncoderBytesDoNotDependOnThreads) {
  const std::vector<Mesh> seq = test::MakeFigureSequence(6, /*changing_topology=*/true);
  for (format::RtCoding coding : {format::RtCoding::kHuffmanFloat, format::RtCoding::kQuantizedAdaptive}) {
    EncoderSettings s;
    s.gof_size = 3;
    s.nodes = 40;
    s.rt_coding = coding;
    s.vertex_errors = false;
    s.threads = 1;
    Expected<EncodeResult> one = EncodeSequence(seq, s);
    s.threads = 2;
    Expected<EncodeResult> two = EncodeSequence(seq, s);
    ASSERT_TRUE(one.ok() && two.ok());
    EXPECT_EQ(one->stream, two->stream);
  }
}

}  // namespace
}  // namespace edmc
