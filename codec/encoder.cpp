// The sequence encoder: frame types, GoFs and segments, closed-loop P-frames, the entropy pass
// and the stream layout (method.md 2-4, 6, 7). It reads like the decoder in reverse: choose the
// frame type, code the frame, keep its reconstruction as the next prediction's reference, and
// hand finished chunks to the StreamWriter.
#include "codec/encoder.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <optional>

#include "codec/core/parallel.h"
#include "codec/core/stopwatch.h"
#include "codec/deform/admm_nodes.h"
#include "codec/deform/simplify_nodes.h"
#include "codec/deform/uniform_nodes.h"
#include "codec/entropy/rt_coding.h"
#include "codec/frame_edits.h"
#include "codec/geometry/bvh.h"
#include "codec/geometry/topology.h"
#include "codec/iframe/draco_iframe.h"
#include "codec/metrics/frame_estimate.h"
#include "codec/metrics/metro.h"
#include "codec/residual/residual.h"
#include "codec/residual/frame_residuals.h"
#include "codec/stream/container.h"
#include "codec/stream/stream_writer.h"

namespace edmc {

namespace {

using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// What the P-frames of one GoF share on the encoder side: the model both sides build, and the
// solver with its per-GoF pattern (the symbolic factorisation is done once per GoF).
struct GofCoder {
  GofCoder(std::shared_ptr<const GofModel> m, NodeSet set, DeformationSolver s)
      : model(std::move(m)), set(std::move(set)), solver(std::move(s)) {}
  std::shared_ptr<const GofModel> model;
  NodeSet set;                      // as the NODE chunk describes it (id, layout, origin)
  DeformationSolver solver;
  std::vector<NodeTransform> last;  // the previous P-frame's R, T: warm start and R/T prediction
  bool solver_stale = false;        // the reference gained vertices or lost faces since Create
  float level_length = 0;           // the decoded I-frame's mean edge (refinement levels)
  size_t first_frame = 0;           // of the GoF (its I-frame)
  std::vector<int32_t> last_residual;        // the previous P-frame's residuals (coding context)
  float target_step = 0;                     // the quality target's last residual step
  FrameEstimate iframe_error;                // of the GoF's I-frame (mode decision)
  uint64_t iframe_bytes = 0, iframe_vertices = 1;
};

// A frame coded but not yet written: the paper's Huffman tables need every P-frame of the
// segment first (method.md 6); the adaptive coder writes each GoF as soon as it ends.
struct PendingFrame {
  FrameChunk chunk;
  uint64_t motion_bytes = 0;                    // P-frames: the R/T payload's (estimated) size
  std::vector<NodeTransform> transforms;        // P-frames: the values the payload codes
  const std::vector<NodeTransform>* previous;   // the GoF's previous P-frame's, or null
  std::optional<NodeSet> node_set;              // written before this frame (first use)
  size_t frame;                                 // index into EncodeResult::frames
};

// What a P-frame's chunks will take (motion estimated in the Huffman mode, see MotionBytes).
uint64_t PFrameBytes(const PendingFrame& p) {
  return p.motion_bytes + p.chunk.residual.size() + p.chunk.refinement.size() + p.chunk.deletion.size() +
         p.chunk.patch.size();
}

class SequenceEncoder {
 public:
  SequenceEncoder(FrameSource& source, const EncoderSettings& s, Progress* progress)
      : source_(source), s_(s), progress_(progress) {}

  Expected<EncodeResult> Run(const EncodeTarget& target) {
    const auto t0 = Clock::now();
    if (source_.size() == 0) return BadInput("the sequence has no frames");
    Aabb bbox = s_.bbox;
    if (!bbox.valid()) {
      EDMC_ASSIGN_OR_RETURN(const SequenceExtent extent, MeasureExtent(source_, [&](size_t done, size_t total) {
        Report(progress_, Stage::kLoading, int(done), int(total));
        return !IsCancelled(progress_);
      }));
      EDMC_RETURN_IF_ERROR(ValidateSettingsFor(s_, extent));
      bbox = extent.bbox;
    }
    header_ = SequenceHeaderFor(s_, bbox, source_.size());
    EDMC_ASSIGN_OR_RETURN(writer_, StreamWriter::Create(/*temp_file=*/!target.path.empty()));
    for (size_t t = 0; t < source_.size(); ++t) {
      if (IsCancelled(progress_)) return Cancelled();
      EDMC_RETURN_IF_ERROR(CodeFrame(t));
      source_.Release(t + 1);
    }
    Report(progress_, Stage::kEntropy, 0, 1);
    EDMC_RETURN_IF_ERROR(Flush());
    header_.source_vertices = result_.source_vertices;
    if (target.path.empty()) {
      EDMC_ASSIGN_OR_RETURN(result_.stream, writer_->FinishToMemory(header_));
      result_.stream_bytes = result_.stream.size();
    } else {
      EDMC_ASSIGN_OR_RETURN(result_.stream_bytes, writer_->FinishToFile(header_, target.path, target.overwrite));
    }
    result_.header = header_;
    result_.seconds = SecondsSince(t0);
    Report(progress_, Stage::kDone, int(source_.size()), int(source_.size()));
    return std::move(result_);
  }

