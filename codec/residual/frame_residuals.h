// The encoder's side of one P-frame's residuals (method.md 7; issue 23 for the tangential part):
// measure them on the prediction, code them, and apply them, so the corrected frame, which the
// next frame is predicted from, is the decoder's bit for bit (it applies the same values with
// the same ApplyResiduals / ApplyTangentialResiduals).
#pragma once

#include <cstdint>
#include <vector>

#include "codec/geometry/bvh.h"
#include "codec/geometry/mesh.h"
#include "codec/geometry/surface_index.h"
#include "codec/residual/residual.h"

namespace edmc {

struct FrameResidualSettings {
  ResidualOptions normal;            // step, dead zone, trust bound of the normal values
  float tangential_step_factor = 0;  // > 0: also tangential values at this times the normal step
};

struct CodedResiduals {
  std::vector<uint8_t> payload;             // RSDL
  std::vector<uint8_t> tangential_payload;  // RTAN, empty when every tangential value is 0 (or off)
  std::vector<int32_t> q;                   // the normal values, per representative
  float step = 0;
  std::vector<Vec3> predicted;              // the positions before any residual
};

// Corrects `frame` (the prediction, with the topology `topo`) toward `source`: normal values
// (`index`, the solver's surface index), then, if asked and `source_bvh` is given, tangential
// values toward exact closest points. `previous`: the GoF's previous P-frame's normal values
// (context), or null.
CodedResiduals CodeFrameResiduals(Mesh* frame, const ResidualTopology& topo, const SurfaceIndex& index,
                                  const TriangleBvh* source_bvh, const std::vector<int32_t>* previous,
                                  const FrameResidualSettings& settings);

}  // namespace edmc
