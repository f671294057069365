// edmc-bench closest: the closest-point engine (issue 24, item 2): TriangleBvh (Embree's tree with
// the codec's float selection and tie rule) against a plain Embree scene whose callback runs the
// exact point-triangle routine on every candidate (what TriangleBvh recomputes for the winner
// only), on the encoder's two workloads: a frame's vertices against the previous frame's surface
// (the residuals' and refinement's queries) and 12000 area samples (the frame estimate's). One
// thread, thread CPU time, median of --repeats. The measurement that chose Embree over the
// project's own binned-SAH tree is in docs/results.md (issue 24).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "bench/bench.h"
#include "bench/measure.h"
#include "codec/core/parallel.h"
#include "codec/geometry/bvh.h"
#include "codec/geometry/surface_sampling.h"
#include "codec/io/sequence.h"

#include <embree3/rtcore.h>

namespace edmc::bench {

namespace {

// An Embree scene over a mesh's triangles; queries go through the exact routine of bvh.h.
class EmbreeMesh {
 public:
  EmbreeMesh(RTCDevice device, const Mesh& m) : mesh_(m) {
    scene_ = rtcNewScene(device);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_MEDIUM);
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    float* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                           3 * sizeof(float), m.vertex_count()));
    for (size_t i = 0; i < m.vertex_count(); ++i)
      for (int k = 0; k < 3; ++k) v[3 * i + size_t(k)] = m.positions[i][k];
    uint32_t* f = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(uint32_t), m.face_count()));
    for (size_t i = 0; i < m.face_count(); ++i)
      for (int k = 0; k < 3; ++k) f[3 * i + size_t(k)] = m.faces[i][size_t(k)];
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene_);
  }
  ~EmbreeMesh() { rtcReleaseScene(scene_); }
  EmbreeMesh(const EmbreeMesh&) = delete;
  EmbreeMesh& operator=(const EmbreeMesh&) = delete;

  ClosestHit Closest(const Vec3& p) const {
    Query q{this, p, {}};
    RTCPointQuery query;
    query.x = p.x(), query.y = p.y(), query.z = p.z();
    query.radius = std::numeric_limits<float>::infinity();
    query.time = 0;
    RTCPointQueryContext context;
    rtcInitPointQueryContext(&context);
    rtcPointQuery(scene_, &query, &context, &Visit, &q);
    return q.hit;
  }

 private:
  struct Query {
    const EmbreeMesh* self;
    Vec3 p;
    ClosestHit hit;
  };
  static bool Visit(RTCPointQueryFunctionArguments* args) {
    Query& q = *static_cast<Query*>(args->userPtr);
    const Face& f = q.self->mesh_.faces[args->primID];
    const std::vector<Vec3>& x = q.self->mesh_.positions;
    Vec3 bary;
    const Vec3 c = ClosestPointOnTriangle(q.p, x[f[0]], x[f[1]], x[f[2]], &bary);
    const float d = (c - q.p).norm();
    if (!(d < args->query->radius)) return false;
    args->query->radius = d;
    q.hit = {c, d, args->primID, bary};
    return true;
  }
  const Mesh& mesh_;
  RTCScene scene_ = nullptr;
};

struct Timing {
  std::vector<double> build, query;  // seconds per repeat
  double sum = 0;                    // of the distances, to compare the engines
};

template <typename Build, typename Query>
Timing Time(int repeats, const std::vector<Vec3>& points, Build build, Query query) {
  Timing t;
  for (int r = 0; r < repeats; ++r) {
    const double t0 = ThreadSeconds();
    auto engine = build();
    const double t1 = ThreadSeconds();
    double sum = 0;
    for (const Vec3& p : points) sum += query(*engine, p).distance;
    t.query.push_back(ThreadSeconds() - t1);
    t.build.push_back(t1 - t0);
    t.sum = sum;
  }
  return t;
}

std::string Row(const char* engine, const char* workload, size_t n, const Timing& t) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "| %s | %s | %zu | %.2f | %.2f | %.2f | %.6g |\n", engine, workload, n,
                1000 * Median(t.build), 1000 * Median(t.query), 1e-6 * double(n) / Median(t.query), t.sum / double(n));
  return buf;
}

std::string ClosestTables(const Options& o) {
  const std::string name = o.sequences.empty() ? "tvm/dancer" : o.sequences[0];
  Expected<Sequence> seq = LoadSequence(o.data + "/" + name, FrameRange{0, 2, 1});
  if (!seq.ok() || seq->frames.size() < 2) return "closest: needs two frames of " + name + "\n";
  const Mesh& surface = seq->frames[0];
  const std::vector<Vec3>& vertices = seq->frames[1].positions;
  const std::vector<Vec3> samples = SampleSurfacePoints(seq->frames[1], 12000, 1);
  RTCDevice device = rtcNewDevice("threads=1");  // TriangleBvh's device follows RunWithThreads
  std::string out = "\n### Closest points: TriangleBvh and a plain Embree " RTC_VERSION_STRING " scene (one thread)\n\n" + name +
                    ": frame 1's points against frame 0's surface (" + std::to_string(surface.face_count()) +
                    " faces); thread CPU time, median of " + std::to_string(o.repeats) + ".\n\n"
                    "| engine | queries | n | build ms | queries ms | M queries/s | mean distance |\n"
                    "|---|---|---|---|---|---|---|\n";
  for (const auto& [label, points] : {std::pair<const char*, const std::vector<Vec3>*>{"vertices", &vertices},
                                      {"12000 area samples", &samples}}) {
    const Timing own = Time(o.repeats, *points, [&] { return std::make_unique<TriangleBvh>(surface); },
                            [](const TriangleBvh& b, const Vec3& p) { return b.Closest(p); });
    const Timing embree = Time(o.repeats, *points, [&] { return std::make_unique<EmbreeMesh>(device, surface); },
                               [](const EmbreeMesh& e, const Vec3& p) { return e.Closest(p); });
    out += Row("TriangleBvh (Embree)", label, points->size(), own) + Row("Embree, exact test per candidate", label, points->size(), embree);
  }
  rtcReleaseDevice(device);
  return out;
}

}  // namespace

std::string ClosestReport(const Options& o) {
  std::string out;
  RunWithThreads(1, [&] { out = ClosestTables(o); });  // the own build splits its top levels over threads
  return out;
}

}  // namespace edmc::bench