 private:
  bool SegmentStarts(size_t t) const { return s_.segment_frames > 0 && t % size_t(s_.segment_frames) == 0; }
  bool GofStarts(size_t t) const {
    return t == 0 || s_.intra_only || since_iframe_ >= size_t(s_.gof_size) || SegmentStarts(t);
  }
  bool DriftControl() const { return s_.max_drift_over_diag > 0; }
  bool Residuals() const { return s_.residual != EncoderSettings::Residual::kOff; }
  bool QualityTarget() const { return s_.max_error_over_diag > 0; }
  double TargetError() const { return double(s_.max_error_over_diag) * header_.bbox.diagonal(); }
  // The figure the quality target is checked against: METRO as `edmc eval` computes it, with a
  // fifth of its samples and 3% of margin for their noise (docs/results.md, "Quality target").
  double CheckedError(const Mesh& decoded, const TriangleBvh& source) const {
    MetricOptions o;
    o.samples_per_face = 2;
    return 1.03 * CompareFrames(source, TriangleBvh(decoded), o).rms_sym;
  }
  float ResidualStep() const {
    if (s_.residual == EncoderSettings::Residual::kStep) return s_.residual_step_over_diag * header_.bbox.diagonal();
    const Vec3 e = header_.bbox.extent();  // the I-frames' quantisation step (Draco: largest side / (2^qp - 1))
    return std::max({e.x(), e.y(), e.z()}) / float((1 << s_.iframe.qp) - 1);
  }

  // Why the P-frame just coded should be an I-frame instead ("" = keep it).
  std::string WhyIntra(const EncodedFrame& f, const PendingFrame& p) const {
    char why[200] = "";
    const double diag = header_.bbox.diagonal();
    // Both directions: missing surface shows only in source_to_decoded (method.md 8).
    if (DriftControl() && f.estimate.rms_sym() > s_.max_drift_over_diag * diag)
      std::snprintf(why, sizeof why, "prediction error %.3g%% of the diagonal (%s) passes the bound (%.3g%%)",
                    100 * f.estimate.rms_sym() / diag,
                    f.estimate.rms_source_to_decoded > f.estimate.rms_decoded_to_source ? "source to decoded"
                                                                                       : "decoded to source",
                    100 * s_.max_drift_over_diag);
    else if (QualityTarget() && !f.target_met)
      std::snprintf(why, sizeof why, "no residual step meets --max-error");
    else if (QualityTarget() && PFrameBytes(p) > gof_->iframe_bytes)
      std::snprintf(why, sizeof why, "P-frame (%llu bytes) at --max-error costs more than an I-frame (%llu)",
                    (unsigned long long)PFrameBytes(p), (unsigned long long)gof_->iframe_bytes);
    else if (!QualityTarget() && Residuals() && s_.mode_decision) {
      // Rate-distortion decision against the GoF's I-frame (settings.h, mode_decision).
      const double d_i = gof_->iframe_error.rms_sym(), d_p = f.estimate.rms_sym();
      const double r_i = 8.0 * double(gof_->iframe_bytes) / double(gof_->iframe_vertices);
      const double r_p = 8.0 * double(PFrameBytes(p)) / double(p.chunk.source_vertices);
      const double lambda = s_.rd_slope * d_i;
      if (d_p + lambda * r_p > d_i + lambda * r_i)
        std::snprintf(why, sizeof why, "P-frame: error %.3g x the I-frame's at %.2f bpvf, worse than an I-frame at %.2f bpvf",
                      d_p / std::max(d_i, 1e-30), r_p, r_i);
    }
    return why;
  }
  bool Huffman() const { return s_.rt_coding == format::RtCoding::kHuffmanFloat; }

