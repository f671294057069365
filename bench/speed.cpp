// edmc-bench speed: the speed and memory figures of docs/results.md (issue 10), every one next to
// Draco's own tools timed the same way in the same run (the machine is shared and noisy: ratios
// are what to compare). Each command runs `repeats` times and the fastest run counts.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "bench/bench.h"
#include "bench/process.h"
#include "codec/io/sequence.h"

namespace edmc::bench {

namespace {

namespace fs = std::filesystem;

// The fastest of `repeats` runs of a batch of commands run one after the other.
double BestSequential(const std::vector<std::vector<std::string>>& commands, int repeats, bool* ok) {
  double best = 1e30;
  for (int r = 0; r < repeats; ++r) {
    int failed = 0;
    best = std::min(best, RunBatch(commands, 1, &failed));
    if (failed) *ok = false;
  }
  return best;
}

std::string Fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

struct Context {
  const Options& o;
  std::string edmc, tmp;
  bool ok = true;
};

// Encode: edmc on the whole sequence against draco_encoder on each frame.
std::string EncodeSpeed(Context& c, const std::string& seq, const std::vector<std::string>& frames) {
  std::vector<std::vector<std::string>> draco;
  for (size_t t = 0; t < frames.size(); ++t)
    draco.push_back({"draco_encoder", "-i", frames[t], "-o", c.tmp + "/f" + std::to_string(t) + ".drc", "-qp", "10", "-cl", "7"});
  const std::vector<std::string> base = {c.edmc, "encode", seq, "-o", c.tmp + "/s.edm", "-y", "--quiet",
                                         "--gof", "10", "--nodes", "150", "--qp", "10"};
  const double t_draco = BestSequential(draco, c.o.repeats, &c.ok);
  std::string out;
  // The paper's P-frames (--residual off: issue 10's measure), then the default (residuals and
  // the mode decision on); each with every core and with one. The last encode (the default) is
  // the stream the decode rows read.
  for (const char* residual : {"off", "auto"}) {
    std::vector<std::string> ed = base;
    ed.insert(ed.end(), {"--residual", residual});
    std::vector<std::string> ed1 = ed;
    ed1.insert(ed1.end(), {"--threads", "1"});
    const double t_ed1 = BestSequential({ed1}, c.o.repeats, &c.ok);
    const double t_ed = BestSequential({ed}, c.o.repeats, &c.ok);
    out += "| encode " + std::to_string(frames.size()) + " frames (GoF 10, 150 nodes, qp 10, --residual " + residual +
           ") | " + Fmt("%.3f s | %.3f s (1 thread: %.3f s) | ", t_draco, t_ed, t_ed1) +
           Fmt("**%.2fx** (1 thread %.2fx) |\n", t_ed / t_draco, t_ed1 / t_draco);
  }
  return out;
}

// Decode: edmc decode --null against draco_decoder of the same frames (to OBJ and to PLY).
std::string DecodeSpeed(Context& c, size_t frames) {
  std::vector<std::vector<std::string>> obj, ply;
  for (size_t t = 0; t < frames; ++t) {
    const std::string drc = c.tmp + "/f" + std::to_string(t) + ".drc";
    obj.push_back({"draco_decoder", "-i", drc, "-o", c.tmp + "/d.obj"});
    ply.push_back({"draco_decoder", "-i", drc, "-o", c.tmp + "/d.ply"});
  }
  const double t_obj = BestSequential(obj, c.o.repeats, &c.ok), t_ply = BestSequential(ply, c.o.repeats, &c.ok);
  const double t_ed = BestSequential({{c.edmc, "decode", c.tmp + "/s.edm", "--null"}}, c.o.repeats, &c.ok);
  const double n = double(frames);
  return "| decode " + std::to_string(frames) + " frames | " +
         Fmt("OBJ %.1f frames/s, PLY %.1f frames/s | ", n / t_obj, n / t_ply) + Fmt("%.1f frames/s (`--null`) | ", n / t_ed) +
         Fmt("**%.1fx** faster than to OBJ, %.1fx than to PLY |\n", t_obj / t_ed, t_ply / t_ed);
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
         Fmt("**%.3fx** (target at most 1.15x) |\n", double(rss8) / double(rss1)) ;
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
         Fmt("2 processes: **%.2fx** the throughput of 1 (Draco %.2fx) |\n", one / two, d_one / d_two);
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
  out << "\n### Speed and memory against Draco's tools (same run, fastest of " << o.repeats << ")\n\n"
      << "| what | Draco (`draco_encoder -qp 10 -cl 7`, `draco_decoder`) | edmc | ratio |\n|---|---|---|---|\n";
  std::fprintf(stderr, "bench speed: encode\n");
  out << EncodeSpeed(c, dancer, *dancer_frames);
  std::fprintf(stderr, "bench speed: decode\n");
  out << DecodeSpeed(c, dancer_frames->size());
  std::fprintf(stderr, "bench speed: memory\n");
  out << Memory(c, *cesium_frames);
  std::fprintf(stderr, "bench speed: shards\n");
  out << Shards(c, samba, *samba_frames);
  if (!c.ok) out << "\n**A command failed during this run; the figures above are not valid.**\n";
  fs::remove_all(c.tmp);
  return out.str();
}

}  // namespace edmc::bench
