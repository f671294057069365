// The studio's view of reconstructions that change inside a GoF (issue 16: refinement, deleted
// faces, topology patches): the face-origin colours and the deleted faces in the decoded view,
// the timeline's edit ticks, the bits plot's three-part split, the encoder panel's settings
// reaching the encoder, and the new command-line flags. Edited frames come from the bundled
// CesiumMan, decoded from the format-1.2 fixture (every edit kind in it) or encoded with the
// edits forced (--patches always --refine always), so the tests do not hang on what the RD
// decision picks on a given day.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/common/bits_split.h"
#include "app/studio/controller.h"
#include "app/studio/frame_queries.h"
#include "app/studio/jobs.h"
#include "app/studio/options.h"
#include "app/studio/runs.h"
#include "app/studio/ui/keys.h"
#include "app/studio/ui/theme.h"
#include "render/palette.h"
#include "tests/studio/studio_env.h"

namespace edmc::studio {
namespace {

const std::string kFixture = std::string(EDMC_FIXTURES_DIR) + "/streams/v1.2_cesiumman_edits.edm";

// CesiumMan's first 6 frames (the fixture's source) and the fixture decoded against them.
struct Edited {
  std::shared_ptr<const LoadedSequence> sequence;
  std::shared_ptr<const CodingResult> result;
};
Edited DecodeFixture() {
  Progress progress;
  Expected<LoadedSequence> seq = LoadSequenceJob(test::Asset("cesiumman"), *ParseFrameRange("0:6"), progress);
  EXPECT_TRUE(seq.ok()) << seq.status().message();
  if (!seq.ok()) return {};
  auto shared = std::make_shared<const LoadedSequence>(std::move(*seq));
  Expected<CodingResult> r = DecodeJob(kFixture, shared.get(), true, StudioMetricOptions(), progress, nullptr);
  EXPECT_TRUE(r.ok()) << r.status().message();
  if (!r.ok()) return {};
  return {shared, std::make_shared<const CodingResult>(std::move(*r))};
}

// The first frame of r with faces of `origin` (kPatch, kRefined), or with deleted faces; -1.
int FrameWith(const CodingResult& r, FaceOrigin origin) {
  for (int t = 0; t < r.frame_count(); ++t) {
    const FaceOriginCounts n = CountFaceOrigins(r.frames[size_t(t)]);
    if ((origin == FaceOrigin::kPatch ? n.patch : n.refined) > 0) return t;
  }
  return -1;
}
int FrameWithDeletions(const CodingResult& r) {
  for (int t = 0; t < r.frame_count(); ++t)
    if (!r.frames[size_t(t)].deleted_faces.empty()) return t;
  return -1;
}

bool Near(const float* rgb, glm::vec3 c) {
  return std::abs(rgb[0] - c.r) < 1e-6f && std::abs(rgb[1] - c.g) < 1e-6f && std::abs(rgb[2] - c.b) < 1e-6f;
}

TEST(StudioEdits, OriginMeshGivesEveryCornerItsFaceColourAndTheWholeMeshNormals) {
  EncodedFrame f;
  f.mesh.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0), Vec3(2, 1, 0)};
  f.mesh.faces = {{0, 1, 2}, {1, 3, 2}, {1, 4, 3}};
  EXPECT_EQ(MakeOriginMesh(f, f.mesh.positions).triangles(), 0u) << "no tags: the plain mesh is drawn";
  EXPECT_EQ(CountFaceOrigins(f).reference, 3u);
  f.face_origin = {uint8_t(FaceOrigin::kReference), uint8_t(FaceOrigin::kRefined), uint8_t(FaceOrigin::kPatch)};
  f.deleted_faces = {{0, 2, 3}};
  const OriginMesh o = MakeOriginMesh(f, f.mesh.positions);
  ASSERT_EQ(o.triangles(), 3u);
  ASSERT_EQ(o.tints.size(), 27u);
  const glm::vec3 want[] = {render::palette::kMaterial, render::palette::kRefined, render::palette::kPatch};
  for (size_t corner = 0; corner < 9; ++corner) {
    EXPECT_TRUE(Near(&o.tints[3 * corner], want[corner / 3])) << "corner " << corner;
    const Vec3& p = f.mesh.positions[f.mesh.faces[corner / 3][corner % 3]];
    EXPECT_EQ(o.positions[3 * corner], p.x());
    EXPECT_EQ(o.positions[3 * corner + 1], p.y());
    EXPECT_EQ(o.indices[corner], corner);
  }
  // Vertex 1 is in all three faces: its three corners share one normal (no seam).
  for (int k = 0; k < 3; ++k) EXPECT_EQ(o.normals[3 * 1 + size_t(k)], o.normals[3 * 3 + size_t(k)]);
  const FaceOriginCounts n = CountFaceOrigins(f);
  EXPECT_EQ(n.reference + n.refined + n.patch + n.deleted, 4u);
  EXPECT_EQ(n.patch, 1u);
  EXPECT_EQ(n.deleted, 1u);
}