  Status CodeFrame(size_t t) {
    current_frame_ = t;
    EDMC_ASSIGN_OR_RETURN(const Mesh* src, source_.Get(t));
    if (src->empty()) return BadInput("frame " + std::to_string(t) + " is empty");
    bool intra = GofStarts(t);
    Report(progress_, intra ? Stage::kIFrame : Stage::kPFrame, int(t), int(source_.size()));
    const auto tf = Clock::now();
    if (intra && t > 0 && (!Huffman() || SegmentStarts(t))) EDMC_RETURN_IF_ERROR(Flush());
    PendingFrame pending{};
    pending.chunk.source_vertices = uint32_t(src->vertex_count());
    Expected<EncodedFrame> coded = intra ? CodeIntra(*src, t, &pending) : CodePredicted(*src, &pending);
    if (!coded.ok()) return coded.status().WithContext("frame " + std::to_string(t));
    // Drift control, safety net and mode decision (method.md 7): a P-frame that drifted, failed,
    // or would cost more than an I-frame is sent as an I-frame, which starts a new GoF.
    const std::string why = intra ? "" : WhyIntra(*coded, pending);
    if (!why.empty()) {
      intra = true;
      if (!Huffman()) EDMC_RETURN_IF_ERROR(Flush());
      pending = PendingFrame{};
      pending.chunk.source_vertices = uint32_t(src->vertex_count());
      coded = CodeIntra(*src, t, &pending);
      if (!coded.ok()) return coded.status().WithContext("frame " + std::to_string(t));
      coded->decision = coded->decision.empty() ? why : why + "; " + coded->decision;
    }
    if (intra) {  // laying the GoF's nodes may have read later frames: a file source may have dropped t
      EDMC_ASSIGN_OR_RETURN(src, source_.Get(t));
    }
    EncodedFrame& f = *coded;
    if (!intra && gof_->set.id == 0) {  // the node set's first P-frame: now it has an id
      gof_->set.id = ++node_set_id_;
      pending.chunk.node_set = gof_->set.id;
      pending.node_set->id = gof_->set.id;
    }
    since_iframe_ = intra ? 1 : since_iframe_ + 1;
    if (intra && t > 0) ++gof_index_;
    pending.chunk.index = uint32_t(t);
    pending.chunk.type = intra ? format::FrameType::kIntra : format::FrameType::kPredicted;
    pending.frame = result_.frames.size();
    result_.source_vertices += src->vertex_count();
    f.info = {pending.chunk.type, uint32_t(t), gof_index_, pending.chunk.source_vertices, 0, 0, pending.chunk.node_set};
    f.seconds = SecondsSince(tf);
    previous_ = f;  // the next frame's reference (shares the mesh's model pointer)
    if (!s_.keep_frames) {  // memory O(GoF): nothing per vertex outlives its frame (`= T()`
      f.mesh = Mesh();      // frees; `= {}` would keep the capacity)
      f.model = nullptr;
      f.transforms = std::vector<NodeTransform>();
      f.predicted = std::vector<Vec3>();
      f.residual = std::vector<int32_t>();
      f.vertex_error = std::vector<float>();
      f.node_cost = std::vector<double>();
      f.topology = nullptr;  // an edited frame's own welds and neighbours (~20 bytes a vertex)
      f.face_origin = std::vector<uint8_t>();
      f.deleted_faces = std::vector<Face>();
    }
    if (!s_.vertex_errors) f.vertex_error.clear();
    result_.frames.push_back(std::move(f));
    pending_.push_back(std::move(pending));
    return Status::Ok();
  }

