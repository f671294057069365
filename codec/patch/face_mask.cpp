#include "codec/patch/face_mask.h"

#include <algorithm>
#include <limits>
#include <string>

#include "codec/core/byte_io.h"
#include "codec/core/parallel.h"
#include "codec/entropy/range_coder.h"

namespace edmc {

namespace {

constexpr size_t kGrain = 4096;

float DistanceToSource(const TriangleBvh& source, const Vec3& p) {
  const ClosestHit hit = source.Closest(p);
  return hit.found() ? hit.distance : std::numeric_limits<float>::infinity();
}

bool FaceIsOff(const Mesh& m, const Face& f, const std::vector<float>& vertex_distance, const TriangleBvh& source,
               float tau, OffSurfaceRule rule) {
  const Vec3& a = m.positions[f[0]];
  const Vec3& b = m.positions[f[1]];
  const Vec3& c = m.positions[f[2]];
  switch (rule) {
    case OffSurfaceRule::kAnyVertex:
      return std::max({vertex_distance[f[0]], vertex_distance[f[1]], vertex_distance[f[2]]}) > tau;
    case OffSurfaceRule::kCentroid:
      return DistanceToSource(source, (a + b + c) / 3.0f) > tau;
    case OffSurfaceRule::kSamples:
      if (std::max({vertex_distance[f[0]], vertex_distance[f[1]], vertex_distance[f[2]]}) > tau) return true;
      for (const Vec3& p : {Vec3((a + b + c) / 3.0f), Vec3(0.5f * (a + b)), Vec3(0.5f * (b + c)), Vec3(0.5f * (c + a))})
        if (DistanceToSource(source, p) > tau) return true;
      return false;
  }
  return false;
}

// Context of face i: the bits of the two faces before it.
int ContextOf(const std::vector<uint8_t>& bits, size_t i) {
  return (i >= 1 && bits[i - 1] ? 1 : 0) + (i >= 2 && bits[i - 2] ? 2 : 0);
}

}  // namespace

std::vector<uint8_t> FindOffSurfaceFaces(const Mesh& mesh, const TriangleBvh& source, float tau, OffSurfaceRule rule) {
  std::vector<float> vertex_distance(mesh.vertex_count(), 0.0f);
  if (rule != OffSurfaceRule::kCentroid) {
    ForEachChunk(mesh.vertex_count(), kGrain, [&](size_t, size_t begin, size_t end) {
      for (size_t v = begin; v < end; ++v) vertex_distance[v] = DistanceToSource(source, mesh.positions[v]);
    });
  }
  std::vector<uint8_t> off(mesh.face_count(), 0);
  ForEachChunk(mesh.face_count(), kGrain, [&](size_t, size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) off[i] = FaceIsOff(mesh, mesh.faces[i], vertex_distance, source, tau, rule);
  });
  return off;
}

std::vector<uint8_t> EncodeFaceMask(const std::vector<uint8_t>& deleted) {
  ByteWriter w;
  w.VarU(deleted.size());
  w.VarU(size_t(std::count_if(deleted.begin(), deleted.end(), [](uint8_t b) { return b != 0; })));
  RangeEncoder enc;
  AdaptiveBit model[4];
  for (size_t i = 0; i < deleted.size(); ++i) enc.EncodeBit(model[ContextOf(deleted, i)], deleted[i] != 0);
  const std::vector<uint8_t> coded = enc.Finish();
  w.Bytes(coded.data(), coded.size());
  return w.take();
}

namespace {

struct MaskHeader {
  uint64_t faces = 0, deleted = 0;
};

Expected<MaskHeader> ReadMaskHeader(ByteReader& r) {
  MaskHeader h;
  EDMC_ASSIGN_OR_RETURN(h.faces, r.VarU("deleted-face mask count"));
  EDMC_ASSIGN_OR_RETURN(h.deleted, r.VarU("deleted-face count"));
  if (h.deleted == 0 || h.deleted > h.faces)
    return CorruptStream("deleted faces: " + std::to_string(h.deleted) + " of " + std::to_string(h.faces));
  return h;
}

}  // namespace

Expected<uint64_t> DeletedFaceCount(const std::vector<uint8_t>& payload) {
  ByteReader r(payload);
  EDMC_ASSIGN_OR_RETURN(const MaskHeader h, ReadMaskHeader(r));
  return h.deleted;
}

Expected<std::vector<uint8_t>> DecodeFaceMask(const std::vector<uint8_t>& payload, size_t face_count) {
  ByteReader r(payload);
  EDMC_ASSIGN_OR_RETURN(const MaskHeader h, ReadMaskHeader(r));
  const uint64_t count = h.faces;
  if (count != face_count)
    return CorruptStream("deleted faces: a mask of " + std::to_string(count) + " faces for a reconstruction of " +
                         std::to_string(face_count));
  RangeDecoder dec(r.cursor(), r.remaining());
  AdaptiveBit model[4];
  std::vector<uint8_t> bits(face_count, 0);
  size_t set = 0;
  for (size_t i = 0; i < face_count; ++i) {
    EDMC_ASSIGN_OR_RETURN(const int bit, dec.DecodeBit(model[ContextOf(bits, i)]));
    bits[i] = uint8_t(bit);
    set += bits[i];
  }
  if (!dec.at_end())
    return CorruptStream("deleted faces: " + std::to_string(r.remaining() - dec.bytes_consumed()) + " unused bytes");
  if (set != h.deleted)
    return CorruptStream("deleted faces: the mask deletes " + std::to_string(set) + ", the header says " +
                         std::to_string(h.deleted));
  return bits;
}

void DeleteFaces(Mesh* mesh, const std::vector<uint8_t>& deleted, std::vector<uint8_t>* face_tags) {
  size_t kept = 0;
  const bool tags = face_tags && !face_tags->empty();
  for (size_t i = 0; i < mesh->faces.size(); ++i) {
    if (deleted[i]) continue;
    mesh->faces[kept] = mesh->faces[i];
    if (tags) (*face_tags)[kept] = (*face_tags)[i];
    ++kept;
  }
  mesh->faces.resize(kept);
  if (tags) face_tags->resize(kept);
}

}  // namespace edmc
