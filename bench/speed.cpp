// edmc-bench speed: the speed and memory figures of docs/results.md (issues 10 and 24), every one
// next to Draco's own tools timed the same way in the same run (the machine is shared and noisy:
// ratios are what to compare). edmc and Draco alternate (A B A B ...) `repeats` times and the
// medians of wall and CPU time count; the stage table times the encoder in this process.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "bench/bench.h"
#include "bench/measure.h"
#include "bench/process.h"
#include "bench/speed_stages.h"
#include "codec/io/sequence.h"

namespace edmc::bench {

namespace {

namespace fs = std::filesystem;

std::string Fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

struct Context {
  const Options& o;
  std::string edmc, tmp;
  bool ok = true;
};

using Commands = std::vector<std::vector<std::string>>;

// Wall and CPU seconds of a batch run one command after the other.
struct Timed {
  double wall = 0, cpu = 0;
};

Timed RunSequential(const Commands& commands, bool* ok) {
  Timed t;
  for (const std::vector<std::string>& c : commands) {
    const ProcessStats s = RunProcess(c);
    if (s.exit_code != 0) *ok = false;
    t.wall += s.wall_seconds;
    t.cpu += s.cpu_seconds;
  }
  return t;
}

// A and B alternated `repeats` times: the medians of each one's wall and CPU time.
std::pair<Timed, Timed> Alternate(Context& c, const Commands& a, const Commands& b) {
  std::vector<double> aw, ac, bw, bc;
  for (int r = 0; r < c.o.repeats; ++r) {
    const Timed ta = RunSequential(a, &c.ok), tb = RunSequential(b, &c.ok);
    aw.push_back(ta.wall), ac.push_back(ta.cpu), bw.push_back(tb.wall), bc.push_back(tb.cpu);
  }
  return {{Median(aw), Median(ac)}, {Median(bw), Median(bc)}};
}

std::string RatioRow(const std::string& what, const Timed& draco, const Timed& edmc, const char* bound) {
  return "| " + what + " | " + Fmt("%.3f s (CPU %.3f s) | %.3f s (CPU %.3f s) | ", draco.wall, draco.cpu, edmc.wall, edmc.cpu) +
         Fmt("**%.2fx** (CPU %.2fx) | ", edmc.wall / draco.wall, edmc.cpu / draco.cpu) + bound + " |\n";
}

// Encode (issue 24's done-when): edmc on the whole sequence, defaults and without the edits,
// against draco_encoder -qp 11 -cl 7 (the defaults' I-frame settings) on each frame. The
// default encode is the stream the decode row reads.
std::string EncodeSpeed(Context& c, const std::string& seq, const std::vector<std::string>& frames) {
  Commands draco;
  for (size_t t = 0; t < frames.size(); ++t)
    draco.push_back({"draco_encoder", "-i", frames[t], "-o", c.tmp + "/f" + std::to_string(t) + ".drc", "-qp", "11", "-cl", "7"});
  const std::vector<std::string> base = {c.edmc, "encode", seq, "-y", "--quiet"};
  std::vector<std::string> plain = base, defaults = base;
  plain.insert(plain.end(), {"-o", c.tmp + "/plain.edm", "--patches", "off", "--refine", "off"});
  defaults.insert(defaults.end(), {"-o", c.tmp + "/s.edm"});
  const std::string n = std::to_string(frames.size());
  auto [d1, e1] = Alternate(c, draco, {defaults});
  auto [d2, e2] = Alternate(c, draco, {plain});
  return RatioRow("encode " + n + " frames, defaults", d1, e1, "at most 2x") +
         RatioRow("encode " + n + " frames, `--patches off --refine off`", d2, e2, "at most 1.2x");
}

// Decode: edmc decode --null of the default stream against draco_decoder of each frame to OBJ.
std::string DecodeSpeed(Context& c, size_t frames) {
  Commands obj;
  for (size_t t = 0; t < frames; ++t)
    obj.push_back({"draco_decoder", "-i", c.tmp + "/f" + std::to_string(t) + ".drc", "-o", c.tmp + "/d.obj"});
  auto [d, e] = Alternate(c, obj, {{c.edmc, "decode", c.tmp + "/s.edm", "--null"}});
  return RatioRow("decode " + std::to_string(frames) + " frames (`--null`; Draco to OBJ)", d, e, "at most 0.15x");
}

// Memory (issue 24): the first 60 frames of a capture (CesiumMan) listed once and 8 times (480),
// encoded with the defaults: peak RSS must not follow the sequence (at most 1.15x for 8x). The
// peak is a property of the process, not of the load: one run of each.
std::string Memory(Context& c, const std::vector<std::string>& all) {
  const std::vector<std::string> frames(all.begin(), all.begin() + std::min<size_t>(all.size(), 60));
  constexpr size_t kTimes = 8;
  auto list = [&](const std::string& dir, size_t times) {
    fs::create_directories(dir);
    for (size_t i = 0; i < times * frames.size(); ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "/frame_%04zu.obj", i);
      std::error_code ec;
      fs::create_symlink(fs::absolute(frames[i % frames.size()]), dir + name, ec);
    }
    return dir;
  };
  auto peak = [&](const std::string& seq) {
    ProcessStats s = RunProcess({c.edmc, "encode", seq, "-o", c.tmp + "/m.edm", "-y", "--quiet"});
    if (s.exit_code != 0) c.ok = false;
    return s.peak_rss_kb;
  };
  const long rss1 = peak(list(c.tmp + "/x1", 1)), rss8 = peak(list(c.tmp + "/x8", kTimes));
  ProcessStats draco = RunProcess({"draco_encoder", "-i", frames[0], "-o", c.tmp + "/m.drc", "-qp", "11", "-cl", "7"});
  return "| peak memory, encode (defaults) " + std::to_string(frames.size()) + " frames and the same listed " +
         std::to_string(kTimes) + " times | " + Fmt("%.1f MB for one frame | ", draco.peak_rss_kb / 1024.0) +
         Fmt("%.1f MB and %.1f MB | ", rss1 / 1024.0, rss8 / 1024.0) +
         Fmt("**%.3fx** | at most 1.15x |\n", double(rss8) / double(rss1));
}

// Shards: segments of 10 frames encoded as separate processes, one or two at a time.
std::string Shards(Context& c, const std::string& seq, const std::vector<std::string>& frames) {
  std::vector<std::vector<std::string>> shards, draco;
  for (size_t first = 0; first + 10 <= frames.size(); first += 10) {
    shards.push_back({c.edmc, "encode", seq, "--frames", std::to_string(first) + ":" + std::to_string(first + 10),
                      "--bbox-from", seq, "--segment", "10", "--gof", "10", "--nodes", "150", "--qp", "10", "--threads",
                      "1", "-y", "--quiet", "-o", c.tmp + "/shard" + std::to_string(first) + ".edm"});
  }
  for (size_t t = 0; t < frames.size(); ++t)
    draco.push_back({"draco_encoder", "-i", frames[t], "-o", c.tmp + "/g" + std::to_string(t) + ".drc", "-qp", "10", "-cl", "7"});
  int failed = 0;
  double one = 1e30, two = 1e30, d_one = 1e30, d_two = 1e30;
  for (int r = 0; r < c.o.repeats; ++r) {
    one = std::min(one, RunBatch(shards, 1, &failed));
    two = std::min(two, RunBatch(shards, 2, &failed));
    d_one = std::min(d_one, RunBatch(draco, 1, &failed));
    d_two = std::min(d_two, RunBatch(draco, 2, &failed));
  }
  if (failed) c.ok = false;
  const double n = double(shards.size());
  return "| shards of 10 frames (`--threads 1` each), 1 and 2 processes | " +
         Fmt("%.1f and %.1f frames/s | ", double(frames.size()) / d_one, double(frames.size()) / d_two) +
         Fmt("%.2f and %.2f shards/s ", n / one, n / two) +
         Fmt("(%.1f and %.1f frames/s) | ", double(frames.size()) / one, double(frames.size()) / two) +
         Fmt("2 processes: **%.2fx** the throughput of 1 (Draco %.2fx) | |\n", one / two, d_one / d_two);
}

}  // namespace

