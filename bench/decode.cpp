// edmc-bench decode: the decoder's time per frame on one core, in memory (issue 24, item 4: a
// P-frame in at most 3.3 ms on dancer). Each sequence's first --frames frames are encoded with
// the defaults in memory (or a stream is read with --stream), then the stream is decoded
// --repeats times on one thread; a frame's time is the thread's CPU time from the previous
// frame's hand-over to its own (so it counts what a player pays: decoding and the hand-over), and
// its median over the repeats is reported. The GoF's first P-frame also builds the binding.
#include <algorithm>
#include <cstdio>
#include <sstream>

#include "bench/bench.h"
#include "bench/measure.h"
#include "codec/core/file_util.h"
#include "codec/core/parallel.h"

namespace edmc::bench {

namespace {

// What one frame kind costs: the median over repeats of each frame's time, averaged over frames.
struct Kinds {
  std::vector<double> intra, first_p, other_p;  // ms, one entry per frame (median over repeats)
};

double Mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / double(v.size());
}

Expected<Kinds> TimeDecode(const std::vector<uint8_t>& stream, int repeats) {
  EDMC_ASSIGN_OR_RETURN(const ParsedStream parsed, ParseStream(stream.data(), stream.size()));
  const size_t n = parsed.content.frames.size();
  std::vector<std::vector<double>> ms(n);
  Status status = Status::Ok();
  RunWithThreads(1, [&] {
    for (int r = 0; r < repeats && status.ok(); ++r) {
      double last = ThreadSeconds();
      status = DecodeFrames(parsed, 0, n, [&](ReconstructedFrame&& f) {
        const double now = ThreadSeconds();
        ms[f.info.index].push_back(1000 * (now - last));
        last = now;
        return Status::Ok();
      });
    }
  });
  EDMC_RETURN_IF_ERROR(status);
  Kinds k;
  for (size_t t = 0; t < n; ++t) {
    const FrameChunk& c = parsed.content.frames[t];
    const bool first_p = c.type == format::FrameType::kPredicted &&
                         (t == 0 || parsed.content.frames[t - 1].type == format::FrameType::kIntra);
    (c.type == format::FrameType::kIntra ? k.intra : first_p ? k.first_p : k.other_p).push_back(Median(ms[t]));
  }
  return k;
}

std::string Row(const std::string& name, size_t frames, const Kinds& k) {
  char buf[512];
  std::vector<double> p = k.first_p;
  p.insert(p.end(), k.other_p.begin(), k.other_p.end());
  double all = 0;
  for (const auto* v : {&k.intra, &k.first_p, &k.other_p})
    for (double x : *v) all += x;
  std::snprintf(buf, sizeof buf, "| %s | %zu | %.2f | %.2f | %.2f | **%.2f** | %.0f |\n", name.c_str(), frames,
                Mean(k.intra), Mean(k.first_p), Mean(k.other_p), Mean(p), all > 0 ? 1000.0 * double(frames) / all : 0.0);
  return buf;
}

}  // namespace

std::string DecodeReport(const Options& o) {
  std::ostringstream out;
  out << "\n### Decoder time per frame, one core, in memory (median of " << o.repeats << " decodes)\n\n"
      << "CPU time of the decoding thread per frame, ms. The GoF's first P-frame builds the binding too.\n\n"
      << "| sequence | frames | I-frame | first P-frame | other P-frames | every P-frame | frames/s |\n"
      << "|---|---|---|---|---|---|---|\n";
  if (!o.stream.empty()) {
    Expected<std::vector<uint8_t>> bytes = ReadFileBytes(o.stream);
    if (!bytes.ok()) return "decode: " + bytes.status().message() + "\n";
    Expected<Kinds> k = TimeDecode(*bytes, o.repeats);
    if (!k.ok()) return "decode: " + k.status().message() + "\n";
    out << Row(o.stream, k->intra.size() + k->first_p.size() + k->other_p.size(), *k);
    return out.str();
  }
  return PerSequence(o, "decode", out.str(), [&](const std::string& name, const Sequence& seq) -> std::string {
    EncoderSettings s;
    s.vertex_errors = false;
    s.keep_frames = false;
    std::fprintf(stderr, "bench decode: encoding %s\n", name.c_str());
    Expected<EncodeResult> enc = EncodeSequence(seq.frames, s);
    if (!enc.ok()) return "| " + name + " | " + enc.status().message() + " |\n";
    Expected<Kinds> k = TimeDecode(enc->stream, o.repeats);
    if (!k.ok()) return "| " + name + " | " + k.status().message() + " |\n";
    return Row(name, seq.frames.size(), *k);
  });
}

}  // namespace edmc::bench
