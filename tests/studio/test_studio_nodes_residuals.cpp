// The studio's parts of the optimised key nodes (issue 8) and residuals (issue 9), without GL:
// run names and CSV columns of the new settings, the RD sweep's residual curve, the bit split,
// the before/after-residual selection, node costs (colours, rank, CSV), key frames, the ADMM
// progress text, the new flags; and with the real encoder, a stream's key frames and layout.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "app/common/bits_split.h"
#include "app/studio/controller.h"
#include "app/studio/frame_queries.h"
#include "app/studio/jobs.h"
#include "app/studio/model_queries.h"
#include "app/studio/options.h"
#include "app/studio/runs.h"
#include "app/studio/ui/progress_text.h"
#include "codec/core/file_util.h"
#include "tests/studio/studio_env.h"

namespace edmc::studio {
namespace {

using Layout = EncoderSettings::NodeLayout;
using Residual = EncoderSettings::Residual;

std::vector<std::string> CsvLines(const std::string& csv) {
  std::vector<std::string> lines;
  for (size_t at = 0, nl; (nl = csv.find('\n', at)) != std::string::npos; at = nl + 1) lines.push_back(csv.substr(at, nl - at));
  return lines;
}

// The value of column `name` in row `row` of a CSV without quoted commas in those columns.
std::string Column(const std::string& csv, int row, const std::string& name) {
  const std::vector<std::string> lines = CsvLines(csv);
  auto split = [](std::string line) {
    std::vector<std::string> cells;
    bool quoted = false;
    std::string cell;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) cells.push_back(cell), cell.clear();
      else cell += c;
    }
    cells.push_back(cell);
    return cells;
  };
  const std::vector<std::string> head = split(lines[0]), cells = split(lines[size_t(row)]);
  for (size_t i = 0; i < head.size(); ++i)
    if (head[i] == name) return i < cells.size() ? cells[i] : "?";
  return "no column " + name;
}

TEST(NodesResiduals, RunNamesSayTheLayoutResidualAndTarget) {
  EncoderSettings s;
  s.iframe.qp = 10;
  EXPECT_EQ(DescribeSettings(s), "GoF 10, 150 nodes, qp 10");  // defaults left out
  s.node_layout = Layout::kAdmm;
  EXPECT_EQ(DescribeSettings(s), "GoF 10, 150 ADMM nodes, qp 10");
  s.lambda = 0.02;
  s.nodes = 50;
  EXPECT_EQ(DescribeSettings(s), "GoF 10, ADMM lambda 0.02 (>= 50 nodes), qp 10");
  s = EncoderSettings{};
  s.node_layout = Layout::kSimplify;
  s.residual = Residual::kOff;
  EXPECT_EQ(DescribeSettings(s), "GoF 10, 150 simplify nodes, qp 11, no residual");
  s.residual = Residual::kStep;
  s.residual_step_over_diag = 0.0005f;
  s.max_error_over_diag = 0.0005f;
  EXPECT_EQ(DescribeSettings(s), "GoF 10, 150 simplify nodes, qp 11, residual 5e-4, max error 5e-4");
}

std::shared_ptr<const CodingResult> ResultWith(const EncoderSettings& s, double rmse) {
  auto r = std::make_shared<CodingResult>();
  r->frames.resize(3);
  r->settings = s;
  r->stream_bytes = 1000;
  r->source_vertices = 1000;
  r->evaluated = true;
  r->summary.rmse_seq = rmse;
  return r;
}

TEST(NodesResiduals, CsvHasTheNewSettingsColumns) {
  RunList list;
  EncoderSettings admm;
  admm.node_layout = Layout::kAdmm;
  admm.lambda = 0.5;
  admm.key_frame = EncoderSettings::KeyFrame::kFarthest;
  EncoderSettings step;
  step.residual = Residual::kStep;
  step.residual_step_over_diag = 0.001f;
  step.max_error_over_diag = 0.0005f;
  AddRun(list, ResultWith(admm, 0.01), RunOrigin::kEncode);
  AddRun(list, ResultWith(step, 0.01), RunOrigin::kEncode);
  const std::string csv = RunsCsv(list);
  ASSERT_EQ(CsvLines(csv).size(), 3u);
  EXPECT_EQ(Column(csv, 1, "layout"), "admm");
  EXPECT_EQ(Column(csv, 1, "lambda"), "0.5");
  EXPECT_EQ(Column(csv, 1, "key_frame"), "farthest");
  EXPECT_EQ(Column(csv, 1, "residual"), "auto");
  EXPECT_EQ(Column(csv, 1, "residual_step"), "");  // only for a fixed step
  EXPECT_EQ(Column(csv, 1, "max_error"), "");
  EXPECT_EQ(Column(csv, 2, "layout"), "uniform");
  EXPECT_EQ(Column(csv, 2, "residual"), "step");
  EXPECT_EQ(Column(csv, 2, "residual_step"), "0.001");
  EXPECT_EQ(Column(csv, 2, "max_error"), "0.0005");
  EXPECT_EQ(Column(csv, 2, "bpvf"), "8");  // the figures still follow
}