  // The I-frame: Draco, then Draco's own decoding of it is the reconstruction (it reorders
  // vertices). A GoF with P-frames to come lays its key nodes on that decoded mesh.
  Expected<EncodedFrame> CodeIntra(const Mesh& src, size_t t, PendingFrame* pending) {
    EncodedFrame f;
    std::optional<TriangleBvh> source_bvh;
    for (IFrameSettings i = s_.iframe;; ++i.qp) {  // the quality target may raise the qp
      EDMC_ASSIGN_OR_RETURN(pending->chunk.payload, EncodeIFrame(src, i));
      EDMC_ASSIGN_OR_RETURN(f.mesh, DecodeIFrame(pending->chunk.payload.data(), pending->chunk.payload.size(),
                                                 MaxIFrameVertices(src.vertex_count())));
      if (!QualityTarget() || i.qp >= EncoderSettings::kMaxTargetQp) break;
      if (!source_bvh) source_bvh.emplace(src);
      if (CheckedError(f.mesh, *source_bvh) <= TargetError()) break;
      f.decision = "I-frame at qp " + std::to_string(i.qp + 1) + " to meet --max-error";
    }
    gof_.reset();
    const bool pframes_follow = !s_.intra_only && s_.gof_size > 1 && t + 1 < source_.size() && !SegmentStarts(t + 1);
    const Mesh* source = &src;
    if (pframes_follow) {
      EDMC_ASSIGN_OR_RETURN(GofCoder gof, StartGof(f.mesh, t, &f));
      // Laying nodes reads later frames (the key frame): a file source may have dropped frame t.
      EDMC_ASSIGN_OR_RETURN(source, source_.Get(t));
      gof_ = std::move(gof);
      gof_->first_frame = t;
      f.model = gof_->model;
      gof_->iframe_bytes = pending->chunk.payload.size() + kChunkOverheadBytes;
      gof_->iframe_vertices = std::max<size_t>(source->vertex_count(), 1);
      if (Residuals() || s_.Edits()) {
        f.topology = std::make_shared<const ResidualTopology>(BuildResidualTopology(f.mesh));
        f.estimate = gof_->iframe_error = EstimateSurfaceError(TriangleBvh(f.mesh), TriangleBvh(*source));
        gof_->level_length = MeanEdgeLength(f.mesh);
      }
    }
    if (s_.vertex_errors) f.vertex_error = VertexDistances(f.mesh, TriangleBvh(*source));
    return f;
  }

  // The frames this GoF will hold at most (the GoF size, the segment, the sequence).
  size_t GofEnd(size_t t) const {
    size_t end = std::min(source_.size(), t + size_t(s_.gof_size));
    if (s_.segment_frames > 0) end = std::min(end, (t / size_t(s_.segment_frames) + 1) * size_t(s_.segment_frames));
    return end;
  }

  // The key frame of the GoF starting at t (paper Fig. 1): the one the node optimiser fits.
  Expected<size_t> KeyFrameOf(const Mesh& iframe, size_t t) {
    const size_t end = GofEnd(t);
    if (s_.key_frame == EncoderSettings::KeyFrame::kMiddle) return std::min(end - 1, t + (end - t) / 2);
    size_t best = t + 1;
    double farthest = -1;
    for (size_t k = t + 1; k < end; ++k) {  // the source farthest from the decoded I-frame
      EDMC_ASSIGN_OR_RETURN(const Mesh* m, source_.Get(k));
      const double d = EstimateFrameError(iframe, SurfaceIndex(*m)).rms_sym();
      if (d > farthest) farthest = d, best = k;
    }
    return best;
  }

  Expected<std::vector<uint32_t>> LayNodes(const Mesh& iframe, size_t t, EncodedFrame* f) {
    switch (s_.node_layout) {
      case EncoderSettings::NodeLayout::kUniform: return SampleUniformNodes(iframe, s_.nodes, s_.node_seed);
      case EncoderSettings::NodeLayout::kSimplify: return SimplificationNodes(iframe, s_.nodes);
      case EncoderSettings::NodeLayout::kAdmm: break;
    }
    EDMC_ASSIGN_OR_RETURN(const size_t key, KeyFrameOf(iframe, t));
    // The key frame, then frames nearer the I-frame: the optimiser's guard against a failed fit.
    std::vector<size_t> keys{key};
    for (size_t k = t + (key - t) / 2; k > t && k < keys.back(); k = t + (k - t) / 2) keys.push_back(k);
    std::vector<Mesh> frames(keys.size());  // copies: a file source may drop a frame on the next Get
    for (size_t i = 0; i < keys.size(); ++i) {
      EDMC_ASSIGN_OR_RETURN(const Mesh* m, source_.Get(keys[i]));
      frames[i] = *m;
    }
    std::vector<SurfaceIndex> indices;
    indices.reserve(keys.size());
    for (const Mesh& m : frames) indices.emplace_back(m);
    std::vector<const SurfaceIndex*> views;
    for (const SurfaceIndex& i : indices) views.push_back(&i);
    AdmmOptions o;
    o.target_nodes = s_.nodes;
    o.lambda = s_.lambda;
    o.seed = s_.node_seed;
    o.settings = s_.admm;
    o.binding_q = s_.binding_q;
    o.solver = s_.solver;
    o.cancel = progress_ ? &progress_->cancel : nullptr;  // the first solve is the longest step
    Report(progress_, Stage::kKeyNodes, int(t), int(source_.size()));
    EDMC_ASSIGN_OR_RETURN(AdmmResult r, OptimiseKeyNodes(iframe, views, o, [&](int it, int nodes, double cost) {
      if (progress_) progress_->SetDetail(it, nodes, cost);
      return !IsCancelled(progress_);
    }));
    f->key_frame = uint32_t(keys[r.key_used]);
    f->node_cost = std::move(r.removal_cost);
    f->admm_seconds = r.seconds;
    return r.nodes;
  }

