// PNG writing (atomic) and reading, and the tolerant image comparison used by golden tests.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "render/image_diff.h"
#include "render/image_io.h"
#include "tests/support/test_data.h"

namespace edmc::render {
namespace {

Image Gradient(int w, int h) {
  Image img{w, h, std::vector<uint8_t>(size_t(w) * h * 4)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = &img.rgba[(size_t(y) * w + x) * 4];
      p[0] = uint8_t(x * 7), p[1] = uint8_t(y * 13), p[2] = uint8_t(x ^ y), p[3] = uint8_t(255 - x);
    }
  return img;
}

TEST(ImageIo, RoundTripsExactlyAndLeavesNoTemporaryFile) {
  const std::string dir = test::TempDir("image_io_roundtrip");
  const Image img = Gradient(37, 21);
  ASSERT_TRUE(WritePng(dir + "/a.png", img).ok());
  Result<Image> back = ReadPng(dir + "/a.png");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->width, 37);
  EXPECT_EQ(back->height, 21);
  EXPECT_EQ(back->rgba, img.rgba);
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1);
}

TEST(ImageIo, OverwritesAnExistingFile) {
  const std::string path = test::TempDir("image_io_overwrite") + "/a.png";
  ASSERT_TRUE(WritePng(path, Gradient(8, 8)).ok());
  ASSERT_TRUE(WritePng(path, Gradient(4, 3)).ok());
  Result<Image> back = ReadPng(path);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->width, 4);
}

TEST(ImageIo, WriteErrorsNameThePath) {
  const std::string dir = test::TempDir("image_io_errors");
  const Image img = Gradient(4, 4);
  Status missing_dir = WritePng(dir + "/no/such/dir/a.png", img);
  EXPECT_FALSE(missing_dir.ok());
  EXPECT_NE(missing_dir.error().find("no/such/dir"), std::string::npos) << missing_dir.error();
  EXPECT_FALSE(WritePng(dir + "/b.png", 0, 4, img.rgba.data()).ok());
  EXPECT_FALSE(WritePng(dir + "/b.png", 4, -1, img.rgba.data()).ok());
  EXPECT_FALSE(WritePng(dir + "/b.png", 4, 4, nullptr).ok());
  EXPECT_FALSE(std::filesystem::exists(dir + "/b.png"));
}

TEST(ImageIo, ReadRejectsMissingGarbageAndTruncatedFiles) {
  const std::string dir = test::TempDir("image_io_read_errors");
  Result<Image> missing = ReadPng(dir + "/none.png");
  EXPECT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("none.png"), std::string::npos);

  std::ofstream(dir + "/garbage.png") << "this is not a png at all";
  EXPECT_FALSE(ReadPng(dir + "/garbage.png").ok());

  ASSERT_TRUE(WritePng(dir + "/full.png", Gradient(64, 64)).ok());
  std::ifstream in(dir + "/full.png", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (size_t cut : {size_t(4), size_t(8), size_t(33), bytes.size() / 2}) {
    std::ofstream(dir + "/cut.png", std::ios::binary) << bytes.substr(0, cut);
    EXPECT_FALSE(ReadPng(dir + "/cut.png").ok()) << "truncated to " << cut << " bytes";
  }
}

TEST(CompareImages, CountsPixelsBeyondTolerance) {
  const Image a = Gradient(10, 10);
  Image b = a;
  EXPECT_EQ(CompareImages(a, b, 0).pixels_over, 0);
  EXPECT_EQ(CompareImages(a, b, 0).max_channel_diff, 0);
  b.rgba[4 * 17 + 1] = uint8_t(b.rgba[4 * 17 + 1] + 50);
  b.rgba[4 * 3 + 0] = uint8_t(b.rgba[4 * 3 + 0] ^ 4);
  const ImageDiff d = CompareImages(a, b, 10);
  EXPECT_TRUE(d.same_size);
  EXPECT_EQ(d.pixels_over, 1);
  EXPECT_EQ(d.max_channel_diff, 50);
  EXPECT_NEAR(d.mean_abs_diff, 54.0 / 400.0, 1e-9);
  // The visual marks the over-tolerance pixel red.
  EXPECT_EQ(d.visual.rgba[4 * 17], 255);
  EXPECT_EQ(d.visual.rgba[4 * 17 + 1], 0);
}

TEST(CompareImages, ReportsSizeMismatch) {
  EXPECT_FALSE(CompareImages(Gradient(4, 4), Gradient(4, 5), 255).same_size);
  Image broken = Gradient(4, 4);
  broken.rgba.pop_back();
  EXPECT_FALSE(CompareImages(broken, broken, 255).same_size);
}

}  // namespace
}  // namespace edmc::render
