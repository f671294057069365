// A reconstructed frame M'_t with what predicted it: what the encoder and the decoder both return.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "codec/deform/gof_model.h"
#include "codec/geometry/mesh.h"
#include "codec/residual/residual.h"
#include "codec/stream/frame_info.h"

namespace edmc {

// What made each face of a reconstruction (ReconstructedFrame::face_origin; the studio colours
// them): the decoded I-frame's connectivity, a refinement's split, or a topology patch.
enum class FaceOrigin : uint8_t { kReference = 0, kRefined = 1, kPatch = 2 };

// A reconstructed frame with what predicted it, shared by encoder and decoder results.
struct ReconstructedFrame {
  FrameInfo info;
  // M'_t. Inside a GoF it may gain vertices (refinement, patches, method.md 7) and lose faces
  // (deleted faces): every vertex it ever had stays, in order, so indices, key nodes and bindings
  // keep their meaning; a vertex left in no face is a "ghost" (still deformed, never output:
  // WithoutUnreferencedVertices drops it). Its faces are the live ones.
  Mesh mesh;
  std::shared_ptr<const GofModel> model;    // key nodes and the binding of every vertex (null if all-intra)
  // Welds, coding order and neighbours of `mesh` (the residual coder's, and the refinement's
  // candidate edges): what the next P-frame codes against. Null for an I-frame without P-frames.
  std::shared_ptr<const ResidualTopology> topology;
  std::vector<NodeTransform> transforms;    // P-frames: R, T per node as decoded
  // P-frames with residuals: the prediction GT(M'_{t-1}) before they were applied (positions of
  // the vertices the frame had before its edits), and the values (one per welded vertex, in
  // coding order) and step (scene units). Empty otherwise.
  std::vector<Vec3> predicted;
  std::vector<int32_t> residual;
  float residual_step = 0;
  std::vector<uint8_t> face_origin;         // a FaceOrigin per face of `mesh`; empty = all kReference
  std::vector<Face> deleted_faces;          // the faces this frame's DELF removed (indices into `mesh`)
  double seconds = 0;                       // time to code (encoder) or decode (decoder) it
};

// The mesh a user gets (decoded files, eval's vertex counts): `mesh` without its ghosts,
// geometry/topology.h's WithoutUnreferencedVertices and ReferencedVertexCount.

}  // namespace edmc
