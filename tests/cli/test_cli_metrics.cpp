// The real `edmc` binary on the field's measures: `eval --mpeg` (D1/D2 PSNR, --peak, the JSON and
// CSV columns) and `bdrate` (a published example, its options and refusals).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "codec/io/mesh_io.h"
#include "tests/support/mesh_generators.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

namespace edmc {
namespace {

test::CommandRun Edmc(const std::string& args) { return test::RunCommand(std::string(EDMC_CLI_PATH) + " " + args); }

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

void WriteText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// The first `"key": number` in a JSON text (the sequence figures come before per_frame).
double JsonNumber(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\": ([-+0-9.eE]+)"))) return NAN;
  return std::stod(m[1]);
}

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Three generated frames with changing topology, and their all-intra stream.
struct Fixture {
  std::string dir, edm;
};
Fixture MakeStream(const std::string& name) {
  Fixture f{test::TempDir(name), ""};
  std::vector<Mesh> seq = test::MakeFigureSequence(3, true);
  for (size_t t = 0; t < seq.size(); ++t)
    EXPECT_TRUE(WriteMesh(f.dir + "/f" + std::to_string(t) + ".obj", seq[t], false).ok());
  f.edm = test::TempDir(name + "_out") + "/s.edm";
  test::CommandRun enc = Edmc("encode " + f.dir + " -o " + f.edm + " --intra --qp 8 -q");
  EXPECT_EQ(enc.code, 0) << enc.output;
  return f;
}

TEST(CliMetrics, EvalMpegTableJsonAndCsv) {
  const Fixture f = MakeStream("cli_mpeg");
  const std::string out = test::TempDir("cli_mpeg_reports");
  test::CommandRun r = Edmc("eval " + f.dir + " " + f.edm + " --mpeg --mpeg-grid 256 --json " + out +
                            "/e.json --csv " + out + "/e.csv -q");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("MPEG D1 (point-to-point) and D2 (point-to-plane), grid 256"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("D1 PSNR (mean over frames)"), std::string::npos);
  const std::string json = ReadText(out + "/e.json");
  for (const char* key : {"\"peak\"", "\"grid_size\": 256"}) EXPECT_EQ(Count(json, key), 1) << key;
  for (const char* key : {"\"d1_psnr\"", "\"d2_psnr\"", "\"d1_mse\"", "\"d2_mse\""})
    EXPECT_EQ(Count(json, key), 4) << key;  // the sequence's mean and each frame's
  for (const char* key : {"\"d1_mse_source_to_decoded\"", "\"d2_mse_decoded_to_source\"", "\"source_points\""})
    EXPECT_EQ(Count(json, key), 3) << key;
  const double d1 = JsonNumber(json, "d1_psnr"), d2 = JsonNumber(json, "d2_psnr");
  EXPECT_GT(d1, 30);
  EXPECT_LT(d1, 120);
  EXPECT_GT(d2, d1);  // quantisation error lies partly along the surface, which D2 ignores
  const std::string csv = ReadText(out + "/e.csv");
  EXPECT_NE(csv.find(",rms_sym,hausdorff,source_points,decoded_points,d1_mse_source_to_decoded,"), std::string::npos) << csv;
  EXPECT_EQ(Count(csv, "\n"), 4);
  // Without --mpeg the report is as it was: no MPEG keys.
  r = Edmc("eval " + f.dir + " " + f.edm + " --json - -q");
  ASSERT_EQ(r.code, 0);
  EXPECT_EQ(r.output.find("d1_psnr"), std::string::npos);
}

TEST(CliMetrics, PeakChoices) {
  const Fixture f = MakeStream("cli_peak");
  auto psnr = [&](const std::string& peak) {
    test::CommandRun r = Edmc("eval " + f.dir + " " + f.edm + " --mpeg --mpeg-grid 128 --json - -q " + peak);
    EXPECT_EQ(r.code, 0) << r.output;
    return std::make_pair(JsonNumber(r.output, "d1_psnr"), JsonNumber(r.output, "peak"));
  };
  const auto side = psnr(""), diag = psnr("--peak diag"), twice = psnr("--peak " + std::to_string(2 * psnr("").second));
  EXPECT_GT(diag.second, side.second);
  EXPECT_NEAR(diag.first - side.first, 20 * std::log10(diag.second / side.second), 1e-4);
  EXPECT_NEAR(twice.first - side.first, 20 * std::log10(2.0), 1e-4);
  EXPECT_EQ(Edmc("eval " + f.dir + " " + f.edm + " --peak 2").code, 1);  // needs --mpeg
  EXPECT_EQ(Edmc("eval " + f.dir + " " + f.edm + " --mpeg --peak -1").code, 1);
  EXPECT_EQ(Edmc("eval " + f.dir + " " + f.edm + " --mpeg --peak tall").code, 1);
  EXPECT_EQ(Edmc("eval " + f.dir + " " + f.edm + " --mpeg --mpeg-grid 1").code, 1);
}

