// Shared by the GL tests of tests/render: one headless context per test executable, and the
// golden-image check.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "render/framebuffer.h"
#include "render/headless.h"
#include "render/image_diff.h"
#include "render/image_io.h"
#include "tests/support/test_data.h"

namespace edmc::test {

// A fixture whose tests run with a current headless GL context. Tests skip only when no EGL
// display exists at all; any later failure (no 3.3 core context, ...) fails them.
class GlTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!render::HeadlessContext::DisplayAvailable()) return;
    auto created = render::HeadlessContext::Create(64, 64);
    if (created) {
      context_ = std::move(*created).release();
    } else {
      creation_error_ = created.error();
    }
  }
  static void TearDownTestSuite() {
    delete context_;
    context_ = nullptr;
  }
  void SetUp() override {
    if (context_ == nullptr && creation_error_.empty())
      GTEST_SKIP() << "no EGL display can be created on this machine (EGL surfaceless / device platform)";
    ASSERT_NE(context_, nullptr) << creation_error_;
    ASSERT_TRUE(context_->MakeCurrent().ok());
  }

  static inline render::HeadlessContext* context_ = nullptr;
  static inline std::string creation_error_;
};

inline std::filesystem::path GoldenDir() {
  // tests/render/<this file> -> tests/golden
  return std::filesystem::path(__FILE__).parent_path().parent_path() / "golden";
}

// Compares `actual` with tests/golden/<name>.png. Software rasterisers may differ by a few levels
// between Mesa builds, so it allows per-channel differences up to 10, 0.25% of pixels beyond
// that, and a mean difference of 1 level. On a mismatch the actual and a diff image go to the test tmp dir, and their paths
// are printed. EDMC_UPDATE_GOLDEN=1 rewrites the golden instead.
inline void ExpectMatchesGolden(const render::Image& actual, const std::string& name) {
  const std::filesystem::path golden = GoldenDir() / (name + ".png");
  const char* update = std::getenv("EDMC_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    std::filesystem::create_directories(GoldenDir());
    render::Status st = render::WritePng(golden.string(), actual);
    ASSERT_TRUE(st.ok()) << st.error();
    std::cout << "[golden] rewrote " << golden << "\n";
    return;
  }
  const std::string out_dir = TempDir("golden_" + name);
  const std::string actual_path = out_dir + "/" + name + ".actual.png";
  const std::string diff_path = out_dir + "/" + name + ".diff.png";
  render::Result<render::Image> expected = render::ReadPng(golden.string());
  if (!expected) {
    (void)render::WritePng(actual_path, actual);
    FAIL() << "golden " << golden << " is missing or unreadable (" << expected.error() << "); actual image: "
           << actual_path << "; run with EDMC_UPDATE_GOLDEN=1 to create it";
  }
  const render::ImageDiff d = render::CompareImages(*expected, actual, 10);
  const long long allowed = static_cast<long long>(actual.width) * actual.height / 400;
  const bool ok = d.same_size && d.pixels_over <= allowed && d.mean_abs_diff <= 1.0;
  if (!ok) {
    (void)render::WritePng(actual_path, actual);
    if (d.same_size) (void)render::WritePng(diff_path, d.visual);
  }
  EXPECT_TRUE(ok) << "image differs from golden " << golden << ": same_size=" << d.same_size
                  << " max_channel_diff=" << d.max_channel_diff << " mean_abs_diff=" << d.mean_abs_diff
                  << " pixels_over_tolerance=" << d.pixels_over << " (allowed " << allowed << ")\n  actual: "
                  << actual_path << "\n  diff:   " << diff_path;
}

}  // namespace edmc::test