std::string SpeedReport(const Options& o) {
  Context c{o, o.edmc, (fs::temp_directory_path() / "edmc-bench-speed").string()};
  fs::remove_all(c.tmp);
  fs::create_directories(c.tmp);
  const std::string dancer = o.data + "/tvm/dancer", samba = o.data + "/samba";
  Expected<std::vector<std::string>> dancer_frames = ListSequenceFrames(dancer, {});
  Expected<std::vector<std::string>> samba_frames = ListSequenceFrames(samba, {});
  Expected<std::vector<std::string>> cesium_frames = ListSequenceFrames(o.data + "/cesiumman", {});
  if (!dancer_frames.ok() || !samba_frames.ok() || !cesium_frames.ok())
    return "speed: needs tvm/dancer, samba and cesiumman in " + o.data + "\n";
  std::ostringstream out;
  out << "\n### Speed and memory against Draco's tools (same run, A B alternated, medians of " << o.repeats << ")\n\n"
      << "| what | Draco (`draco_encoder -qp 11 -cl 7`, `draco_decoder`) | edmc | ratio | issue 24 |\n|---|---|---|---|---|\n";
  std::fprintf(stderr, "bench speed: encode\n");
  out << EncodeSpeed(c, dancer, *dancer_frames);
  std::fprintf(stderr, "bench speed: decode\n");
  out << DecodeSpeed(c, dancer_frames->size());
  std::fprintf(stderr, "bench speed: memory\n");
  out << Memory(c, *cesium_frames);
  std::fprintf(stderr, "bench speed: shards\n");
  out << Shards(c, samba, *samba_frames);
  std::fprintf(stderr, "bench speed: stages\n");
  out << StageReport(o, dancer, *dancer_frames, c.tmp);
  if (!c.ok) out << "\n**A command failed during this run; the figures above are not valid.**\n";
  fs::remove_all(c.tmp);
  return out.str();
}

}  // namespace edmc::bench