TEST(StudioEdits, DecodedFixturePatchFacesGetThePatchColourAndEditsAreRead) {
  const Edited e = DecodeFixture();
  ASSERT_TRUE(e.result);
  const CodingResult& r = *e.result;
  const int t = FrameWith(r, FaceOrigin::kPatch);
  ASSERT_GE(t, 1) << "the fixture has patches";
  const EncodedFrame& f = r.frames[size_t(t)];
  const OriginMesh o = MakeOriginMesh(f, f.mesh.positions);
  ASSERT_EQ(o.triangles(), f.mesh.face_count());
  size_t patch_corners = 0;
  for (size_t i = 0; i < f.mesh.face_count(); ++i) {
    const glm::vec3 want = FaceOriginColor(FaceOrigin(f.face_origin[i]));
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(Near(&o.tints[9 * i + 3 * size_t(k)], want)) << "face " << i;
    patch_corners += 3 * (f.face_origin[i] == uint8_t(FaceOrigin::kPatch));
  }
  EXPECT_EQ(patch_corners, 3 * CountFaceOrigins(f).patch);
  EXPECT_GT(FrameWith(r, FaceOrigin::kRefined), 0);
  EXPECT_GT(FrameWithDeletions(r), 0);
  // What the frames' own chunks did, from their bits: as `edmc info` lists the fixture.
  EXPECT_FALSE(EditsOf(r.frames[0].info).any()) << "an I-frame edits nothing";
  EXPECT_TRUE(EditsOf(r.frames[1].info).refined);
  EXPECT_TRUE(EditsOf(r.frames[1].info).deleted);
  EXPECT_FALSE(EditsOf(r.frames[1].info).patched);
  for (int u = 2; u < 6; ++u) EXPECT_TRUE(EditsOf(r.frames[size_t(u)].info).patched) << u;
  EXPECT_FALSE(EditsOf(r.frames[5].info).refined);
  EXPECT_TRUE(HasEdits(r));
}

TEST(StudioEdits, BitsBarStacksMotionDisplacementAndPatchToTheFrameBits) {
  const Edited e = DecodeFixture();
  ASSERT_TRUE(e.result);
  bool any_patch = false;
  for (const EncodedFrame& f : e.result->frames) {
    const FrameInfo& i = f.info;
    const BitsBar bar = BitsBarOf(i);
    EXPECT_NEAR(bar.patch_top * 1000, double(i.bits), 1e-6) << "frame " << i.index;
    EXPECT_NEAR(bar.motion_top * 1000, double(i.type == format::FrameType::kIntra ? i.bits : i.motion_bits()), 1e-6);
    EXPECT_NEAR((bar.displacement_top - bar.motion_top) * 1000, double(i.residual_bits + i.refinement_bits), 1e-6);
    EXPECT_NEAR((bar.patch_top - bar.displacement_top) * 1000, double(i.patch_bits + i.deletion_bits), 1e-6);
    const BitsSplit s = SplitBits(i);
    EXPECT_EQ(s.motion + s.residual + s.patch, i.bits);
    any_patch |= s.patch > 0;
  }
  EXPECT_TRUE(any_patch);
}

// Pixels of one hue in a view: blue-dominant (the patch colour), red-dominant (deleted faces).
int CountPixels(const render::Image& img, bool blue) {
  int n = 0;
  for (size_t i = 0; i + 3 < img.rgba.size(); i += 4) {
    const int r = img.rgba[i], g = img.rgba[i + 1], b = img.rgba[i + 2];
    n += blue ? (b > r + 80 && b > g + 50) : (r > g + 70 && r > b + 70);
  }
  return n;
}

// ImGui vertices of colour `col` drawn inside `area` in the last frame.
int VerticesOf(ImU32 col, const Rect& area) {
  int n = 0;
  const ImDrawData* data = ImGui::GetDrawData();
  for (int l = 0; data && l < data->CmdListsCount; ++l)
    for (const ImDrawVert& v : data->CmdLists[l]->VtxBuffer)
      n += v.col == col && v.pos.x >= area.x && v.pos.x <= area.x + area.w && v.pos.y >= area.y && v.pos.y <= area.y + area.h;
  return n;
}

