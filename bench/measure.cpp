#include "bench/measure.h"

#include <time.h>

#include <algorithm>
#include <chrono>

namespace edmc::bench {

Expected<Measured> EncodeDecodeEvaluate(const std::vector<Mesh>& source, const EncoderSettings& s) {
  Measured m;
  const auto t0 = std::chrono::steady_clock::now();
  EDMC_ASSIGN_OR_RETURN(m.enc, EncodeSequence(source, s));
  m.encode_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EDMC_ASSIGN_OR_RETURN(m.dec, DecodeSequence(m.enc.stream));
  std::vector<const Mesh*> views;
  std::vector<FrameInfo> infos;
  for (const ReconstructedFrame& f : m.dec.frames) views.push_back(&f.mesh), infos.push_back(f.info);
  EDMC_ASSIGN_OR_RETURN(m.eval, EvaluateSequence(source, views, infos, m.enc.stream.size() * 8, {}));
  return m;
}

namespace {
template <typename Frame>
double MeanMs(const std::vector<Frame>& frames) {
  double sum = 0;
  int n = 0;
  for (const Frame& f : frames)
    if (f.info.type == format::FrameType::kPredicted) sum += f.seconds, ++n;
  return n ? 1000 * sum / n : 0;
}
}  // namespace

double ThreadSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double MeanPFrameMs(const std::vector<EncodedFrame>& frames) { return MeanMs(frames); }
double MeanPFrameMs(const std::vector<ReconstructedFrame>& frames) { return MeanMs(frames); }

std::string PerSequence(const Options& o, const std::string& what, std::string intro,
                        const std::function<std::string(const std::string& name, const Sequence& seq)>& section) {
  for (const std::string& name : o.sequences) {
    Expected<Sequence> seq = LoadSequence(o.data + "/" + name, FrameRange{0, o.frames, 1});
    if (!seq.ok()) return what + ": " + seq.status().message() + "\n";
    intro += section(name, *seq);
  }
  return intro;
}

}  // namespace edmc::bench
