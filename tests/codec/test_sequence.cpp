// Sequences on disk: numeric frame order, folders, printf patterns, --frames ranges, and
// loading (generated frames in a temporary folder, and ../shared/data/cesiumman when present).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "codec/io/mesh_io.h"
#include "codec/io/sequence.h"
#include "tests/support/mesh_generators.h"
#include "tests/support/test_data.h"

namespace edmc {
namespace {

std::vector<std::string> Names(const std::vector<std::string>& paths) {
  std::vector<std::string> names;
  for (const std::string& p : paths) names.push_back(std::filesystem::path(p).filename().string());
  return names;
}

void Touch(const std::string& dir, const std::string& name) { std::ofstream(dir + "/" + name) << "# empty\n"; }

TEST(Sequence, NaturalOrderComparesDigitRunsAsNumbers) {
  EXPECT_TRUE(NaturalLess("frame2.obj", "frame10.obj"));
  EXPECT_FALSE(NaturalLess("frame10.obj", "frame2.obj"));
  EXPECT_TRUE(NaturalLess("frame_0009.obj", "frame_10.obj"));
  EXPECT_TRUE(NaturalLess("a9b", "a10a"));
  EXPECT_TRUE(NaturalLess("frame", "frame1"));
  EXPECT_TRUE(NaturalLess("s1_f20", "s2_f3"));
  EXPECT_FALSE(NaturalLess("same", "same"));
  // Equal numbers with different padding: exactly one order, so sorting is well defined.
  EXPECT_NE(NaturalLess("f01", "f1"), NaturalLess("f1", "f01"));
  std::vector<std::string> names = {"x10", "x9", "x100", "x0", "x09", "y1", "x1"};
  std::sort(names.begin(), names.end(), [](const auto& a, const auto& b) { return NaturalLess(a, b); });
  const std::vector<std::string> expected = {"x0", "x1", "x09", "x9", "x10", "x100", "y1"};
  EXPECT_EQ(names, expected);
}

void ExpectRange(std::string_view text, int64_t first, int64_t end, int64_t step) {
  auto range = ParseFrameRange(text);
  ASSERT_TRUE(range.ok()) << text << ": " << range.status().message();
  EXPECT_EQ(range->first, first) << text;
  EXPECT_EQ(range->end, end) << text;
  EXPECT_EQ(range->step, step) << text;
}

TEST(Sequence, ParseFrameRange) {
  ExpectRange("5:", 5, -1, 1);
  ExpectRange(":10", 0, 10, 1);
  ExpectRange("::2", 0, -1, 2);
  ExpectRange("2:8:3", 2, 8, 3);
  ExpectRange(":", 0, -1, 1);
  ExpectRange("3:9:", 3, 9, 1);
  ExpectRange("7", 7, 8, 1);
  for (const char* bad : {"", "a:b", "-1:", "1:2:3:4", "5:5", "6:2", "::0", " 1:2", "1.5:", "1:2 ",
                          "99999999999999999999:", "9223372036854775807", "+1:"}) {
    auto range = ParseFrameRange(bad);
    ASSERT_FALSE(range.ok()) << "'" << bad << "' was accepted";
    EXPECT_EQ(range.status().code(), ErrorCode::kUsage) << bad;
    EXPECT_NE(range.status().message().find(std::string("'") + bad + "'"), std::string::npos) << range.status().message();
  }
}

TEST(Sequence, FolderListsMeshFilesInNumericOrder) {
  const std::string dir = test::TempDir("sequence_folder");
  for (const char* name : {"frame_10.obj", "frame_2.obj", "frame_1.OBJ", "frame_0003.ply", "notes.txt", "frame_4.obj.bak"})
    Touch(dir, name);
  std::filesystem::create_directory(dir + "/frame_5.obj");  // a folder, not a frame
  auto frames = ListSequenceFrames(dir, {});
  ASSERT_TRUE(frames.ok()) << frames.status().message();
  const std::vector<std::string> expected = {"frame_1.OBJ", "frame_2.obj", "frame_0003.ply", "frame_10.obj"};
  EXPECT_EQ(Names(*frames), expected);
  EXPECT_EQ((*frames)[0], dir + "/frame_1.OBJ");
}

TEST(Sequence, PrintfPatternsMatchAnyNumberOfDigits) {
  const std::string dir = test::TempDir("sequence_pattern");
  for (const char* name : {"f_1.obj", "f_02.obj", "f_10.obj", "f_0003.ply", "f_x.obj", "f_.obj", "g_4.obj", "f_5.obj.tmp", "100%_7.obj"})
    Touch(dir, name);
  auto list = [&](const std::string& pattern) { return ListSequenceFrames(dir + "/" + pattern, {}); };
  auto all = list("f_%d.obj");
  ASSERT_TRUE(all.ok()) << all.status().message();
  EXPECT_EQ(Names(*all), (std::vector<std::string>{"f_1.obj", "f_02.obj", "f_10.obj"}));
  auto padded = list("f_%02d.obj");
  ASSERT_TRUE(padded.ok());
  EXPECT_EQ(Names(*padded), (std::vector<std::string>{"f_02.obj", "f_10.obj"}));
  auto ply = list("f_%04i.ply");
  ASSERT_TRUE(ply.ok());
  EXPECT_EQ(Names(*ply), (std::vector<std::string>{"f_0003.ply"}));
  auto percent = list("100%%_%u.obj");
  ASSERT_TRUE(percent.ok()) << percent.status().message();
  EXPECT_EQ(Names(*percent), (std::vector<std::string>{"100%_7.obj"}));
  EXPECT_EQ(list("f_%03d.obj").status().code(), ErrorCode::kBadInput);  // none has 3+ digits
  for (const char* bad : {"f_%s.obj", "f_%d_%d.obj", "f_%4d.obj", "f_%.obj"})
    EXPECT_EQ(list(bad).status().code(), ErrorCode::kUsage) << bad;
  auto missing = ListSequenceFrames(dir + "/nowhere/f_%d.obj", {});
  EXPECT_EQ(missing.status().code(), ErrorCode::kBadInput);
  EXPECT_NE(missing.status().message().find("nowhere"), std::string::npos);
}

TEST(Sequence, SingleFileMissingAndEmptyInputs) {
  const std::string dir = test::TempDir("sequence_inputs");
  Touch(dir, "one.ply");
  auto single = ListSequenceFrames(dir + "/one.ply", {});
  ASSERT_TRUE(single.ok());
  EXPECT_EQ(*single, std::vector<std::string>{dir + "/one.ply"});
  auto missing = ListSequenceFrames(dir + "/absent", {});
  EXPECT_EQ(missing.status().code(), ErrorCode::kBadInput);
  EXPECT_NE(missing.status().message().find(dir + "/absent"), std::string::npos);
  std::filesystem::create_directory(dir + "/empty");
  auto empty = ListSequenceFrames(dir + "/empty", {});
  EXPECT_EQ(empty.status().code(), ErrorCode::kBadInput);
  EXPECT_NE(empty.status().message().find("no .obj or .ply frames"), std::string::npos);
}

TEST(Sequence, RangesSelectPositionsInTheSortedList) {
  const std::string dir = test::TempDir("sequence_ranges");
  for (int i = 0; i < 12; ++i) Touch(dir, "frame" + std::to_string(i) + ".obj");
  auto names = [&](FrameRange range) {
    auto frames = ListSequenceFrames(dir, range);
    EXPECT_TRUE(frames.ok()) << frames.status().message();
    return frames.ok() ? Names(*frames) : std::vector<std::string>{};
  };
  EXPECT_EQ(names({2, 8, 3}), (std::vector<std::string>{"frame2.obj", "frame5.obj"}));
  EXPECT_EQ(names({10, -1, 1}), (std::vector<std::string>{"frame10.obj", "frame11.obj"}));
  EXPECT_EQ(names({0, 100, 5}), (std::vector<std::string>{"frame0.obj", "frame5.obj", "frame10.obj"}));
  EXPECT_EQ(names({3, -1, INT64_MAX}), (std::vector<std::string>{"frame3.obj"}));
  EXPECT_EQ(names(*ParseFrameRange("11")), (std::vector<std::string>{"frame11.obj"}));
  EXPECT_EQ(names({}).size(), 12u);
  auto past = ListSequenceFrames(dir, {12, -1, 1});
  EXPECT_EQ(past.status().code(), ErrorCode::kBadInput);
  EXPECT_NE(past.status().message().find("only 12 frames"), std::string::npos) << past.status().message();
  EXPECT_EQ(ListSequenceFrames(dir, {5, 3, 1}).status().code(), ErrorCode::kBadInput);
  EXPECT_EQ(ListSequenceFrames(dir, {0, 0, 1}).status().code(), ErrorCode::kBadInput);
  EXPECT_EQ(ListSequenceFrames(dir, {0, -1, 0}).status().code(), ErrorCode::kUsage);
  EXPECT_EQ(ListSequenceFrames(dir, {-1, -1, 1}).status().code(), ErrorCode::kUsage);
}

// Generated frames with changing topology, alternately .obj and .ply, come back exactly.
TEST(Sequence, LoadsGeneratedFramesWithProgress) {
  const std::string dir = test::TempDir("sequence_load");
  const std::vector<Mesh> source = test::MakeFigureSequence(6, true);
  for (size_t t = 0; t < source.size(); ++t) {
    const std::string name = "walk_" + std::to_string(t) + (t % 2 ? ".ply" : ".obj");
    ASSERT_TRUE(WriteMesh(dir + "/" + name, source[t], false).ok());
  }
  std::vector<std::pair<size_t, size_t>> calls;
  auto sequence = LoadSequence(dir, {}, [&](size_t done, size_t total) {
    calls.emplace_back(done, total);
    return true;
  });
  ASSERT_TRUE(sequence.ok()) << sequence.status().message();
  ASSERT_EQ(sequence->frames.size(), source.size());
  ASSERT_EQ(sequence->paths.size(), source.size());
  for (size_t t = 0; t < source.size(); ++t) {
    EXPECT_EQ(sequence->frames[t].positions, source[t].positions) << "frame " << t;
    EXPECT_EQ(sequence->frames[t].faces, source[t].faces) << "frame " << t;
    EXPECT_EQ(calls[t], std::make_pair(t + 1, source.size()));
  }
  EXPECT_EQ(calls.size(), source.size());
  EXPECT_EQ(sequence->cleaning.dropped(), 0u);
  EXPECT_NE(sequence->frames[0].vertex_count(), sequence->frames[1].vertex_count());

  auto pattern = LoadSequence(dir + "/walk_%d.ply", {0, -1, 2});  // frames 1 and 5
  ASSERT_TRUE(pattern.ok()) << pattern.status().message();
  ASSERT_EQ(pattern->frames.size(), 2u);
  EXPECT_EQ(pattern->frames[1].positions, source[5].positions);
}

TEST(Sequence, LoadCancelsAndReportsTheBadFrame) {
  const std::string dir = test::TempDir("sequence_cancel");
  const Mesh ico = test::MakeIcosphere(1, 1.0f);
  for (int t = 0; t < 4; ++t) ASSERT_TRUE(WriteMesh(dir + "/f" + std::to_string(t) + ".obj", ico, false).ok());
  int calls = 0;
  auto cancelled = LoadSequence(dir, {}, [&](size_t done, size_t) {
    ++calls;
    return done < 2;
  });
  EXPECT_EQ(cancelled.status().code(), ErrorCode::kCancelled);
  EXPECT_EQ(calls, 2);

  std::ofstream(dir + "/f2.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n";
  auto bad = LoadSequence(dir, {});
  EXPECT_EQ(bad.status().code(), ErrorCode::kBadInput);
  EXPECT_NE(bad.status().message().find(dir + "/f2.obj"), std::string::npos) << bad.status().message();
  EXPECT_NE(bad.status().message().find("face 0"), std::string::npos) << bad.status().message();
  EXPECT_TRUE(LoadSequence(dir, {0, 2, 1}).ok());  // the bad frame is outside the range
}

TEST(Sequence, LoadsCesiumMan) {
  EDMC_REQUIRE_SHARED_DATA("cesiumman");
  auto sequence = LoadSequence(test::SharedData("cesiumman"), {});
  ASSERT_TRUE(sequence.ok()) << sequence.status().message();
  ASSERT_EQ(sequence->frames.size(), 60u);
  EXPECT_EQ(Names(sequence->paths).front(), "cesiumman_0000.obj");
  EXPECT_EQ(Names(sequence->paths).back(), "cesiumman_0059.obj");
  for (const Mesh& frame : sequence->frames) {
    EXPECT_EQ(frame.vertex_count(), 2338u);  // fixed connectivity, as the data README says
    EXPECT_EQ(frame.faces, sequence->frames[0].faces);
  }
  const Aabb box = BoundingBox(sequence->frames[0]);
  EXPECT_GT(box.extent().y(), 1.0f);  // metres, y up
  EXPECT_LT(box.extent().y(), 2.5f);
  auto some = ListSequenceFrames(test::SharedData("cesiumman/cesiumman_%04d.obj"), *ParseFrameRange("10:20:5"));
  ASSERT_TRUE(some.ok()) << some.status().message();
  EXPECT_EQ(Names(*some), (std::vector<std::string>{"cesiumman_0010.obj", "cesiumman_0015.obj"}));
}

}  // namespace
}  // namespace edmc