class StudioEditsUi : public ::testing::Test {
 protected:
  void SetUp() override {
    MakeEnv(&env_, 1280, 720);
    if (IsSkipped() || HasFatalFailure()) return;
    edited_ = DecodeFixture();
    ASSERT_TRUE(edited_.result);
    Model& m = env_.app->model();
    m.SetSequence(edited_.sequence);
    m.SetResult(edited_.result);
    m.view.show_nodes = m.view.show_worst = false;  // only the mesh's colours in the picture
    m.view.tooltips = false;
  }
  StudioEnv env_;
  Edited edited_;
};

TEST_F(StudioEditsUi, KeyUColoursPatchFacesAndDrawsTheDeletedOnesWhileTheHeatmapStays) {
  StudioApp& app = *env_.app;
  Model& m = app.model();
  const int t = FrameWith(*m.result, FaceOrigin::kPatch);
  ASSERT_GE(t, 0);
  SeekFrame(m.playback, t, m.frame_count());
  env_.Frames(4);  // the camera still: the anti-aliased views
  const render::Image plain = app.scene().ReadView(ViewId::kDecoded);
  const render::Image heat = app.scene().ReadView(ViewId::kError);
  EXPECT_EQ(CountPixels(plain, true), 0) << "clay only";
  env_.platform->PressKey('U');
  env_.Frames(2);
  ASSERT_TRUE(m.view.face_origin);
  const render::Image origin = app.scene().ReadView(ViewId::kDecoded);
  EXPECT_GT(CountPixels(origin, true), 20) << "the patch in its colour";
  const render::ImageDiff same = render::CompareImages(heat, app.scene().ReadView(ViewId::kError), 0);
  EXPECT_EQ(same.pixels_over, 0) << "the heatmap keeps its colours";
  // A frame that deleted faces shows them in red over the clay.
  const int d = FrameWithDeletions(*m.result);
  ASSERT_GE(d, 0);
  SeekFrame(m.playback, d, m.frame_count());
  env_.Frames(2);
  EXPECT_GT(CountPixels(app.scene().ReadView(ViewId::kDecoded), false), 5);
  env_.platform->PressKey('U');
  env_.Frames(2);
  EXPECT_FALSE(m.view.face_origin);
  EXPECT_EQ(CountPixels(app.scene().ReadView(ViewId::kDecoded), false), 0);
}

TEST_F(StudioEditsUi, TimelineTicksEveryEditedFrameAndTheBitsPlotStacksPatchBits) {
  StudioApp& app = *env_.app;
  Model& m = app.model();
  env_.Frames(2);
  const Rect tl = app.layout().timeline;
  // The ticks' lane is the track's bottom; the legend's coloured words sit on the row above.
  const Rect lane{tl.x, tl.y + 0.7f * tl.h, tl.w, 0.3f * tl.h};
  int refined = 0, patched = 0, deleted = 0;
  for (const EncodedFrame& f : m.result->frames) {
    const FrameEdits e = EditsOf(f.info);
    refined += e.refined, patched += e.patched, deleted += e.deleted;
  }
  ASSERT_GT(patched, 0);
  EXPECT_EQ(VerticesOf(theme::kRefined, lane), 4 * refined) << "one rectangle per refined frame";
  EXPECT_EQ(VerticesOf(theme::kPatch, lane), 4 * patched);
  EXPECT_EQ(VerticesOf(theme::kDeleted, lane), 4 * deleted);
  EXPECT_GT(VerticesOf(theme::kPatch, app.layout().plots[1]), 0) << "patch bits stacked in the bits plot";

  // A run without edits keeps the timeline as it was: no lane, no ticks.
  m.SetResult(SyntheticResult(*m.sequence, 3));
  env_.Frames(2);
  EXPECT_EQ(VerticesOf(theme::kPatch, tl), 0);
  EXPECT_EQ(VerticesOf(theme::kPatch, app.layout().plots[1]), 0);
}

// The encoder panel's settings are what the worker encodes with: forced edits make edited
// frames, edits off make none.
TEST(StudioEditsEncode, SettingsReachTheEncoder) {
  Progress progress;
  Expected<LoadedSequence> seq = LoadSequenceJob(test::Asset("cesiumman"), *ParseFrameRange("0:4"), progress);
  ASSERT_TRUE(seq.ok()) << seq.status().message();
  EncoderSettings s;
  s.gof_size = 4;
  s.nodes = 16;
  s.mode_decision = false;
  s.max_drift_over_diag = 0;
  s.patches_always = s.refine_always = true;
  s.patch_threshold_over_diag = 0.002f;
  Expected<CodingResult> forced = EncodeJob(*seq, s, StudioMetricOptions(), progress);
  ASSERT_TRUE(forced.ok()) << forced.status().message();
  EXPECT_TRUE(HasEdits(*forced));
  EXPECT_GE(FrameWith(*forced, FaceOrigin::kRefined), 1);
  EXPECT_EQ(forced->settings.patch_threshold_over_diag, 0.002f);
  s.patches = false;
  s.patches_always = s.refine_always = false;
  s.refine_levels = 0;
  Expected<CodingResult> off = EncodeJob(*seq, s, StudioMetricOptions(), progress);
  ASSERT_TRUE(off.ok()) << off.status().message();
  EXPECT_FALSE(HasEdits(*off));
  for (const EncodedFrame& f : off->frames) EXPECT_TRUE(f.face_origin.empty() && f.deleted_faces.empty());
}

