#include "codec/settings.h"

#include <cmath>

namespace edmc {

Status ValidateSettings(const EncoderSettings& s) {
  EDMC_RETURN_IF_ERROR(ValidateIFrameSettings(s.iframe));
  if (s.gof_size < 1 || s.gof_size > 10000)
    return UsageError("--gof must be in 1..10000 (got " + std::to_string(s.gof_size) + ")");
  if (s.nodes < 4 || s.nodes > int(format::kMaxNodes))
    return UsageError("--nodes must be in 4.." + std::to_string(format::kMaxNodes) + " (got " + std::to_string(s.nodes) + ")");
  if (!(s.lambda >= 0 && std::isfinite(s.lambda))) return UsageError("--lambda must be a number >= 0");
  if (s.node_seed < 0) return UsageError("--node-seed must be >= 0");
  if (s.node_reuse < 0 || s.node_reuse > 1000) return UsageError("--node-reuse must be in 0..1000");
  if (!(s.reuse_tolerance >= 1 && s.reuse_tolerance < 100)) return UsageError("--reuse-tolerance must be in [1, 100)");
  if (s.binding_q < 1 || s.binding_q > 8) return UsageError("binding q must be in 1..8");
  if (!(s.rotation_step > 0 && s.rotation_step < 1 && s.translation_step_over_diag > 0 &&
        s.translation_step_over_diag < 1))
    return UsageError("quantisation steps must be in (0, 1)");
  if (!(s.max_drift_over_diag >= 0 && s.max_drift_over_diag < 1))
    return UsageError("--max-drift must be in [0, 1) of the bbox diagonal");
  if (s.residual == EncoderSettings::Residual::kStep &&
      !(s.residual_step_over_diag > 1e-7f && s.residual_step_over_diag < 0.1f))
    return UsageError("--residual STEP must be in (1e-7, 0.1) of the bbox diagonal");
  if (!(s.residual_rounding > 0 && s.residual_rounding <= 0.5f)) return UsageError("residual rounding must be in (0, 0.5]");
  if (!(s.tangential_step_factor >= 0.25f && s.tangential_step_factor <= 16))
    return UsageError("--tangential-step must be in [0.25, 16] (times the normal residuals' step)");
  if (!(s.max_error_over_diag >= 0 && s.max_error_over_diag < 0.1f))
    return UsageError("--max-error must be in [0, 0.1) of the bbox diagonal (0 = off)");
  if (s.max_error_over_diag > 0 && s.residual == EncoderSettings::Residual::kOff)
    return UsageError("--max-error needs residuals (drop --residual off)");
  if (!(s.rd_slope > 0 && s.rd_slope < 100)) return UsageError("the rate-distortion slope must be in (0, 100)");
  if (s.segment_frames < 0 || s.segment_frames > int(format::kMaxFrames))
    return UsageError("--segment must be in 0.." + std::to_string(format::kMaxFrames) + " (0 = one segment)");
  if (s.bbox.valid() && !(s.bbox.min.allFinite() && s.bbox.max.allFinite() && s.bbox.diagonal() > 0))
    return UsageError("the bounding box must be finite and not empty");
  if (s.refine_levels < 0 || s.refine_levels > 4) return UsageError("--refine must be off, auto or a level count 1..4");
  if (!(s.patch_threshold_over_diag == 0 || (s.patch_threshold_over_diag > 1e-6f && s.patch_threshold_over_diag < 0.1f)))
    return UsageError("--patch-threshold must be auto or in (1e-6, 0.1) of the bbox diagonal");
  if (!(s.delete_threshold_over_diag == 0 || (s.delete_threshold_over_diag > 1e-6f && s.delete_threshold_over_diag < 0.1f)))
    return UsageError("--delete-threshold must be auto or in (1e-6, 0.1) of the bbox diagonal");
  if (!(s.max_vertex_growth == 0 || (s.max_vertex_growth >= 1 && s.max_vertex_growth <= 3)))
    return UsageError("--vertex-growth must be in [1, 3] times the source's vertices");
  if (s.threads < 0 || s.threads > 1024) return UsageError("--threads must be in 0..1024 (0 = every core)");
  return Status::Ok();
}

Status ValidateSettingsFor(const EncoderSettings& s, const SequenceExtent& extent) {
  if (s.max_node_share <= 0 || s.intra_only) return Status::Ok();
  const uint64_t most = uint64_t(s.max_node_share * double(extent.min_vertices));
  if (uint64_t(s.nodes) <= most) return Status::Ok();
  return UsageError("--nodes " + std::to_string(s.nodes) + " is more than a P-frame can use: the smallest frame has " +
                    std::to_string(extent.min_vertices) + " vertices, so at most " + std::to_string(most) +
                    " key nodes (a quarter of them; each node sends 6 values, each vertex has 3 coordinates)");
}

SequenceHeader SequenceHeaderFor(const EncoderSettings& s, const Aabb& bbox, size_t frames) {
  SequenceHeader h;
  h.frame_count = uint32_t(frames);
  h.gof_size = uint32_t(s.intra_only ? 1 : s.gof_size);
  h.qp = uint8_t(s.iframe.qp);
  h.level = uint8_t(s.iframe.level);
  h.binding_q = uint8_t(s.binding_q);
  h.rt_coding = s.rt_coding;
  h.bbox = bbox;
  h.first_frame = s.first_frame;
  h.segment_frames = uint32_t(s.segment_frames);
  if (s.rt_coding == format::RtCoding::kQuantizedAdaptive) {
    h.rotation_step = s.rotation_step;
    h.translation_step = s.translation_step_over_diag * h.bbox.diagonal();
  }
  return h;
}

}  // namespace edmc
