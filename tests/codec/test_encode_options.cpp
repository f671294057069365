// The encoder's option table (api/encode_options.h) against the public EncodeOptions list
// (EDMC_ENCODE_OPTIONS in include/edmc/encode.h): the same options, in the same order, with
// matching kinds, so the CLI, the C++ API and Python (which read one or the other) cannot drift.
// tests/python/test_options.py checks `edmc encode --help` and edmc.encode against the table.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "api/encode_options.h"
#include "edmc/encode.h"

namespace edmc {
namespace {

using Kind = EncoderOption::Kind;

template <typename T>
struct KindOf;
template <>
struct KindOf<std::optional<int>> {
  static constexpr Kind value = Kind::kInt;
};
template <>
struct KindOf<std::optional<double>> {
  static constexpr Kind value = Kind::kNumber;
};
template <>
struct KindOf<std::optional<std::string>> {
  static constexpr Kind value = Kind::kText;
};
template <>
struct KindOf<bool> {
  static constexpr Kind value = Kind::kSwitch;
};

struct Field {
  std::string name;
  Kind kind;
};

std::vector<Field> PublicFields() {
  std::vector<Field> out;
#define EDMC_LIST_FIELD(type, name) out.push_back({#name, KindOf<type>::value});
  EDMC_ENCODE_OPTIONS(EDMC_LIST_FIELD)
#undef EDMC_LIST_FIELD
  return out;
}

TEST(EncodeOptions, PublicListAndTableAgree) {
  const std::vector<Field> fields = PublicFields();
  const std::vector<EncoderOption>& rows = EncoderOptions();
  for (const EncoderOption& o : rows) {
    bool listed = false;
    for (const Field& f : fields) listed = listed || f.name == o.name;
    EXPECT_TRUE(listed) << "option '" << o.name << "' has a table row but no X(type, " << o.name
                        << ") line in EDMC_ENCODE_OPTIONS (include/edmc/encode.h)";
  }
  for (const Field& f : fields)
    EXPECT_NE(FindEncoderOption(f.name), nullptr)
        << "EncodeOptions::" << f.name << " has no row in api/encode_options.cpp";
  ASSERT_EQ(fields.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(fields[i].name, rows[i].name) << "row " << i;
    EXPECT_EQ(int(fields[i].kind), int(rows[i].kind)) << rows[i].name;
    EXPECT_EQ(FindEncoderOption(rows[i].name), &rows[i]);
  }
  EXPECT_EQ(FindEncoderOption("no_such_option"), nullptr);
}

TEST(EncodeOptions, RowsAreComplete) {
  for (const EncoderOption& o : EncoderOptions()) {
    SCOPED_TRACE(o.name);
    EXPECT_NE(o.apply, nullptr);
    EXPECT_NE(std::string(o.help), "");
    EXPECT_EQ(std::string(o.metavar).empty(), o.kind == Kind::kSwitch);  // a switch takes no value
    EXPECT_EQ(o.flag().substr(0, 2), "--");
    EXPECT_EQ(o.flag().find('_'), std::string::npos);
  }
}

// Each default, applied as its text, is accepted and leaves the fields it sets at the
// defaults of a fresh EncoderSettings (spot checks of the fields each kind reaches).
TEST(EncodeOptions, DefaultsApplyAsTheSettingsDefaults) {
  EncodeJob job;
  for (const EncoderOption& o : EncoderOptions()) {
    if (o.kind == Kind::kSwitch || std::string(o.fallback).empty()) continue;
    EXPECT_TRUE(o.apply(o.fallback, &job).ok()) << o.name << " = " << o.fallback;
  }
  const EncoderSettings d;
  const EncoderSettings& s = job.settings;
  EXPECT_EQ(s.gof_size, d.gof_size);
  EXPECT_EQ(s.nodes, d.nodes);
  EXPECT_EQ(s.iframe.qp, d.iframe.qp);
  EXPECT_EQ(s.iframe.level, d.iframe.level);
  EXPECT_EQ(s.node_layout, d.node_layout);
  EXPECT_EQ(s.admm.schedule, d.admm.schedule);
  EXPECT_EQ(s.key_frame, d.key_frame);
  EXPECT_EQ(s.residual, d.residual);
  EXPECT_EQ(s.patches, d.patches);
  EXPECT_EQ(s.patches_always, d.patches_always);
  EXPECT_EQ(s.refine_levels, d.refine_levels);
  EXPECT_EQ(s.refine_always, d.refine_always);
  EXPECT_EQ(s.rt_coding, d.rt_coding);
  EXPECT_EQ(s.segment_frames, d.segment_frames);
  EXPECT_FLOAT_EQ(s.reuse_tolerance, d.reuse_tolerance);
  EXPECT_FLOAT_EQ(s.max_drift_over_diag, d.max_drift_over_diag);
  EXPECT_FLOAT_EQ(s.patch_threshold_over_diag, d.patch_threshold_over_diag);
  EXPECT_FLOAT_EQ(s.delete_threshold_over_diag, d.delete_threshold_over_diag);
  EXPECT_EQ(job.range.first, 0);
  EXPECT_EQ(job.range.end, -1);
}

TEST(EncodeOptions, BadValuesNameTheFlag) {
  EncodeJob job;
  const Status layout = FindEncoderOption("node_layout")->apply("grid", &job);
  EXPECT_EQ(layout.code(), ErrorCode::kUsage);
  EXPECT_EQ(layout.message(), "--node-layout must be uniform, simplify or admm (got 'grid')");
  EXPECT_EQ(FindEncoderOption("key_frame")->apply("first", &job).message(),
            "--key-frame must be middle or farthest (got 'first')");
  EXPECT_EQ(FindEncoderOption("gof")->apply("ten", &job).message(), "--gof expects an integer, got 'ten'");
  EXPECT_EQ(FindEncoderOption("patch_threshold")->apply("1e999", &job).message(),
            "--patch-threshold expects a number, got '1e999'");
  EXPECT_EQ(FindEncoderOption("delete_threshold")->apply("0", &job).message(),
            "--delete-threshold must be auto or a positive fraction of the bbox diagonal");
  EXPECT_EQ(FindEncoderOption("refine")->apply("7", &job).code(), ErrorCode::kUsage);
  EXPECT_EQ(FindEncoderOption("frames")->apply("5:2", &job).code(), ErrorCode::kUsage);
  EXPECT_EQ(job.settings.gof_size, EncoderSettings{}.gof_size);  // a refused value changes nothing
}

TEST(EncodeOptions, ValuesReachTheirFields) {
  EncodeJob job;
  ASSERT_TRUE(FindEncoderOption("patches")->apply("always", &job).ok());
  ASSERT_TRUE(FindEncoderOption("refine")->apply("3", &job).ok());
  ASSERT_TRUE(FindEncoderOption("residual")->apply("0.0005", &job).ok());
  ASSERT_TRUE(FindEncoderOption("frames")->apply("4:20:2", &job).ok());
  ASSERT_TRUE(FindEncoderOption("no_mode_decision")->apply("", &job).ok());
  ASSERT_TRUE(FindEncoderOption("bbox_from")->apply("seq/", &job).ok());
  ASSERT_TRUE(FindEncoderOption("patch_threshold")->apply("0.003", &job).ok());
  EXPECT_FLOAT_EQ(job.settings.PatchThreshold(), 0.003f);
  ASSERT_TRUE(FindEncoderOption("patch_threshold")->apply("auto", &job).ok());
  EXPECT_FLOAT_EQ(job.settings.PatchThreshold(), EncoderSettings::kPatchThresholdAtQp11);  // qp 11
  EXPECT_TRUE(job.settings.patches && job.settings.patches_always);
  EXPECT_EQ(job.settings.refine_levels, 3);
  EXPECT_EQ(job.settings.residual, EncoderSettings::Residual::kStep);
  EXPECT_FLOAT_EQ(job.settings.residual_step_over_diag, 0.0005f);
  EXPECT_EQ(job.range.first, 4);
  EXPECT_EQ(job.range.end, 20);
  EXPECT_EQ(job.range.step, 2);
  EXPECT_EQ(job.settings.first_frame, 4u);
  EXPECT_FALSE(job.settings.mode_decision);
  EXPECT_EQ(job.bbox_from, "seq/");
}

}  // namespace
}  // namespace edmc