TEST(NodesResiduals, SweepAddsACurveOverFiveResidualSteps) {
  EncoderSettings base;
  base.nodes = 150;
  base.iframe.qp = 10;
  base.residual = Residual::kStep;  // the node points use auto: the steps have their own curve
  base.residual_step_over_diag = 0.0007f;
  const std::vector<RdPoint> plan = PlanRdSweep(base, 20000);
  std::vector<float> steps;
  int nodes = 0, intra = 0;
  for (const RdPoint& p : plan) {
    if (p.kind == RdPoint::kResidual) {
      steps.push_back(p.residual_step);
      EXPECT_EQ(p.nodes, 150);
      const EncoderSettings s = RdPointSettings(base, p);
      EXPECT_EQ(s.residual, Residual::kStep);
      EXPECT_FLOAT_EQ(s.residual_step_over_diag, p.residual_step);
      EXPECT_TRUE(ValidateSettings(s).ok());
    } else if (p.kind == RdPoint::kDeformation) {
      ++nodes;
      EXPECT_EQ(RdPointSettings(base, p).residual, Residual::kAuto);
    } else {
      ++intra;
    }
  }
  EXPECT_EQ(steps.size(), 5u);
  EXPECT_TRUE(std::is_sorted(steps.rbegin(), steps.rend())) << "coarse to fine";
  EXPECT_EQ(nodes, 5);
  EXPECT_EQ(intra, 3);
  base.intra_only = true;
  for (const RdPoint& p : PlanRdSweep(base, 20000)) EXPECT_NE(p.kind, RdPoint::kResidual);

  // On the plot: the step runs form one curve labelled by step, the node runs another.
  RunList list;
  base.intra_only = false;
  std::vector<int> ids;
  for (const RdPoint& p : plan)
    if (p.kind != RdPoint::kIntra) ids.push_back(AddRun(list, ResultWith(RdPointSettings(base, p), 0.01), RunOrigin::kSweep));
  std::set<std::string> node_keys, step_keys;
  for (int id : ids) {
    const studio::Run& r = *list.Find(id);
    (ResidualStepRun(r) ? step_keys : node_keys).insert(RunSeriesKey(r));
  }
  EXPECT_EQ(node_keys.size(), 1u);
  EXPECT_EQ(step_keys.size(), 1u);
  EXPECT_NE(*node_keys.begin(), *step_keys.begin());
  EXPECT_EQ(RunPointLabel(*list.Find(ids.back())), "2.5e-4");
  EXPECT_EQ(RunPointLabel(*list.Find(ids.front())), "25");
}

TEST(NodesResiduals, BitsSplitAsEdmcInfoSplitsThem) {
  FrameInfo p;
  p.type = format::FrameType::kPredicted;
  p.bits = 9000;
  p.residual_bits = 6000;
  EXPECT_EQ(SplitBits(p).motion, 3000u);
  EXPECT_EQ(SplitBits(p).residual, 6000u);
  FrameInfo i;
  i.bits = 40000;
  EXPECT_EQ(SplitBits(i).motion, 40000u);
  EXPECT_EQ(SplitBits(i).residual, 0u);
  FrameInfo broken = p;
  broken.residual_bits = 10000;  // never more residual than the frame
  EXPECT_EQ(SplitBits(broken).motion + SplitBits(broken).residual, broken.bits);
}

// Frame 0 an I-frame, frame 1 a P-frame with residuals: its prediction sits 0.1 above M'_t.
std::shared_ptr<CodingResult> TwoFrames() {
  auto r = std::make_shared<CodingResult>();
  Mesh m = test::MakeIcosphere(1, 1.0f);
  auto model = std::make_shared<GofModel>(BuildGofModel(m, {0, 3, 5}, 2, false));
  for (int t = 0; t < 2; ++t) {
    EncodedFrame f;
    f.mesh = m;
    f.model = model;
    f.info.type = t == 0 ? format::FrameType::kIntra : format::FrameType::kPredicted;
    f.info.index = uint32_t(t);
    f.vertex_error.assign(m.vertex_count(), 0.01f);
    r->frames.push_back(std::move(f));
  }
  EncodedFrame& p = r->frames[1];
  p.predicted = p.mesh.positions;
  for (Vec3& v : p.predicted) v.y() += 0.1f;
  r->frames[0].key_frame = 1;
  r->frames[0].node_cost = {0.5, 0.001, 0.02};
  r->predicted_error = {{}, std::vector<float>(m.vertex_count(), 0.1f)};
  r->settings.node_layout = Layout::kAdmm;
  PrepareDerivedData(r.get());
  return r;
}