  // The key-frame error of a node set: one solve from the I-frame (the reuse test).
  Expected<double> KeyFrameError(const Mesh& iframe, const GofModel& model, size_t key) {
    EDMC_ASSIGN_OR_RETURN(const Mesh* key_source, source_.Get(key));
    const SurfaceIndex index(*key_source);
    EDMC_ASSIGN_OR_RETURN(DeformationSolver solver, DeformationSolver::Create(iframe, model.node_vertices, model.binding,
                                                                              model.graph, s_.solver));
    EDMC_ASSIGN_OR_RETURN(SolveResult r, solver.Solve(iframe, index));
    return EstimateFrameError(PredictFrame(iframe, model, r.transforms), index).rms_sym();
  }

  // Node-set reuse: the previous GoF's nodes carried onto this I-frame, if the policy allows
  // and (admm) the carried set predicts the key frame nearly as well as the last fresh one.
  Expected<std::optional<GofModel>> TryCarry(const Mesh& iframe, size_t t) {
    const bool allowed = s_.node_reuse > 1 && reuse_run_ + 1 < s_.node_reuse && t > 0 && !SegmentStarts(t) &&
                         previous_.model && previous_.info.type == format::FrameType::kPredicted;
    if (!allowed) return std::optional<GofModel>();
    GofModel carried = BuildGofModel(iframe, CarryNodes(previous_.mesh, previous_.model->node_vertices, iframe),
                                     s_.binding_q, /*with_graph=*/true);
    if (s_.node_layout == EncoderSettings::NodeLayout::kAdmm) {
      EDMC_ASSIGN_OR_RETURN(const size_t key, KeyFrameOf(iframe, t));
      EDMC_ASSIGN_OR_RETURN(const double error, KeyFrameError(iframe, carried, key));
      if (error > double(s_.reuse_tolerance) * fresh_key_error_) return std::optional<GofModel>();
    }
    return std::optional<GofModel>(std::move(carried));
  }

  Expected<GofCoder> StartGof(const Mesh& iframe, size_t t, EncodedFrame* f) {
    // Key nodes laid on the decoded I-frame (method.md 3, 5), or carried from the previous GoF.
    NodeSet set;
    // Its id comes with its first P-frame that stays one (CodeFrame): a GoF the mode decision cuts
    // before any uses no id, so ids run without gaps and shards join to one encode's numbers.
    EDMC_ASSIGN_OR_RETURN(std::optional<GofModel> carried, TryCarry(iframe, t));
    std::shared_ptr<GofModel> model;
    if (carried) {
      model = std::make_shared<GofModel>(std::move(*carried));
      set.layout = format::NodeLayout::kCarried;
      set.carried_from = previous_.info.node_set;
      ++reuse_run_;
    } else {
      EDMC_ASSIGN_OR_RETURN(std::vector<uint32_t> nodes, LayNodes(iframe, t, f));
      model = std::make_shared<GofModel>(BuildGofModel(iframe, nodes, s_.binding_q, /*with_graph=*/true));
      set.vertices = std::move(nodes);
      set.layout = format::NodeLayout(s_.node_layout);
      set.key_frame = f->key_frame;
      reuse_run_ = 0;
      if (s_.node_reuse > 1 && s_.node_layout == EncoderSettings::NodeLayout::kAdmm) {
        EDMC_ASSIGN_OR_RETURN(fresh_key_error_, KeyFrameError(iframe, *model, f->key_frame));
      }
    }
    EDMC_ASSIGN_OR_RETURN(DeformationSolver solver, DeformationSolver::Create(iframe, model->node_vertices,
                                                                              model->binding, model->graph, s_.solver));
    return GofCoder(std::move(model), std::move(set), std::move(solver));
  }

