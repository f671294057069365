// Two runs of one sequence compared place by place (no GL): A's error minus B's on A's M'_t and
// on the source, and which run wins in each body part and each of A's control regions. The runs'
// meshes share no vertices (Draco reorders them, GoFs differ), so each run is measured by its own
// vertex errors over its own surface, and the two surfaces are matched by nearest vertices: a
// part or region holds A's vertices in it and B's vertices whose nearest A vertex is in it. Both
// runs are sampled alike: interpolating B's errors at A's vertices (or measuring B's surface at
// the closest point) averages B's quantisation noise away, and a B flap far from A (surface that
// should not be there) would never be sampled; that made B win every region on dancer,
// whichever run B was.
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
  int frame = -1;  // the frame compared, -1 when it could not be (no errors)
  int tried = -1;  // the frame last asked for
  std::vector<uint32_t> b_to_a;     // per vertex of B's M'_t: the nearest vertex of A's M'_t
  std::vector<float> b_on_a;        // per vertex of A's M'_t: B's errors carried onto it (CarryOnto)
  std::vector<float> diff_decoded;  // per vertex of A's M'_t: A's error - B's (< 0: A is better), smoothed
  std::vector<float> diff_source;   // per source vertex: A's source_to_decoded - B's, smoothed
  float range_decoded = 0, range_source = 0;  // the range shown: the pair's (below), else DiffRange of each
  float pair_range_decoded = 0, pair_range_source = 0;  // fixed once per pair, from its worst frames
  bool range_fixed = false;  // the range shown is the pair's
  bool valid() const { return frame >= 0; }
};

// For every vertex of `from`, its nearest vertex of `to` (UINT32_MAX without vertices).
std::vector<uint32_t> NearestVertices(const Mesh& from, const Mesh& to);
// B's per-vertex values carried onto A's vertices: each B vertex gives its value to its nearest
// A vertex (b_to_a), an A vertex takes the root mean square of what it was given, or, given
// nothing (B coarser there), the value of its nearest B vertex.
std::vector<float> CarryOnto(const Mesh& a, const Mesh& b, const std::vector<uint32_t>& b_to_a, const std::vector<float>& b_values);

// Each value replaced by the mean over its neighbours, `rings` times (about that many rings of
// neighbours deep): per-vertex errors at quantisation level are noise, their difference more so;
// smoothed, the regions where one run is better show.
std::vector<float> SmoothOverRings(const Mesh& mesh, std::vector<float> values, int rings);
inline constexpr int kDiffRings = 4;

// The symmetric range the A - B view uses: the 98th percentile of |A - B| in the frame, to the
// nearest 1-2-5 step (differences are a fraction of the errors: the heatmap's top would leave
// them grey). 0 without values.
float DiffRange(const std::vector<float>& diff);

// Brings `ab` up to date for frame t of the pair (a, b) (sources: the source frames, for the
// difference on them); clears it when either has no errors. The differences are smoothed over
// kDiffRings rings. Their range is fixed once per pair: the largest DiffRange over the pair's
// worst P-frame and each run's own (a range chosen per frame made the difference fade while
// the drift grew: +-0.0001 at frame 3, +-0.001 at 7-9 on dancer).
void UpdateAbFrame(const CodingResult* a, const CodingResult* b, int t, uint64_t generation,
                   const std::vector<Mesh>* sources, AbFrame* ab);

// The frame to open a comparison on: a P-frame of both runs (else of either) where the larger
// of their frame errors is largest; -1 without P-frames. (a, a): a run's own worst P-frame.
int PairWorstPFrame(const CodingResult& a, const CodingResult& b);

struct Versus {
  std::string name;  // "node 12" or "arms"
  int node = -1;     // A's key node (control regions), -1 for a body part
  size_t vertices_a = 0, vertices_b = 0;
  float rms_a = 0, rms_b = 0;
  // 'A' or 'B' when one is more than 5 % better, else '=', and by how much: 0.23 = 23 % lower.
  char winner() const;
  float margin() const;
};

// The RMS of A's errors over the A vertices of each group and of B's over the B vertices of it:
// a_group per A vertex, b_group per B vertex (-1: none), groups 0..count-1.
std::vector<Versus> GroupsVersus(const std::vector<int>& a_group, const std::vector<float>& a_error,
                                 const std::vector<int>& b_group, const std::vector<float>& b_error, int count);
// A's control regions (A's dominant node per vertex; B's vertices by their nearest A vertex).
std::vector<Versus> RegionsVersus(const std::vector<int32_t>& a_dominant, int nodes, const std::vector<float>& a_error,
                                  const std::vector<uint32_t>& b_to_a, const std::vector<float>& b_error);

// The body parts of a standing person (y up) by the rule of scripts/node_split.py, measured on a
// reference frame (the source): H its height; legs below y_min + 0.47 H; the body's axis through
// the median x, z of the chest band y_min + [0.55, 0.75] H; head and torso above the legs within
// 0.11 H of that axis; arms the rest. The same rule then sorts any run's vertices.
struct BodyPartRule {
  float y0 = 0, height = 0, axis_x = 0, axis_z = 0;
  static BodyPartRule Of(const Mesh& reference);
  int PartOf(const Vec3& p) const;  // 0 head/torso, 1 arms, 2 legs
};
std::vector<int> BodyParts(const BodyPartRule& rule, const Mesh& mesh);
inline constexpr const char* kBodyPartNames[3] = {"head / torso", "arms", "legs"};
std::vector<Versus> BodyPartsVersus(const BodyPartRule& rule, const Mesh& a_mesh, const std::vector<float>& a_error,
                                    const Mesh& b_mesh, const std::vector<float>& b_error);

}  // namespace edmc::studio
