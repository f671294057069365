#include "app/studio/runs.h"

#include <algorithm>
#include <cstdio>

#include "app/studio/jobs.h"

namespace edmc::studio {

const char* RunOriginName(RunOrigin o) {
  switch (o) {
    case RunOrigin::kSweep: return "sweep";
    case RunOrigin::kStream: return "stream";
    case RunOrigin::kEncode: break;
  }
  return "encode";
}

Run* RunList::Find(int id) {
  for (Run& r : runs)
    if (r.id == id) return &r;
  return nullptr;
}

const Run* RunList::Find(int id) const { return const_cast<RunList*>(this)->Find(id); }

int AddRun(RunList& list, std::shared_ptr<const CodingResult> result, RunOrigin origin) {
  Run run;
  run.id = list.next_id++;
  run.origin = origin;
  run.settings = result->settings;
  run.name = origin == RunOrigin::kStream ? result->label + " (" + DescribeSettings(result->settings) + ")"
                                          : DescribeSettings(result->settings);
  run.evaluated = result->evaluated;
  run.bpvf = result->bpvf();
  run.rmse = result->summary.rmse_seq;
  run.rmse_over_diag = result->summary.rmse_seq_over_diag;
  run.hausdorff = result->summary.hausdorff;
  run.hausdorff_over_diag = result->summary.hausdorff_over_diag;
  run.encode_seconds = result->encode_seconds;
  run.decode_seconds = result->decode_seconds;
  run.job_seconds = result->job_seconds;
  run.frames = result->frame_count();
  for (const EncodedFrame& f : result->frames) run.intra_frames.push_back(f.info.type == format::FrameType::kIntra);
  run.result = std::move(result);
  list.runs.push_back(std::move(run));
  return list.runs.back().id;
}

int Run::iframes() const { return int(std::count(intra_frames.begin(), intra_frames.end(), uint8_t(1))); }

std::string FrameTypesText(const Run& run) {
  return std::to_string(run.iframes()) + " I, " + std::to_string(run.pframes()) + " P";
}

std::string GofStructureText(const Run& run) {
  std::string out;
  int length = 0;
  for (size_t t = 0; t <= run.intra_frames.size(); ++t) {
    if (t == run.intra_frames.size() || (run.intra_frames[t] && t > 0)) {
      if (length) out += (out.empty() ? "" : "+") + std::to_string(length);
      length = 0;
    }
    ++length;
  }
  return out;
}

bool SameStructure(const Run& a, const Run& b) { return a.intra_frames == b.intra_frames; }

bool DiscardRun(RunList& list, int id) {
  auto it = std::find_if(list.runs.begin(), list.runs.end(), [id](const Run& r) { return r.id == id; });
  if (it == list.runs.end()) return false;
  list.runs.erase(it);
  if (list.a == id) list.a = -1;
  if (list.b == id) list.b = -1;
  return true;
}

int ClearUnkept(RunList& list) {
  const size_t before = list.runs.size();
  std::erase_if(list.runs, [&](const Run& r) { return !r.kept && r.id != list.a && r.id != list.b; });
  return int(before - list.runs.size());
}

void DropOldReconstructions(RunList& list, size_t recent) {
  const size_t n = list.runs.size();
  for (size_t i = 0; i + recent < n; ++i) {
    Run& r = list.runs[i];
    if (!r.kept && r.id != list.a && r.id != list.b) r.result.reset();
  }
}

bool ResidualStepRun(const Run& run) {
  return !run.intra() && run.settings.residual == EncoderSettings::Residual::kStep;
}

std::string RunPointLabel(const Run& run) {
  if (run.intra()) return "qp " + std::to_string(run.settings.iframe.qp);
  if (ResidualStepRun(run)) return ResidualName(run.settings);
  return std::to_string(run.settings.nodes);
}

std::string RunSeriesKey(const Run& run) {
  const EncoderSettings& s = run.settings;
  char buf[200];
  if (run.intra()) {
    std::snprintf(buf, sizeof buf, "draco l%d", s.iframe.level);
    return buf;
  }
  // What every deformation curve shares; then its free axis is left out of the key: the step
  // for a fixed-step residual run (a residual curve), else the node count (a node-count curve).
  std::snprintf(buf, sizeof buf, "g%d q%d l%d rt%d b%d d%g %s k%d lam%g e%g md%d", s.gof_size, s.iframe.qp,
                s.iframe.level, int(s.rt_coding), s.binding_q, double(s.max_drift_over_diag), NodeLayoutName(s.node_layout),
                int(s.key_frame), s.lambda, double(s.max_error_over_diag), int(s.mode_decision));
  if (ResidualStepRun(run)) return "res " + std::string(buf) + " n" + std::to_string(s.nodes);
  return "ed " + std::string(buf) + " r" + ResidualName(s);
}

namespace {

std::string Cell(double v, bool known) {
  if (!known) return "";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Names hold commas ("GoF 10, 150 nodes"): quote them, doubling any quote inside.
std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

namespace {

// The settings columns after binding_q: layout, lambda, key frame rule, residual, target.
std::string SettingsCells(const Run& r) {
  const EncoderSettings& s = r.settings;
  if (r.intra()) return ",,,,,";
  const bool step = s.residual == EncoderSettings::Residual::kStep;
  return std::string(NodeLayoutName(s.node_layout)) + "," + Cell(s.lambda, true) + "," +
         (s.key_frame == EncoderSettings::KeyFrame::kMiddle ? "middle" : "farthest") + "," +
         (step ? "step" : ResidualName(s)) + "," + Cell(s.residual_step_over_diag, step) + "," +
         Cell(s.max_error_over_diag, s.max_error_over_diag > 0);
}

// patches, refine (the CLI's values), the patch and delete thresholds: empty for Draco runs.
std::string EditCells(const Run& r) {
  const EncoderSettings& s = r.settings;
  if (r.intra()) return ",,,";
  return PatchesName(s) + "," + RefineName(s) + "," + Cell(s.PatchThreshold(), s.patches) + "," +
         Cell(s.DeleteThreshold(), s.patches);
}

}  // namespace

std::string RunsCsv(const RunList& list) {
  std::string csv =
      "id,name,origin,intra,gof,nodes,qp,level,rt,binding_q,layout,lambda,key_frame,residual,residual_step,max_error,"
      "max_drift,frames,bpvf,rmse,rmse_over_diag,hausdorff,hausdorff_over_diag,encode_s,decode_s,kept,iframes,pframes,"
      "gof_lengths,mode_decision,job_s,patches,refine,patch_threshold,delete_threshold\n";
  for (const Run& r : list.runs) {
    const EncoderSettings& s = r.settings;
    csv += std::to_string(r.id) + "," + Quoted(r.name) + "," + RunOriginName(r.origin) + "," + (r.intra() ? "1" : "0") +
           "," + std::to_string(s.gof_size) + "," + (r.intra() ? "" : std::to_string(s.nodes)) + "," +
           std::to_string(s.iframe.qp) + "," + std::to_string(s.iframe.level) + "," +
           (s.rt_coding == format::RtCoding::kHuffmanFloat ? "huffman" : "adaptive") + "," +
           std::to_string(s.binding_q) + "," + SettingsCells(r) + "," + Cell(s.max_drift_over_diag, true) + "," +
           std::to_string(r.frames) + "," + Cell(r.bpvf, true) + "," + Cell(r.rmse, r.evaluated) + "," +
           Cell(r.rmse_over_diag, r.evaluated) + "," + Cell(r.hausdorff, r.evaluated) + "," +
           Cell(r.hausdorff_over_diag, r.evaluated) + "," + Cell(r.encode_seconds, r.encode_seconds >= 0) + "," +
           Cell(r.decode_seconds, r.decode_seconds >= 0) + "," + (r.kept ? "1" : "0") + "," +
           std::to_string(r.iframes()) + "," + std::to_string(r.pframes()) + "," + GofStructureText(r) + "," +
           (s.mode_decision ? "1" : "0") + "," + Cell(r.job_seconds, r.job_seconds >= 0) + "," + EditCells(r) + "\n";
  }
  return csv;
}

namespace {

// "0, 6": the frames of a run's I-frames.
std::string IFramePositions(const Run& r) {
  std::string out;
  for (size_t t = 0; t < r.intra_frames.size(); ++t)
    if (r.intra_frames[t]) out += (out.empty() ? "" : ", ") + std::to_string(t);
  return out;
}

}  // namespace

std::string StructureDifference(const Run& a, const Run& b) {
  if (SameStructure(a, b)) return "";
  if (a.iframes() != b.iframes() || a.pframes() != b.pframes())
    return "A has " + FrameTypesText(a) + ", B " + FrameTypesText(b) + ": the GoF structure differs, not only the settings.";
  return "Both have " + FrameTypesText(a) + ", but the I-frames sit at frames " + IFramePositions(a) + " in A and " +
         IFramePositions(b) + " in B: the GoFs differ, not only the settings.";
}

}  // namespace edmc::studio
