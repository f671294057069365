// The real edmc-studio binary: a few frames in a real GLFW window under `xvfb-run -a` (skipped
// when xvfb-run is missing), and the headless mode's outputs and exit codes.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "app/studio/caption.h"
#include "app/studio/model.h"
#include "app/studio/ui/format.h"
#include "codec/core/file_util.h"
#include "codec/encoder.h"
#include "codec/io/sequence.h"
#include "render/headless.h"
#include "render/image_diff.h"
#include "render/image_io.h"
#include "tests/support/test_data.h"

namespace edmc::studio {
namespace {

// Runs a shell command line; returns the program's exit code (-1 if it did not exit normally).
int RunCommand(const std::string& cmd) {
  const int st = std::system((cmd + " > " + test::TempDir("studio_binary_log") + "/out.txt 2>&1").c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

std::string Studio() { return EDMC_STUDIO_PATH; }
std::string Cesium() { return test::Asset("cesiumman"); }

// A --report file, parsed (a null json when it cannot be read).
nlohmann::json ReadReport(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  return nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
}

bool HasXvfbRun() { return std::system("command -v xvfb-run > /dev/null 2>&1") == 0; }

// Not one flat colour: something was drawn.
bool HasContent(const render::Image& img) {
  int distinct = 0;
  for (size_t i = 0; i < img.rgba.size(); i += 4 * 101) distinct += img.rgba[i] != img.rgba[0];
  return distinct > 20;
}

TEST(StudioBinary, RunsInARealWindowUnderXvfbAndQuits) {
  if (!HasXvfbRun()) GTEST_SKIP() << "xvfb-run is not installed (Debian: apt-get install xvfb)";
  const std::string shot = test::TempDir("studio_xvfb") + "/window.png";
  const int code = RunCommand("xvfb-run -a -s '-screen 0 1280x800x24' " + Studio() + " " + Cesium() +
                       " --frames 0:4 --size 960x540 --quit-after 3 --screenshot " + shot);
  ASSERT_EQ(code, 0);
  auto img = render::ReadPng(shot);
  ASSERT_TRUE(img.ok()) << img.error();
  EXPECT_EQ(img->width, 960);
  EXPECT_EQ(img->height, 540);
  EXPECT_TRUE(HasContent(*img));
}

TEST(StudioBinary, HeadlessWritesTheScreenshotAndOneView) {
  if (!render::HeadlessContext::DisplayAvailable()) GTEST_SKIP() << "no EGL display on this machine";
  const std::string dir = test::TempDir("studio_headless");
  ASSERT_EQ(RunCommand(Studio() + " " + Cesium() + " --frames 0:3 --headless --size 800x450 --frame 2 --screenshot " + dir +
                "/ui.png"),
            0);
  auto ui = render::ReadPng(dir + "/ui.png");
  ASSERT_TRUE(ui.ok()) << ui.error();
  EXPECT_EQ(ui->width, 800);
  EXPECT_TRUE(HasContent(*ui));
  ASSERT_EQ(RunCommand(Studio() + " " + Cesium() + " --frames 0:3 --headless --size 800x450 --view source --screenshot " +
                dir + "/source.png"),
            0);
  auto view = render::ReadPng(dir + "/source.png");
  ASSERT_TRUE(view.ok()) << view.error();
  EXPECT_LT(view->width, 800 / 2);  // one of three views
  EXPECT_TRUE(HasContent(*view));
  // --record: one PNG per frame of the timeline, then it quits.
  ASSERT_EQ(RunCommand(Studio() + " " + Cesium() + " --frames 0:3 --headless --size 480x270 --record " + dir + "/rec"), 0);
  for (const char* f : {"frame_0000.png", "frame_0001.png", "frame_0002.png"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/rec/" + f)) << f;
  EXPECT_FALSE(std::filesystem::exists(dir + "/rec/frame_0003.png"));
}

TEST(StudioBinary, ExitCodes) {
  EXPECT_EQ(RunCommand(Studio() + " --help"), 0);
  EXPECT_EQ(RunCommand(Studio() + " --no-such-flag"), 1);
  EXPECT_EQ(RunCommand(Studio() + " --size 12"), 1);
  EXPECT_EQ(RunCommand(Studio() + " --frame best"), 1);
  EXPECT_EQ(RunCommand(Studio() + " --focus somewhere"), 1);
  EXPECT_EQ(RunCommand(Studio() + " --error both-ways"), 1);
  EXPECT_EQ(RunCommand(Studio() + " --min-seconds -2"), 1);
  EXPECT_EQ(RunCommand(Studio() + " --diff"), 1) << "--diff needs two runs";
  EXPECT_EQ(RunCommand(Studio() + " --patches sometimes"), 1);
  EXPECT_EQ(RunCommand(Studio() + " --refine 9"), 1);
  EXPECT_EQ(RunCommand(Studio() + " --patch-threshold x"), 1);
  if (!render::HeadlessContext::DisplayAvailable()) GTEST_SKIP() << "no EGL display on this machine";
  const std::string dir = test::TempDir("studio_exit");
  EXPECT_EQ(RunCommand(Studio() + " /nonexistent/sequence --headless --screenshot " + dir + "/x.png"), 2);
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.png"));
  EXPECT_EQ(RunCommand(Studio() + " " + Cesium() + " --frames 0:2 --headless --screenshot /nonexistent/dir/x.png"), 4);
}

// The CLI's edit flags reach a headless encode (issue 16): CesiumMan with every edit forced.
TEST(StudioBinary, HeadlessEncodeWithForcedEdits) {
  if (!render::HeadlessContext::DisplayAvailable()) GTEST_SKIP() << "no EGL display on this machine";
  const std::string shot = test::TempDir("studio_edits_binary") + "/edits.png";
  EXPECT_EQ(RunCommand(Studio() + " " + Cesium() + " --frames 0:4 --headless --encode --gof 4 --nodes 16 --no-mode-decision"
                       " --patches always --refine always --patch-threshold 0.002 --face-origin --frame 3 --size 960x540"
                       " --screenshot " + shot),
            0);
  EXPECT_TRUE(std::filesystem::exists(shot));
}

// Reads one line of a command's standard output ("" if it fails).
std::string Output(const std::string& cmd) {
  std::string out;
  if (FILE* f = popen((cmd + " 2>/dev/null").c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, f)) out += buf;
    pclose(f);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

bool HasFfmpeg() { return std::system("command -v ffmpeg > /dev/null 2>&1 && command -v ffprobe > /dev/null 2>&1") == 0; }

// "width,height,frames" of a video's first stream, as ffprobe decodes it.
std::string Probe(const std::string& video) {
  return Output("ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=width,height,nb_read_frames "
                "-of csv=p=0 '" + video + "'");
}

TEST(StudioBinary, HeadlessVideoOfTenFramesIsAPlayableMp4) {
  if (!render::HeadlessContext::DisplayAvailable()) GTEST_SKIP() << "no EGL display on this machine";
  if (!HasFfmpeg()) GTEST_SKIP() << "ffmpeg / ffprobe not installed (Debian: apt-get install ffmpeg): PNG frames only";
  const std::string dir = test::TempDir("studio_video");
  ASSERT_EQ(RunCommand(Studio() + " " + Cesium() + " --frames 0:10 --headless --size 320x180 --video " + dir + "/play.mp4"), 0);
  // 10 frames would last 0.33 s: each is held 3 video frames and the pass loops, 3 s in all.
  EXPECT_EQ(Probe(dir + "/play.mp4"), "320,180,90");
  EXPECT_FALSE(std::filesystem::exists(dir + "/play.mp4.part"));
  // A turntable: one whole turn of 12 s at 2 frames/s, the 3 frames of the sequence looping.
  ASSERT_EQ(RunCommand(Studio() + " " + Cesium() + " --frames 0:3 --headless --size 256x145 --video " + dir +
                       "/turn.mp4 --turntable --fps 2"),
            0);
  EXPECT_EQ(Probe(dir + "/turn.mp4"), "256,146,24");  // odd heights are padded to even for H.264
}

// --compare: two streams of one sequence side by side, with the source for their heatmaps.
TEST(StudioBinary, HeadlessCompareOfTwoStreams) {
  if (!render::HeadlessContext::DisplayAvailable()) GTEST_SKIP() << "no EGL display on this machine";
  const std::string dir = test::TempDir("studio_compare");
  Expected<Sequence> seq = LoadSequence(Cesium(), FrameRange{0, 4, 1});
  ASSERT_TRUE(seq.ok()) << seq.status().message();
  for (int nodes : {16, 64}) {
    EncoderSettings s;
    s.gof_size = 4;
    s.nodes = nodes;
    s.vertex_errors = false;
    Expected<EncodeResult> r = EncodeSequence(seq->frames, s);
    ASSERT_TRUE(r.ok()) << r.status().message();
    ASSERT_TRUE(WriteFileAtomic(dir + "/n" + std::to_string(nodes) + ".edm", r->stream, true).ok());
  }
  ASSERT_EQ(RunCommand(Studio() + " " + Cesium() + " --frames 0:4 --headless --size 960x540 --compare " + dir + "/n16.edm " +
                       dir + "/n64.edm --frame 3 --screenshot " + dir + "/ab.png"),
            0);
  auto ab = render::ReadPng(dir + "/ab.png");
  ASSERT_TRUE(ab.ok()) << ab.error();
  EXPECT_TRUE(HasContent(*ab));
  // The command: without --frame it opens on a P-frame of both runs (frame 0, the
  // I-frame they share, is grey in A - B), and the report carries the winner table.
  ASSERT_EQ(RunCommand(Studio() + " " + Cesium() + " --frames 0:4 --headless --size 960x540 --compare " + dir + "/n16.edm " +
                       dir + "/n64.edm --diff --screenshot " + dir + "/d.png --report " + dir + "/d.json"),
            0);
  const nlohmann::json d = ReadReport(dir + "/d.json");
  ASSERT_TRUE(d.is_object());
  EXPECT_TRUE(d["comparing"].get<bool>());
  EXPECT_GT(d["frame"].get<int>(), 0);
  EXPECT_EQ(d["frames"]["a"]["type"], "P");
  EXPECT_EQ(d["frames"]["b"]["type"], "P");
  EXPECT_TRUE(d["scale"]["locked"].get<bool>());
  EXPECT_TRUE(d["scale"]["diff_shown"].get<bool>());
  EXPECT_TRUE(d["scale"]["diff_range_fixed_for_pair"].get<bool>());
  EXPECT_GT(d["scale"]["diff_range"].get<double>(), 0);
  const nlohmann::json& w = d["winner_table"];
  ASSERT_TRUE(w.is_object());
  EXPECT_EQ(w["frame"], d["frame"]);
  ASSERT_EQ(w["parts"].size(), 3u);
  EXPECT_EQ(w["parts"][0]["name"], "head / torso");
  EXPECT_GT(w["regions"].size(), 0u);
  EXPECT_EQ(w["a_wins"].get<int>() + w["b_wins"].get<int>() <= int(w["regions"].size()), true);
  for (const auto& row : w["regions"]) EXPECT_GT(row["rms_a_percent_diag"].get<double>(), 0) << row;
  // --diff: B's heatmap becomes A - B (the command, on CesiumMan).
  for (const char* diff : {"", " --diff"})
    ASSERT_EQ(RunCommand(Studio() + " " + Cesium() + " --frames 0:4 --headless --size 960x540 --compare " + dir + "/n16.edm " +
                         dir + "/n64.edm --frame 3 --view error-b --screenshot " + dir + "/eb" + (diff[0] ? "_diff" : "") +
                         ".png" + diff),
              0);
  auto heat = render::ReadPng(dir + "/eb.png"), diff = render::ReadPng(dir + "/eb_diff.png");
  ASSERT_TRUE(heat.ok() && diff.ok());
  EXPECT_TRUE(HasContent(*diff));
  EXPECT_GT(render::CompareImages(*heat, *diff, 10).pixels_over, 500);
  EXPECT_EQ(RunCommand(Studio() + " --headless --compare " + dir + "/n16.edm /nonexistent.edm --screenshot " + dir + "/x.png"), 2);
}

// The other commands on CesiumMan: the worst frame with the camera on its worst point,
// and the equal-rate Draco pair.
TEST(StudioBinary, HeadlessWorstFocusAndEqualRateDraco) {
  if (!render::HeadlessContext::DisplayAvailable()) GTEST_SKIP() << "no EGL display on this machine";
  const std::string dir = test::TempDir("studio_worst");
  ASSERT_EQ(RunCommand(Studio() + " " + Cesium() + " --frames 0:4 --gof 4 --headless --size 640x360 --encode --frame worst" +
                       " --focus worst --view decoded --screenshot " + dir + "/w.png"),
            0);
  ASSERT_EQ(RunCommand(Studio() + " " + Cesium() + " --frames 0:4 --gof 4 --headless --size 640x360 --encode --view decoded" +
                       " --screenshot " + dir + "/home.png"),
            0);
  auto w = render::ReadPng(dir + "/w.png"), home = render::ReadPng(dir + "/home.png");
  ASSERT_TRUE(w.ok() && home.ok());
  EXPECT_TRUE(HasContent(*w));
  EXPECT_GT(render::CompareImages(*w, *home, 10).pixels_over, 2000) << "the camera moved to the worst point";
  ASSERT_EQ(RunCommand(Studio() + " " + Cesium() + " --frames 0:4 --gof 4 --headless --size 640x360 --encode --compare-draco" +
                       " --diff --screenshot " + dir + "/draco.png"),
            0);
  auto pair = render::ReadPng(dir + "/draco.png");
  ASSERT_TRUE(pair.ok());
  EXPECT_TRUE(HasContent(*pair));
}

// The fair demo (the second command, on CesiumMan): Draco paired at equal quality, the
// nearest of the qps it measured, both RMSEs in the caption the picture shows, and a clip of
// at least 3 s; --draco-match rate keeps the equal-rate pair, flagged below qp 7.
TEST(StudioBinary, HeadlessDracoDemoAtEqualQuality) {
  if (!render::HeadlessContext::DisplayAvailable()) GTEST_SKIP() << "no EGL display on this machine";
  const std::string dir = test::TempDir("studio_fair");
  const bool video = HasFfmpeg();
  ASSERT_EQ(RunCommand(Studio() + " " + Cesium() + " --frames 0:4 --gof 4 --headless --size 640x360 --encode --compare-draco" +
                       " --present --screenshot " + dir + "/e.png --report " + dir + "/e.json" +
                       (video ? " --video " + dir + "/e.mp4" : std::string())),
            0);
  const nlohmann::json e = ReadReport(dir + "/e.json");
  ASSERT_TRUE(e.is_object());
  const nlohmann::json& p = e["draco_pairing"];
  ASSERT_TRUE(p.is_object()) << e.dump();
  EXPECT_EQ(p["match"], "quality");
  const double target = p["edmc_rmse"].get<double>(), got = p["draco_rmse"].get<double>();
  ASSERT_GT(target, 0);
  ASSERT_GE(p["probes"].size(), 2u) << "the search saw both sides of the target";
  for (const auto& probe : p["probes"])  // nearest on a log scale of all it measured
    EXPECT_LE(std::abs(std::log(got / target)), std::abs(std::log(probe[1].get<double>() / target)) + 1e-9) << probe;
  EXPECT_NEAR(p["bits_ratio"].get<double>(), p["draco_bpvf"].get<double>() / p["edmc_bpvf"].get<double>(), 1e-9);
  EXPECT_EQ(p["below_fair_qp"].get<bool>(), p["qp"].get<int>() < kFairDracoQp);
  // The caption drawn says both RMSEs and what Draco needs for this quality.
  ASSERT_TRUE(e["caption"]["drawn"].get<bool>());
  const std::string caption = e["caption"]["lines"][0].get<std::string>() + "\n" + e["caption"]["lines"][1].get<std::string>();
  EXPECT_NE(caption.find(FormatPercent(p["edmc_rmse_percent_diag"].get<double>() / 100)), std::string::npos) << caption;
  EXPECT_NE(caption.find(FormatPercent(p["draco_rmse_percent_diag"].get<double>() / 100)), std::string::npos) << caption;
  EXPECT_NE(caption.find("needs " + RatioText(p["bits_ratio"].get<double>()) + " the bits"), std::string::npos) << caption;
  if (video) {
    const std::string seconds = Output("ffprobe -v error -show_entries format=duration -of csv=p=0 '" + dir + "/e.mp4'");
    EXPECT_GE(std::atof(seconds.c_str()), 3.0) << seconds;
  }
  ASSERT_EQ(RunCommand(Studio() + " " + Cesium() + " --frames 0:4 --gof 4 --headless --size 640x360 --encode --compare-draco" +
                       " --draco-match rate --present --screenshot " + dir + "/r.png --report " + dir + "/r.json"),
            0);
  const nlohmann::json r = ReadReport(dir + "/r.json");
  ASSERT_TRUE(r["draco_pairing"].is_object());
  EXPECT_EQ(r["draco_pairing"]["match"], "rate");
  const bool low = r["draco_pairing"]["qp"].get<int>() < kFairDracoQp;
  EXPECT_EQ(r["draco_pairing"]["below_fair_qp"].get<bool>(), low);
  const std::string b_line = r["caption"]["lines"][1].get<std::string>();
  EXPECT_EQ(b_line.find("coarse") != std::string::npos, low) << b_line;
}

}  // namespace
}  // namespace edmc::studio