// The FAU-LMS bjontegaard README's example pair (tests/codec/test_bd_rate.cpp cites it).
const char kAnchor[] = "label,bits,frames,bpvf,d1_psnr,rmse\n"
                       "r1,9487760,1000,9487.76,40.037,0.0100\n# a comment\n"
                       "r2,4593600,1000,4593.60,38.615,0.0120\n"
                       "r3,2486440,1000,2486.44,36.845,0.0150\n"
                       "r4,1358240,1000,1358.24,34.851,0.0190\n";
const char kTest[] = "label,bits,frames,bpvf,d1_psnr,rmse\n"
                     "r1,9787800,1000,9787.80,40.121,0.0098\n"
                     "r2,4469000,1000,4469.00,38.651,0.0121\n"
                     "r3,2451520,1000,2451.52,36.970,0.0149\n"
                     "r4,1356240,1000,1356.24,34.987,0.0185\n";

TEST(CliMetrics, BdrateReproducesThePublishedExample) {
  const std::string dir = test::TempDir("cli_bdrate");
  WriteText(dir + "/a.csv", kAnchor);
  WriteText(dir + "/b.csv", kTest);
  test::CommandRun r = Edmc("bdrate " + dir + "/a.csv " + dir + "/b.csv");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("BD-rate -4.4175 %"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("BD-PSNR +0.1197 dB"), std::string::npos) << r.output;
  EXPECT_NE(Edmc("bdrate " + dir + "/a.csv " + dir + "/b.csv --method cubic").output.find("BD-rate -4.4205 %"),
            std::string::npos);
  r = Edmc("bdrate " + dir + "/a.csv " + dir + "/b.csv --json -");
  ASSERT_EQ(r.code, 0);
  EXPECT_NEAR(JsonNumber(r.output, "bd_rate_percent"), -4.417485350589045, 1e-7);
  // Mbps at 30 fps from bits and frames: a constant factor, the same BD-rate.
  r = Edmc("bdrate " + dir + "/a.csv " + dir + "/b.csv --fps 30 --json -");
  EXPECT_NEAR(JsonNumber(r.output, "bd_rate_percent"), -4.417485350589045, 1e-7);
  EXPECT_NE(r.output.find("\"rate\": \"mbps\""), std::string::npos);
  // An RMS error column as -20 log10(rmse) dB; lower rmse in the test = a gain.
  r = Edmc("bdrate " + dir + "/a.csv " + dir + "/b.csv --distortion rmse");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("quality -20 log10(rmse) dB"), std::string::npos) << r.output;
  // A test curve at a hundredth of the rate: BD-rate -99 %, BD-PSNR n/a (no shared rate).
  WriteText(dir + "/cheap.csv", "bpvf,d1_psnr\n94.8776,40.037\n45.936,38.615\n24.8644,36.845\n13.5824,34.851\n");
  r = Edmc("bdrate " + dir + "/a.csv " + dir + "/cheap.csv --json -");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NEAR(JsonNumber(r.output, "bd_rate_percent"), -99.0, 1e-6);
  EXPECT_NE(r.output.find("\"bd_psnr_db\": null"), std::string::npos) << r.output;
  EXPECT_NE(Edmc("bdrate " + dir + "/a.csv " + dir + "/cheap.csv").output.find("BD-PSNR n/a: the curves share no rate"),
            std::string::npos);
}

TEST(CliMetrics, BdrateRefusals) {
  const std::string dir = test::TempDir("cli_bdrate_bad");
  WriteText(dir + "/a.csv", kAnchor);
  WriteText(dir + "/b.csv", kTest);
  WriteText(dir + "/three.csv", "bpvf,d1_psnr\n1,30\n2,33\n4,36\n");
  WriteText(dir + "/ragged.csv", "bpvf,d1_psnr\n1,30\n2\n");
  test::CommandRun r = Edmc("bdrate " + dir + "/a.csv " + dir + "/three.csv");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("at least 4"), std::string::npos) << r.output;
  r = Edmc("bdrate " + dir + "/a.csv " + dir + "/b.csv --quality d2_psnr");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("no column 'd2_psnr'"), std::string::npos) << r.output;
  r = Edmc("bdrate " + dir + "/a.csv " + dir + "/ragged.csv");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("ragged.csv:3"), std::string::npos) << r.output;
  EXPECT_EQ(Edmc("bdrate " + dir + "/a.csv " + dir + "/missing.csv").code, 2);
  EXPECT_EQ(Edmc("bdrate " + dir + "/a.csv " + dir + "/b.csv --quality d1_psnr --distortion rmse").code, 1);
  EXPECT_EQ(Edmc("bdrate " + dir + "/a.csv " + dir + "/b.csv --method spline").code, 1);
  EXPECT_EQ(Edmc("bdrate " + dir + "/a.csv").code, 1);
}

}  // namespace
}  // namespace edmc
