// The real `edmc` binary's reports (issue 26): --version, info --json, eval --bits/--rate-from for
// external decodes, bdrate's akima method and overlap warning; every JSON parses (nlohmann).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>

#include "codec/io/mesh_io.h"
#include "edmc/version.h"
#include "tests/support/mesh_generators.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

namespace edmc {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

test::CommandRun Edmc(const std::string& args, bool merge_stderr = true) {
  return test::RunCommand(std::string(EDMC_CLI_PATH) + " " + args, merge_stderr);
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

void WriteText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// Four generated frames (changing topology) in GoFs of 2: I- and P-frames.
struct Fixture {
  std::string dir, src, edm;
};
Fixture MakeStream(const std::string& name) {
  Fixture f{test::TempDir(name), "", ""};
  f.src = f.dir + "/src";
  fs::create_directories(f.src);
  std::vector<Mesh> seq = test::MakeFigureSequence(4, true);
  for (size_t t = 0; t < seq.size(); ++t) EXPECT_TRUE(WriteMesh(f.src + "/f" + std::to_string(t) + ".obj", seq[t], false).ok());
  f.edm = f.dir + "/s.edm";
  const test::CommandRun r = Edmc("encode " + f.src + " -o " + f.edm + " --gof 2 --nodes 30 --residual off --max-drift 0 -q");
  EXPECT_EQ(r.code, 0) << r.output;
  return f;
}

TEST(CliReports, VersionIsTheProjects) {
  const test::CommandRun r = Edmc("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.output, std::string("edmc ") + EDMC_VERSION_STRING + "\n");
  EXPECT_TRUE(std::regex_match(std::string(EDMC_VERSION_STRING), std::regex("[0-9]+\\.[0-9]+\\.[0-9]+")));
}

TEST(CliReports, InfoJsonStatesWhatTheTableShows) {
  const Fixture f = MakeStream("cli_info_json");
  const test::CommandRun table = Edmc("info " + f.edm);
  ASSERT_EQ(table.code, 0) << table.output;
  const test::CommandRun r = Edmc("info " + f.edm + " --json -", /*merge_stderr=*/false);
  ASSERT_EQ(r.code, 0) << r.output;
  const json j = json::parse(r.output);  // stdout holds the JSON only
  EXPECT_EQ(j["bytes"], fs::file_size(f.edm));
  EXPECT_EQ(j["frames"], 4);
  EXPECT_EQ(j["gofs"], 2);
  EXPECT_EQ(j["format"], "1.2");
  EXPECT_NE(table.output.find("frames      4 in 2 GoFs"), std::string::npos) << table.output;
  ASSERT_EQ(j["frame_table"].size(), 4u);
  ASSERT_EQ(j["gof_table"].size(), 2u);
  uint64_t bits = 0, vertices = 0;
  for (int t = 0; t < 4; ++t) {
    const json& row = j["frame_table"][t];
    EXPECT_EQ(row["index"], t);
    EXPECT_EQ(row["type"], t % 2 ? "P" : "I");
    EXPECT_EQ(row["gof"], t / 2);
    bits += row["bits"].get<uint64_t>();
    vertices += row["source_vertices"].get<uint64_t>();
    // The split adds up to the frame's rate.
    EXPECT_NEAR(row["motion_bpvf"].get<double>() + row["displacement_bpvf"].get<double>() + row["patch_bpvf"].get<double>(),
                row["bpvf"].get<double>(), 1e-9);
  }
  EXPECT_LE(bits, 8 * j["bytes"].get<uint64_t>());  // the frames' chunks, without the header and index
  EXPECT_EQ(vertices, j["source_vertices"]);
  EXPECT_DOUBLE_EQ(j["bpvf"].get<double>(), 8.0 * j["bytes"].get<double>() / double(vertices));
  EXPECT_EQ(j["gof_table"][1]["first_frame"], 2);
  // To a file: the table still goes to stdout; the file follows the output rule.
  const std::string out = f.dir + "/info.json";
  EXPECT_EQ(Edmc("info " + f.edm + " --json " + out).output, table.output);
  EXPECT_EQ(json::parse(ReadText(out)), j);
  const test::CommandRun again = Edmc("info " + f.edm + " --json " + out);
  EXPECT_EQ(again.code, 4) << again.output;
  EXPECT_EQ(Edmc("info " + f.edm + " --json " + f.dir + "/no/info.json").code, 4);
  EXPECT_EQ(Edmc("info " + f.edm + " --json " + out + " -y").code, 0);
}

TEST(CliReports, EvalTakesTheRateOfAnExternalDecode) {
  const Fixture f = MakeStream("cli_eval_bits");
  const std::string dec = f.dir + "/dec";
  ASSERT_EQ(Edmc("decode " + f.edm + " -o " + dec + " --format drc --manifest -q").code, 0);
  ASSERT_EQ(Edmc("decode " + f.edm + " -o " + dec + "_obj -q").code, 0);
  const json stream = json::parse(Edmc("eval " + f.src + " " + f.edm + " --json - -q", false).output);
  const json none = json::parse(Edmc("eval " + f.src + " " + dec + "_obj --json - -q", false).output);
  EXPECT_EQ(none["bits"], 0);
  EXPECT_EQ(none["bpvf"], 0.0);
  const json given = json::parse(Edmc("eval " + f.src + " " + dec + "_obj --bits 123456 --json - -q", false).output);
  EXPECT_EQ(given["bits"], 123456);
  EXPECT_DOUBLE_EQ(given["bpvf"].get<double>(), 123456.0 / stream["source_vertices"].get<double>());
  EXPECT_EQ(given["rmse_seq"], none["rmse_seq"]);  // the distortion is the same
  for (const json& row : given["per_frame"]) EXPECT_EQ(row["type"], "-");
  // --rate-from a folder: its files but the manifest; a list of files adds up the same.
  uintmax_t bytes = 0;
  std::string list;
  for (int t = 0; t < 4; ++t) {
    const std::string file = dec + "/frame_000" + std::to_string(t) + ".drc";
    bytes += fs::file_size(file);
    list += (t ? "," : "") + file;
  }
  const json folder = json::parse(Edmc("eval " + f.src + " " + dec + "_obj --rate-from " + dec + " --json - -q", false).output);
  EXPECT_EQ(folder["bits"], 8 * bytes);
  const json files = json::parse(Edmc("eval " + f.src + " " + dec + "_obj --rate-from " + list + " --json - -q", false).output);
  EXPECT_EQ(files["bits"], 8 * bytes);
  // Refusals: a stream has its own rate; not both; not a number; a missing path.
  EXPECT_EQ(Edmc("eval " + f.src + " " + f.edm + " --bits 100 -q").code, 1);
  EXPECT_EQ(Edmc("eval " + f.src + " " + dec + "_obj --bits 100 --rate-from " + dec + " -q").code, 1);
  EXPECT_EQ(Edmc("eval " + f.src + " " + dec + "_obj --bits 1e5 -q").code, 1);
  EXPECT_EQ(Edmc("eval " + f.src + " " + dec + "_obj --bits 0 -q").code, 1);
  const test::CommandRun missing = Edmc("eval " + f.src + " " + dec + "_obj --rate-from " + f.dir + "/none -q");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.output.find("no such file or folder"), std::string::npos) << missing.output;
}

// The FAU-LMS bjontegaard README's example pair (as test_cli_metrics.cpp).
const char kAnchor[] = "bpvf,d1_psnr\n9487.76,40.037\n4593.60,38.615\n2486.44,36.845\n1358.24,34.851\n";
const char kTest[] = "bpvf,d1_psnr\n9787.80,40.121\n4469.00,38.651\n2451.52,36.970\n1356.24,34.987\n";

TEST(CliReports, BdrateAkimaAgreesWithScipy) {
  const std::string dir = test::TempDir("cli_bdrate_akima");
  WriteText(dir + "/a.csv", kAnchor);
  WriteText(dir + "/b.csv", kTest);
  const test::CommandRun r = Edmc("bdrate " + dir + "/a.csv " + dir + "/b.csv --method akima --json -");
  ASSERT_EQ(r.code, 0) << r.output;
  const json j = json::parse(r.output);
  // scipy 1.10's Akima1DInterpolator, integrated exactly (log10 rate over PSNR, and back):
  EXPECT_NEAR(j["bd_rate_percent"].get<double>(), -4.425245156997493, 1e-9);
  EXPECT_NEAR(j["bd_psnr_db"].get<double>(), 0.11940927028529469, 1e-9);
  EXPECT_EQ(j["method"], "akima");
  EXPECT_TRUE(j["warning"].is_null());  // these curves share 96 % of their quality interval
  EXPECT_GT(j["quality_overlap"].get<double>(), 0.75);
}

TEST(CliReports, BdrateWarnsWhenTheCurvesBarelyOverlap) {
  const std::string dir = test::TempDir("cli_bdrate_overlap");
  WriteText(dir + "/a.csv", kAnchor);  // 34.851 .. 40.037 dB
  // 38.0 .. 44.0 dB at similar rates: 2.037 dB shared of 6 -> 33 %.
  WriteText(dir + "/hi.csv", "bpvf,d1_psnr\n9000,44.0\n4500,42.0\n2400,40.0\n1300,38.0\n");
  const test::CommandRun split = Edmc("bdrate " + dir + "/a.csv " + dir + "/hi.csv --json -", /*merge_stderr=*/false);
  ASSERT_EQ(split.code, 0) << split.output;
  const json j = json::parse(split.output);
  EXPECT_NEAR(j["quality_overlap"].get<double>(), (40.037 - 38.0) / 6.0, 1e-12);
  ASSERT_TRUE(j["warning"].is_string());
  EXPECT_NE(j["warning"].get<std::string>().find("share only 33 % of their quality interval"), std::string::npos) << j;
  const test::CommandRun text = Edmc("bdrate " + dir + "/a.csv " + dir + "/hi.csv");
  EXPECT_NE(text.output.find("edmc: warning: BD-rate: the curves share only 33 %"), std::string::npos) << text.output;
  EXPECT_EQ(text.code, 0);
  // The same curve against itself: full overlap, no warning.
  const json same = json::parse(Edmc("bdrate " + dir + "/a.csv " + dir + "/a.csv --json -", false).output);
  EXPECT_EQ(same["quality_overlap"], 1.0);
  EXPECT_EQ(same["rate_overlap"], 1.0);
  EXPECT_TRUE(same["warning"].is_null());
}

}  // namespace
}  // namespace edmc
