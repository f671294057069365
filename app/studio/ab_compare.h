// Two runs of one sequence compared place by place (no GL): B's error carried onto A's decoded
// surface (the closest point of B's M'_t, interpolated), A's error minus B's on A's M'_t and on
// the source, and which run wins in each of A's control regions and in each body part. The
// runs' meshes share no vertices (Draco reorders them, GoFs differ), so "the same place" is the
// closest point on the other surface.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/studio/coding_result.h"

namespace edmc::studio {

// The comparison of the current frame, recomputed when the pair or the frame changes.
struct AbFrame {
  uint64_t generation = 0;  // of the pair (Model::result_generation): pointers may be reused
  const CodingResult* a = nullptr;
  const CodingResult* b = nullptr;
  int frame = -1;             // the frame compared, -1 when it could not be (no errors)
  int tried = -1;             // the frame last asked for
  std::vector<float> b_on_a;        // per vertex of A's M'_t: B's decoded_to_source error there
  std::vector<float> diff_decoded;  // per vertex of A's M'_t: A's error - B's (< 0: A is better), smoothed
  std::vector<float> diff_source;   // per source vertex: A's source_to_decoded - B's, smoothed
  float range_decoded = 0, range_source = 0;  // DiffRange of each
  bool valid() const { return frame >= 0; }
};

// B's per-vertex error at the closest point of its surface to each vertex of A's mesh
// (barycentric over the closest triangle's corners).
std::vector<float> ErrorAtClosestPoints(const Mesh& at, const Mesh& b_mesh, const std::vector<float>& b_error);

// Each value replaced by the mean over its neighbours, `rings` times (about that many rings of
// neighbours deep): per-vertex errors at quantisation level are noise, their difference more so;
// smoothed, the regions where one run is better show.
std::vector<float> SmoothOverRings(const Mesh& mesh, std::vector<float> values, int rings);
inline constexpr int kDiffRings = 4;

// Brings `ab` up to date for frame t of the pair (a, b) (source: the source frame, for the
// difference on it); clears it when either has no errors. The differences are smoothed over
// kDiffRings rings; b_on_a is not.
void UpdateAbFrame(const CodingResult* a, const CodingResult* b, int t, uint64_t generation, const Mesh* source,
                   AbFrame* ab);

// The symmetric range the A - B view uses: the 98th percentile of |A - B| in the frame, to the
// nearest 1-2-5 step (differences are a fraction of the errors: the heatmap's top would leave
// them grey). 0 without values.
float DiffRange(const std::vector<float>& diff);

struct Versus {
  std::string name;       // "node 12" or "arms"
  int node = -1;          // A's key node (control regions), -1 for a body part
  size_t vertices = 0;
  float rms_a = 0, rms_b = 0;
  // "A" or "B" when one is more than 5 % better, else "=", and by how much: 0.23 = 23 % lower.
  char winner() const;
  float margin() const;
};

// A's control regions in the current frame, A's vertex errors against B's at the same places.
std::vector<Versus> RegionsVersus(const std::vector<std::vector<uint32_t>>& regions, const std::vector<float>& a_error,
                                  const std::vector<float>& b_on_a);

// The body parts of a standing person (y up) by the rule of scripts/node_split.py: H its
// height; legs below y_min + 0.47 H; the body's axis through the median x, z of the chest band
// y_min + [0.55, 0.75] H; head and torso above the legs within 0.11 H of that axis; arms the
// rest. Returns 0 head/torso, 1 arms, 2 legs per vertex.
std::vector<uint8_t> BodyParts(const Mesh& mesh);
inline constexpr const char* kBodyPartNames[3] = {"head / torso", "arms", "legs"};
std::vector<Versus> BodyPartsVersus(const Mesh& a_mesh, const std::vector<float>& a_error, const std::vector<float>& b_on_a);

}  // namespace edmc::studio
