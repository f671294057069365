#include "codec/residual/frame_residuals.h"

#include "codec/residual/residual_coding.h"
#include "codec/residual/tangential.h"

namespace edmc {

CodedResiduals CodeFrameResiduals(Mesh* frame, const ResidualTopology& topo, const SurfaceIndex& index,
                                  const TriangleBvh* source_bvh, const std::vector<int32_t>* previous,
                                  const FrameResidualSettings& s) {
  CodedResiduals out;
  // One set of normals for both parts: the tangent frames are those of the normals the normal
  // values moved along (the decoder derives them from the same prediction).
  const std::vector<Vec3> normals = WeldedNormals(*frame, topo);
  ResidualFrame r{s.normal.step, ComputeResiduals(*frame, normals, index, topo, s.normal)};
  out.payload = EncodeResidualPayload(r, previous, topo);
  out.predicted = frame->positions;
  ApplyResiduals(frame, normals, r.q, r.step, topo);
  if (s.tangential_step_factor > 0 && source_bvh) {
    ResidualOptions o = s.normal;
    o.step = r.step * s.tangential_step_factor;
    const TangentialFrame t = ComputeTangentialResiduals(*frame, normals, *source_bvh, topo, o);
    if (t.nonzero() > 0) {
      out.tangential_payload = EncodeTangentialPayload(t, r.q, topo);
      ApplyTangentialResiduals(frame, normals, t, topo);
    }
  }
  out.q = std::move(r.q);
  out.step = r.step;
  return out;
}

}  // namespace edmc