  // The solver is built for one reference: a reconstruction that gained vertices or lost faces
  // (method.md 7) needs it built again, on the previous frame as it is now.
  Status RefreshSolver(GofCoder& gof) {
    if (!gof.solver_stale) return Status::Ok();
    const GofModel& m = *previous_.model;
    EDMC_ASSIGN_OR_RETURN(gof.solver, DeformationSolver::Create(previous_.mesh, m.node_vertices, m.binding, m.graph, s_.solver));
    gof.solver_stale = false;
    return Status::Ok();
  }

  // Closed loop: D fits GT(M'_{t-1}) to the source M_t; the reconstruction uses the values the
  // decoder will read (quantised in the quantised mode).
  Expected<EncodedFrame> CodePredicted(const Mesh& src, PendingFrame* pending) {
    GofCoder& gof = *gof_;
    const SurfaceIndex target(src);  // the solver's target, the residuals' surface, the estimate's
    const std::vector<NodeTransform> none;
    StageSeconds stages;
    Stopwatch lap;
    EDMC_RETURN_IF_ERROR(RefreshSolver(gof));
    EDMC_ASSIGN_OR_RETURN(SolveResult solved,
                          gof.solver.Solve(previous_.mesh, target, s_.warm_start ? gof.last : none,
                                           progress_ ? &progress_->cancel : nullptr));
    EncodedFrame f;
    f.model = previous_.model;  // the GoF's, with the bindings of vertices earlier frames added
    f.topology = previous_.topology;
    f.solve = solved.stats;
    stages.solve = lap.Lap();
    f.transforms = QuantizeTransforms(solved.transforms, header_.rt());
    f.mesh = PredictFrame(previous_.mesh, *f.model, f.transforms);
    stages.prediction = lap.Lap();
    pending->motion_bytes = RtPayloadBytes(f.transforms, gof.last.empty() ? nullptr : &gof.last, header_.rt());
    stages.entropy = lap.Lap();
    std::optional<TriangleBvh> source_bvh;  // exact closest points on the source, built once
    auto exact_source = [&]() -> const TriangleBvh& { return source_bvh ? *source_bvh : source_bvh.emplace(src); };
    if (Residuals() && QualityTarget()) EDMC_RETURN_IF_ERROR(CodeResidualsForTarget(target, exact_source(), gof, &f, pending));
    else if (Residuals()) CodeResiduals(target, s_.tangential ? &exact_source() : nullptr, gof, ResidualStep(), &f, pending);
    stages.residual = lap.Lap();
    if (s_.Edits()) {
      const TriangleBvh& source_tree = exact_source();
      stages.estimate = lap.Lap();
      EDMC_RETURN_IF_ERROR(CodeEdits(src, target, source_tree, gof, &f, pending, &stages));
    } else if (Residuals() || DriftControl()) {
      f.estimate = EstimateSurfaceError(TriangleBvh(f.mesh), exact_source());
      stages.estimate = lap.Lap();
    }
    if (QualityTarget() && f.edits.any()) f.target_met = CheckedError(f.mesh, exact_source()) <= TargetError();
    if (s_.vertex_errors) f.vertex_error = VertexDistances(f.mesh, exact_source());
    gof.last_residual = f.residual;
    pending->chunk.node_set = gof.set.id;
    pending->transforms = f.transforms;
    if (gof.last.empty()) pending->node_set = gof.set;
    gof.last = f.transforms;
    f.stages = stages;
    return f;
  }