Expected<StudioOptions> Parse(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return ParseStudioOptions(int(argv.size()), argv.data());
}

TEST(StudioEditsOptions, PatchRefineAndThresholdFlagsParseAsTheClisDo) {
  Expected<StudioOptions> o =
      Parse({"seq", "--patches", "always", "--refine", "3", "--patch-threshold", "0.002", "--delete-threshold", "0.004"});
  ASSERT_TRUE(o.ok()) << o.status().message();
  EXPECT_TRUE(o->settings.patches && o->settings.patches_always);
  EXPECT_EQ(o->settings.refine_levels, 3);
  EXPECT_FALSE(o->settings.refine_always);
  EXPECT_FLOAT_EQ(o->settings.patch_threshold_over_diag, 0.002f);
  EXPECT_FLOAT_EQ(o->settings.delete_threshold_over_diag, 0.004f);
  o = Parse({"seq", "--patches", "off", "--refine", "off"});
  ASSERT_TRUE(o.ok()) << o.status().message();
  EXPECT_FALSE(o->settings.patches);
  EXPECT_EQ(o->settings.refine_levels, 0);
  o = Parse({"seq", "--refine", "always"});
  ASSERT_TRUE(o.ok()) << o.status().message();
  EXPECT_TRUE(o->settings.refine_always);
  EXPECT_EQ(o->settings.refine_levels, EncoderSettings{}.refine_levels);
  EXPECT_TRUE(Parse({"seq"})->settings.patches) << "auto by default, as the CLI";
  EXPECT_FALSE(Parse({"seq"})->face_origin);
  EXPECT_TRUE(Parse({"seq", "--face-origin"})->face_origin);

  for (const std::vector<std::string>& bad : std::vector<std::vector<std::string>>{
           {"seq", "--patches", "sometimes"}, {"seq", "--refine", "9"}, {"seq", "--refine", "x"},
           {"seq", "--patch-threshold", "abc"}, {"seq", "--patches"}}) {
    const Expected<StudioOptions> e = Parse(bad);
    EXPECT_EQ(e.status().code(), ErrorCode::kUsage) << bad[1] << " " << (bad.size() > 2 ? bad[2] : "");
    EXPECT_NE(e.status().message().find(bad[1]), std::string::npos) << e.status().message();
  }
  EXPECT_NE(StudioHelpText().find("--patch-threshold"), std::string::npos);
}

TEST(StudioEditsOptions, RunNamesAndCsvSayTheEditModes) {
  EncoderSettings s;
  s.iframe.qp = 10;
  EXPECT_EQ(DescribeSettings(s), "GoF 10, 150 nodes, qp 10") << "auto edits are the default: left out";
  s.patches_always = true;
  s.refine_levels = 3;
  EXPECT_EQ(DescribeSettings(s), "GoF 10, 150 nodes, qp 10, patches always, refine auto 3");
  s.patches = s.patches_always = false;
  s.refine_levels = 0;
  EXPECT_EQ(DescribeSettings(s), "GoF 10, 150 nodes, qp 10, patches off, refine off");
  EXPECT_EQ(PatchesName(s), "off");
  s.refine_levels = EncoderSettings{}.refine_levels;
  s.refine_always = true;
  EXPECT_EQ(RefineName(s), "always") << "the default level count is left out";
  s.refine_levels = EncoderSettings{}.refine_levels + 1;
  EXPECT_EQ(RefineName(s), "always " + std::to_string(s.refine_levels));
  s.refine_levels = EncoderSettings{}.refine_levels;

  RunList list;
  auto r = std::make_shared<CodingResult>();
  r->frames.resize(2);
  r->settings = s;
  r->settings.patches = true;
  r->settings.patch_threshold_over_diag = 0.002f;
  r->settings.delete_threshold_over_diag = 0.003f;
  AddRun(list, r, RunOrigin::kEncode);
  const std::string csv = RunsCsv(list);
  const std::string head = csv.substr(0, csv.find('\n'));
  EXPECT_NE(head.find(",patches,refine,patch_threshold,delete_threshold"), std::string::npos) << head;
  const std::string row = csv.substr(csv.find('\n') + 1);
  EXPECT_NE(row.find(",auto,always,0.002,0.003\n"), std::string::npos) << row;
}

}  // namespace
}  // namespace edmc::studio
