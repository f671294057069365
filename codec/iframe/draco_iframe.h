// I-frames: the first frame of each GoF, coded as a static mesh by Draco (method.md 2).
// Draco's Edgebreaker reorders vertices and may drop degenerate faces, so the *decoded* mesh is
// what everything downstream (key nodes, binding, error maps) is computed on.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/geometry/mesh.h"
#include "codec/core/status.h"

namespace edmc {

struct IFrameSettings {
  int qp = 11;     // position quantisation bits (Draco: step = largest bbox side / (2^qp - 1))
  int level = 7;   // compression level 0..10 (Draco speed = 10 - level)
};

// The largest --qp the encoder takes. Past 20 bits Draco 1.5.5's entropy estimate grows about
// 4x in time and memory per 2 bits on small meshes (CesiumMan, 4 frames: qp 20 0.3 s / 16 MB,
// 22 0.6 s / 39 MB, 24 2.5 s / 73 MB, 26 11.5 s / 267 MB, 30 151 s / 3.7 GB), and 20 bits already
// resolve 1e-6 of the bbox side, finer than a float32 capture. Streams of up to qp 30 decode.
inline constexpr int kMaxEncoderQp = 20;

// kUsage unless qp is in 1..kMaxEncoderQp and level in 0..10.
Status ValidateIFrameSettings(const IFrameSettings& s);

// Encodes `mesh` with Draco. kBadInput if Draco refuses it.
Expected<std::vector<uint8_t>> EncodeIFrame(const Mesh& mesh, const IFrameSettings& settings);

// A small mesh (a topology patch, method.md 7) coded by Draco on a fixed quantisation grid:
// positions snap to origin + k * range / (2^qp - 1), the grid of the sequence's bounding box,
// instead of the patch's own box (finer than the I-frames' step for a small patch, and wasted
// bits). Positions outside [origin, origin + range] are clamped by Draco. Decode with DecodeIFrame.
struct GridSettings {
  int qp = 11;
  int level = 7;
  Vec3 origin = Vec3::Zero();
  float range = 1;  // > 0
};
Expected<std::vector<uint8_t>> EncodeMeshOnGrid(const Mesh& mesh, const GridSettings& grid);

// Decodes Draco bytes. Safe on untrusted input: kCorruptStream on any failure (including an
// allocation Draco cannot make); the result has only in-range indices and finite positions.
// max_vertices bounds the decoded size (the frame chunk states the source vertex count).
Expected<Mesh> DecodeIFrame(const uint8_t* data, size_t size, size_t max_vertices);

// The bound on decoded vertices for a source of `source_vertices`: Draco may split non-manifold
// vertices, so a little more than the source is legitimate.
inline size_t MaxIFrameVertices(size_t source_vertices) { return source_vertices * 4 + 1024; }

}  // namespace edmc