TEST(NodesResiduals, BeforeAndAfterTheResidualAreSelectedPerView) {
  Model m;
  m.SetResult(TwoFrames());
  SeekFrame(m.playback, 1, m.frame_count());
  const EncodedFrame& f = *m.coded_frame();
  EXPECT_EQ(ShownPositions(m), &f.mesh.positions);
  EXPECT_EQ(ShownErrors(m), &f.vertex_error);
  ToggleBeforeResidual(m.view);  // X: both
  EXPECT_TRUE(m.view.decoded_before_residual && m.view.error_before_residual);
  EXPECT_EQ(ShownPositions(m), &f.predicted);
  ASSERT_NE(ShownErrors(m), nullptr);
  EXPECT_FLOAT_EQ(ShownErrors(m)->front(), 0.1f);
  // The key nodes sit on the mesh as drawn: 0.1 higher before the residual.
  const std::vector<float> before = NodeCentres(m);
  m.view.decoded_before_residual = false;  // each view on its own
  EXPECT_EQ(ShownPositions(m), &f.mesh.positions);
  EXPECT_FLOAT_EQ(ShownErrors(m)->front(), 0.1f);
  EXPECT_NEAR(before[1] - NodeCentres(m)[1], 0.1f, 1e-6f);
  m.view.signed_error = true;  // the signed error exists after the residuals only
  EXPECT_FALSE(ShowsBeforeResidual(m, 0, true));
  m.view.signed_error = false;
  ToggleBeforeResidual(m.view);  // one of them on: X turns both off
  EXPECT_FALSE(m.view.decoded_before_residual || m.view.error_before_residual);
  // The I-frame has no prediction: it is shown as it is, whatever is asked.
  ToggleBeforeResidual(m.view);
  SeekFrame(m.playback, 0, m.frame_count());
  EXPECT_FALSE(ShowsBeforeResidual(m, 0, false));
  EXPECT_EQ(ShownPositions(m), &m.coded_frame()->mesh.positions);
  // One heatmap scale for both: the sequence range covers the errors before the residual too.
  EXPECT_FLOAT_EQ(m.result->sequence_error_scale, 0.1f);
}

TEST(NodesResiduals, NodeCostsColoursRankKeyFramesAndCsv) {
  Model m;
  m.SetResult(TwoFrames());
  SeekFrame(m.playback, 1, m.frame_count());  // a P-frame: the costs come from its GoF's I-frame
  const std::vector<double> costs = NodeCosts(m);
  ASSERT_EQ(costs.size(), 3u);
  const CostScale s = CostScaleOf(costs);
  EXPECT_DOUBLE_EQ(s.lo, 0.001);
  EXPECT_DOUBLE_EQ(s.hi, 0.5);
  EXPECT_FLOAT_EQ(CostPosition(0.001, s), 0.0f);
  EXPECT_FLOAT_EQ(CostPosition(0.5, s), 1.0f);
  // Log scale: 0.02 is 20x the cheapest of a 500x span.
  EXPECT_NEAR(CostPosition(0.02, s), std::log(20.0) / std::log(500.0), 1e-6);
  const std::vector<float> rgb = NodeCostColors(costs, kNodeCostColormap);
  ASSERT_EQ(rgb.size(), 9u);
  const render::Rgb dear = render::ColormapRgb(kNodeCostColormap, 1), cheap = render::ColormapRgb(kNodeCostColormap, 0);
  EXPECT_FLOAT_EQ(rgb[0], dear.r);
  EXPECT_FLOAT_EQ(rgb[3], cheap.r);
  const NodeInfo n = DescribeNode(m, 2);
  EXPECT_DOUBLE_EQ(n.cost, 0.02);
  EXPECT_EQ(n.cost_rank, 2);
  EXPECT_EQ(DescribeNode(m, 1).cost_rank, 1);
  EXPECT_TRUE(IsKeyFrame(*m.result, 1));
  EXPECT_FALSE(IsKeyFrame(*m.result, 0));
  EXPECT_EQ(KeyFrameOfGof(*m.result, 0), 1);
  const std::string csv = NodesCsv(m);
  ASSERT_EQ(CsvLines(csv).size(), 4u);
  EXPECT_EQ(CsvLines(csv)[0], "node,vertex,x,y,z,region_vertices,cost");
  EXPECT_EQ(Column(csv, 1, "cost"), "0.5");
  EXPECT_EQ(Column(csv, 2, "vertex"), "3");
  // Costs that do not match the nodes (another model) are not shown.
  auto other = std::make_shared<CodingResult>(*m.result);
  other->frames[0].node_cost.pop_back();
  m.SetResult(other);
  EXPECT_TRUE(NodeCosts(m).empty());
  EXPECT_EQ(DescribeNode(m, 0).cost, -1);
  EXPECT_TRUE(NodeCostColors({}, kNodeCostColormap).empty());
  EXPECT_TRUE(NodeCostColors({0, 0}, kNodeCostColormap).empty()) << "no positive cost: no colours";
}