  // The reconstruction's edits (method.md 7): refined, then cleaned of faces off the source and
  // patched where the source is not covered, each step kept when the frame's D + lambda R (the
  // mode decision's lambda; both error directions on surface samples) is lower with it than
  // without. Sets the frame's estimate.
  Status CodeEdits(const Mesh& src, const SurfaceIndex& target, const TriangleBvh& source_bvh, GofCoder& gof,
                   EncodedFrame* f, PendingFrame* pending, StageSeconds* stages) {
    Stopwatch lap;
    TriangleBvh frame_bvh(f->mesh);  // the tree of f->mesh, kept in step with it
    f->estimate = EstimateSurfaceError(frame_bvh, source_bvh);
    stages->estimate += lap.Lap();
    EditOptions o = EditOptionsFor(s_, header_.bbox, ResidualStep(), gof.level_length, src.vertex_count());
    // This frame's share of the refinement room: the frames left in the GoF split it.
    const size_t left = std::max<size_t>(GofEnd(gof.first_frame) - current_frame_, 1);
    o.refine_share = 2.0f / float(left + 1);
    const double lambda = s_.rd_slope * gof.iframe_error.rms_sym() / double(std::max<uint32_t>(pending->chunk.source_vertices, 1));
    // A vertex the edits add is coded by every later P-frame's residuals too: its cost goes on
    // for the rest of the GoF (at this frame's bits per residual value), not only this frame's.
    const double bits_per_value =
        f->residual.empty() ? 0.0 : 8.0 * double(pending->chunk.residual.size()) / double(f->residual.size());
    const double later_frames = double(left > 0 ? left - 1 : 0);
    const double future_weight = later_frames * bits_per_value;
    auto cost = [&](const EncodedFrame& e, const PendingFrame& p) {
      const double added = double(ReferencedVertexCount(e.mesh)) - double(ReferencedVertexCount(f->mesh));
      return e.estimate.rms_sym() + lambda * (8.0 * double(PFrameBytes(p)) + future_weight * std::max(added, 0.0));
    };
    for (int step = 0; step < 2; ++step) {
      const ScopedCharge charge(step == 0 ? &stages->refinement : &stages->coverage);  // kept or not
      EncodedFrame trial = *f;
      PendingFrame trial_pending = *pending;
      EDMC_ASSIGN_OR_RETURN(const EditStats stats, step == 0 ? PlanRefinementEdit(target, o, &trial, &trial_pending.chunk)
                                                             : PlanCoverageEdits(src, source_bvh, frame_bvh, o, &trial,
                                                                                 &trial_pending.chunk));
      if (!stats.any()) continue;
      TriangleBvh trial_bvh(trial.mesh);
      trial.estimate = EstimateSurfaceError(trial_bvh, source_bvh);
      const bool always = step == 0 ? s_.RefineEverywhere() : s_.patches_always;
      if (!always && cost(trial, trial_pending) >= cost(*f, *pending)) continue;
      const EditStats before = f->edits;
      *f = std::move(trial);
      *pending = std::move(trial_pending);
      frame_bvh = std::move(trial_bvh);
      f->edits = before;
      f->edits.split_edges += stats.split_edges;
      f->edits.deleted_faces += stats.deleted_faces;
      f->edits.patch_vertices += stats.patch_vertices;
      f->edits.patch_components += stats.patch_components;
      gof.solver_stale = true;
    }
    return Status::Ok();
  }

  // Residuals (method.md 7): measured on the prediction, coded, and applied to it, so the
  // corrected frame is the reconstruction (and the next frame's reference).
  void CodeResiduals(const SurfaceIndex& source, const TriangleBvh* source_bvh, GofCoder& gof, float step, EncodedFrame* f,
                     PendingFrame* pending) const {
    FrameResidualSettings rs;
    rs.normal.step = step;
    rs.normal.rounding = s_.residual_rounding;
    rs.normal.max_distance = 0.05f * header_.bbox.diagonal();
    rs.tangential_step_factor = s_.tangential ? s_.tangential_step_factor : 0;
    CodedResiduals r = CodeFrameResiduals(&f->mesh, *f->topology, source, source_bvh,
                                          gof.last_residual.empty() ? nullptr : &gof.last_residual, rs);
    pending->chunk.residual = std::move(r.payload);
    pending->chunk.tangential = std::move(r.tangential_payload);
    f->predicted = std::move(r.predicted);
    f->residual = std::move(r.q);
    f->residual_step = r.step;
  }

  // The quality target: the largest residual step whose frame meets it, starting from the
  // GoF's last step (steps change slowly) and moving by factors of 1.6; the frame keeps the
  // finest step tried when none does (the mode decision then makes it an I-frame).
  Status CodeResidualsForTarget(const SurfaceIndex& source, const TriangleBvh& source_bvh, GofCoder& gof, EncodedFrame* f,
                                PendingFrame* pending) {
    const EncodedFrame predicted = *f;
    float step = gof.target_step > 0 ? gof.target_step : float(1.5 * TargetError());
    auto attempt = [&](float s, EncodedFrame* out, PendingFrame* p) {
      *out = predicted;
      *p = *pending;
      CodeResiduals(source, &source_bvh, gof, s, out, p);
      return CheckedError(out->mesh, source_bvh);
    };
    EncodedFrame best;
    PendingFrame best_pending;
    double err = attempt(step, &best, &best_pending);
    if (err <= TargetError()) {  // try coarser while it still meets the target
      EncodedFrame f2;
      PendingFrame p2;
      while (step * 1.6f < float(TargetError()) * 4 && attempt(step * 1.6f, &f2, &p2) <= TargetError())
        step *= 1.6f, best = std::move(f2), best_pending = std::move(p2);
    } else {  // finer until it does, at most four times
      for (int k = 0; k < 4 && err > TargetError(); ++k) {
        step /= 1.6f;
        err = attempt(step, &best, &best_pending);
      }
    }
    gof.target_step = step;
    best.target_met = CheckedError(best.mesh, source_bvh) <= TargetError();
    *f = std::move(best);
    *pending = std::move(best_pending);
    return Status::Ok();
  }

  // Writes the pending frames: the segment's tables first in the paper's mode, then every
  // frame with the node set it introduces.
  Status Flush() {
    std::vector<const std::vector<NodeTransform>*> pframes;
    for (const PendingFrame& p : pending_)
      if (p.chunk.type == format::FrameType::kPredicted) pframes.push_back(&p.transforms);
    std::vector<uint8_t> table_bytes;
    RtTablesPtr tables = TrainRtTables(pframes, header_.rt(), &table_bytes);
    if (!table_bytes.empty()) EDMC_RETURN_IF_ERROR(writer_->AddTables(table_bytes));
    const std::vector<NodeTransform>* previous = nullptr;
    for (PendingFrame& p : pending_) {
      if (p.chunk.type == format::FrameType::kIntra) {
        previous = nullptr;
      } else {
        if (p.node_set) EDMC_RETURN_IF_ERROR(writer_->AddNodeSet(*p.node_set));
        const ScopedCharge charge(&result_.frames[p.frame].stages.entropy);
        p.chunk.payload = EncodeRt(p.transforms, previous, tables.get(), header_.rt());
        previous = &p.transforms;
      }
      EDMC_ASSIGN_OR_RETURN(const uint64_t bytes, writer_->AddFrame(p.chunk));
      result_.frames[p.frame].info.bits = bytes * 8;
      auto bits = [](const std::vector<uint8_t>& c) { return c.empty() ? 0 : (c.size() + kChunkOverheadBytes) * 8; };
      FrameInfo& info = result_.frames[p.frame].info;
      info.residual_bits = bits(p.chunk.residual) + bits(p.chunk.tangential);
      info.refinement_bits = bits(p.chunk.refinement);
      info.deletion_bits = bits(p.chunk.deletion);
      info.patch_bits = bits(p.chunk.patch);
    }
    pending_.clear();
    return Status::Ok();
  }

  FrameSource& source_;
  const EncoderSettings& s_;
  Progress* progress_;
  SequenceHeader header_;
  std::optional<StreamWriter> writer_;
  std::optional<GofCoder> gof_;
  EncodedFrame previous_;
  std::vector<PendingFrame> pending_;
  size_t since_iframe_ = 0;
  size_t current_frame_ = 0;
  uint32_t gof_index_ = 0, node_set_id_ = 0;
  int reuse_run_ = 0;            // GoFs in a row that carried their nodes over
  double fresh_key_error_ = 0;   // the last fresh (admm) set's key-frame error
  EncodeResult result_;
};

}  // namespace

Expected<EncodeResult> EncodeSequence(FrameSource& source, const EncoderSettings& settings, const EncodeTarget& target,
                                      Progress* progress) {
  EDMC_RETURN_IF_ERROR(ValidateSettings(settings));
  Expected<EncodeResult> result = InternalError("encoder did not run");
  RunWithThreads(settings.threads, [&] { result = SequenceEncoder(source, settings, progress).Run(target); });
  return result;
}

Expected<EncodeResult> EncodeSequence(const std::vector<Mesh>& source, const EncoderSettings& settings,
                                      Progress* progress) {
  MemoryFrames frames(source);
  return EncodeSequence(frames, settings, {}, progress);
}

}  // namespace edmc