TEST(NodesResiduals, ProgressTextOfTheAdmmStage) {
  Progress p;
  p.Set(Stage::kKeyNodes, 10, 30);
  p.SetDetail(-1, 600, 0);
  EXPECT_EQ(ProgressText(p), "ADMM nodes, GoF at frame 10: first fit of 600 nodes");
  p.SetDetail(2, 420, 0.00123);
  EXPECT_EQ(ProgressText(p), "ADMM nodes, GoF at frame 10: iteration 3, 420 nodes left, RMS 0.00123");
}

TEST(NodesResiduals, FlagsOfTheNewSettingsAndTheNodesCsv) {
  std::vector<std::string> args = {"seq", "--headless", "--encode", "--node-layout", "admm", "--nodes", "70",
                                   "--lambda", "0.1", "--residual", "0.0005", "--max-error", "0.001",
                                   "--nodes-csv", "n.csv", "--screenshot", "x.png"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  Expected<StudioOptions> o = ParseStudioOptions(int(argv.size()), argv.data());
  ASSERT_TRUE(o.ok()) << o.status().message();
  EXPECT_EQ(o->settings.node_layout, Layout::kAdmm);
  EXPECT_EQ(o->settings.nodes, 70);
  EXPECT_DOUBLE_EQ(o->settings.lambda, 0.1f);
  EXPECT_EQ(o->settings.residual, Residual::kStep);
  EXPECT_FLOAT_EQ(o->settings.residual_step_over_diag, 0.0005f);
  EXPECT_FLOAT_EQ(o->settings.max_error_over_diag, 0.001f);
  EXPECT_EQ(o->nodes_csv, "n.csv");
}

// The real encoder with the ADMM layout on a generated figure: the key frame and the node costs
// reach the studio's result, a residual frame has its prediction and its error before the
// residual; the stream decoded again says the same key frame and layout.
TEST(NodesResiduals, AdmmEncodeAndItsStreamCarryKeyFramesAndCosts) {
  const LoadedSequence seq = MakeLoadedSequence(test::MakeFigureSequence(4, /*changing_topology=*/true), "gen", "figure");
  EncoderSettings s;
  s.gof_size = 4;
  s.nodes = 12;
  s.node_layout = Layout::kAdmm;
  s.mode_decision = false;  // keep the P-frames of a figure that predicts poorly
  s.max_drift_over_diag = 0;
  s.patches = false;        // the prediction before residuals has the frame's vertices
  s.refine_levels = 0;
  Progress progress;
  Expected<CodingResult> r = EncodeJob(seq, s, StudioMetricOptions(), progress);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_EQ(r->frames[0].info.type, format::FrameType::kIntra);
  EXPECT_EQ(KeyFrameOfGof(*r, 3), 2) << "the middle of the GoF";
  ASSERT_TRUE(r->frames[1].model);
  EXPECT_EQ(r->frames[0].node_cost.size(), r->frames[1].model->node_vertices.size());
  bool any_prediction = false;
  for (size_t t = 1; t < r->frames.size(); ++t)
    if (HasPrediction(r->frames[t])) {
      any_prediction = true;
      EXPECT_EQ(r->predicted_error[t].size(), r->frames[t].mesh.vertex_count());
    }
  EXPECT_TRUE(any_prediction) << "auto residuals on P-frames";

  const std::string path = test::TempDir("studio_admm_stream") + "/admm.edm";
  Progress again;
  s.keep_frames = false;
  Expected<EncodeResult> bytes = EncodeSequence(seq.frames, s, &again);
  ASSERT_TRUE(bytes.ok());
  ASSERT_TRUE(WriteFileAtomic(path, bytes->stream, true).ok());
  Expected<CodingResult> d = DecodeJob(path, &seq, true, StudioMetricOptions(), again, nullptr);
  ASSERT_TRUE(d.ok()) << d.status().message();
  EXPECT_EQ(KeyFrameOfGof(*d, 1), 2);
  EXPECT_EQ(d->settings.node_layout, Layout::kAdmm);
  EXPECT_EQ(d->settings.residual, Residual::kAuto);
  EXPECT_EQ(d->predicted_error.size(), d->frames.size());
}

}  // namespace
}  // namespace edmc::studio
