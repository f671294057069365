// edmc-render-bench: how long the studio takes to draw its three views (source, decoded with 150
// key nodes, error heatmap) of a 20k-vertex mesh, headless (EGL; llvmpipe on a machine without a
// GPU), at the view size of the default 1600x900 window. Prints ms per frame for the views alone
// (with and without 4x multisampling, and with the wireframe) and for whole UI frames (ImGui and
// the views: orbiting, still, cached). A measurement to report, not a test.
//
//   edmc-render-bench [--frames N] [--mesh FILE.obj|ply]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <numbers>
#include <string>

#include "app/studio/coding_result.h"
#include "app/studio/jobs.h"
#include "app/studio/platform/platform_headless.h"
#include "app/studio/scene.h"
#include "app/studio/studio_app.h"
#include "app/studio/ui/layout.h"
#include "codec/geometry/bvh.h"
#include "codec/deform/gof_model.h"
#include "codec/io/mesh_io.h"
#include "codec/metrics/metro.h"
#include "codec/deform/uniform_nodes.h"
#include "render/gl.h"

namespace {

using namespace edmc;
using namespace edmc::studio;
using Clock = std::chrono::steady_clock;

// A bumpy ellipsoid the size of a person: `rings` x `segments` grid, 2 + (rings - 1) * segments
// vertices (141 x 142 -> 19,882).
Mesh MakeBlob(int rings, int segments) {
  Mesh m;
  m.positions.push_back({0, 1.8f, 0});
  for (int r = 1; r < rings; ++r) {
    const float theta = std::numbers::pi_v<float> * float(r) / float(rings);
    for (int s = 0; s < segments; ++s) {
      const float phi = 2 * std::numbers::pi_v<float> * float(s) / float(segments);
      const float bump = 1 + 0.06f * std::sin(7 * theta) * std::sin(5 * phi);
      m.positions.push_back({0.35f * bump * std::sin(theta) * std::cos(phi), 0.9f + 0.9f * std::cos(theta),
                             0.25f * bump * std::sin(theta) * std::sin(phi)});
    }
  }
  m.positions.push_back({0, 0, 0});
  const uint32_t last = uint32_t(m.positions.size() - 1);
  auto at = [&](int r, int s) { return uint32_t(1 + (r - 1) * segments + (s % segments)); };
  for (int s = 0; s < segments; ++s) m.faces.push_back({0, at(1, s + 1), at(1, s)});
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      m.faces.push_back({at(r, s), at(r, s + 1), at(r + 1, s)});
      m.faces.push_back({at(r, s + 1), at(r + 1, s + 1), at(r + 1, s)});
    }
  for (int s = 0; s < segments; ++s) m.faces.push_back({last, at(rings - 1, s), at(rings - 1, s + 1)});
  return m;
}

// A one-frame result whose "reconstruction" is the mesh itself, with 150 key nodes and a
// heatmap (distance to a slightly shrunk copy), so every view has its full load.
std::shared_ptr<const CodingResult> MakeResult(const Mesh& mesh) {
  auto r = std::make_shared<CodingResult>();
  EncodedFrame f;
  f.mesh = mesh;
  f.info.type = format::FrameType::kPredicted;
  f.model = std::make_shared<GofModel>(BuildGofModel(mesh, SampleUniformNodes(mesh, 150), 4, false));
  f.transforms.resize(f.model->node_vertices.size());
  Mesh shrunk = mesh;
  for (Vec3& p : shrunk.positions) p *= 0.995f;
  f.vertex_error = VertexDistances(mesh, TriangleBvh(shrunk));
  r->frames.push_back(std::move(f));
  r->from_encoder = true;
  PrepareDerivedData(r.get());
  return r;
}

double Seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// ms per frame of drawing the three views (everything redrawn every frame, GPU work finished).
double TimeViews(Scene& scene, Model& model, int frames) {
  scene.Render(model);  // warm up: uploads, shader compilation
  glFinish();
  const auto t0 = Clock::now();
  for (int i = 0; i < frames; ++i) {
    scene.Invalidate();
    scene.Render(model);
    glFinish();
  }
  return 1000 * Seconds(t0) / frames;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 20;
  std::string mesh_path;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) frames = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--mesh") && i + 1 < argc) mesh_path = argv[++i];
    else return std::fprintf(stderr, "usage: edmc-render-bench [--frames N] [--mesh FILE]\n"), 1;
  }
  Mesh mesh = MakeBlob(141, 142);
  if (!mesh_path.empty()) {
    Expected<Mesh> read = ReadMesh(mesh_path);
    if (!read.ok()) return std::fprintf(stderr, "edmc-render-bench: %s\n", read.status().message().c_str()), 2;
    mesh = std::move(*read);
  }
  auto platform = HeadlessPlatform::Create({1600, 900, true});
  if (!platform) return std::fprintf(stderr, "edmc-render-bench: %s\n", platform.error().c_str()), 2;
  StudioOptions options;
  options.input.clear();
  auto app = StudioApp::Create(options);
  if (!app.ok()) return std::fprintf(stderr, "edmc-render-bench: %s\n", app.status().message().c_str()), 2;
  Model& model = (*app)->model();
  model.SetSequence(std::make_shared<const LoadedSequence>(MakeLoadedSequence({mesh}, "bench", "bench")));
  model.SetResult(MakeResult(mesh));
  (*app)->Frame(**platform);  // lays the views out at the 1600x900 sizes
  const Layout& layout = (*app)->layout();
  std::printf("mesh: %zu vertices, %zu triangles; 150 key nodes; %s\n", mesh.vertex_count(), mesh.face_count(),
              reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
  std::printf("views: 3 x %.0f x %.0f px (the 1600x900 layout), %d frames each\n", layout.images[0].w,
              layout.images[0].h, frames);

  auto plain = Scene::Create(0);
  if (!plain) return std::fprintf(stderr, "edmc-render-bench: %s\n", plain.error().c_str()), 2;
  for (int v = 0; v < kViewCount; ++v)
    (void)(*plain)->SetViewSize(ViewId(v), int(layout.images[size_t(v)].w), int(layout.images[size_t(v)].h));
  std::printf("three views, no MSAA:                 %6.1f ms/frame\n", TimeViews(**plain, model, frames));
  Scene& scene = (*app)->scene();  // the studio's own: 4x MSAA
  std::printf("three views, 4x MSAA:                 %6.1f ms/frame\n", TimeViews(scene, model, frames));
  model.view.wireframe = true;
  std::printf("three views, 4x MSAA + wireframe:     %6.1f ms/frame\n", TimeViews(scene, model, frames));
  model.view.wireframe = false;

  // Whole UI frames: ImGui panels, the views, composited into the screen, nothing read back.
  // Orbiting: the camera turns every frame, so the views are redrawn without MSAA.
  const auto tm = Clock::now();
  for (int i = 0; i < frames; ++i) {
    model.camera.Rotate(3.0f, 0.0f);
    (*app)->Frame(**platform);
    glFinish();
  }
  std::printf("whole UI frame, orbiting (no MSAA):   %6.1f ms/frame\n", 1000 * Seconds(tm) / frames);
  (*app)->Frame(**platform);  // the camera stopped: back to the anti-aliased set
  const auto t0 = Clock::now();
  for (int i = 0; i < frames; ++i) {
    scene.Invalidate();
    (*app)->Frame(**platform);
    glFinish();
  }
  std::printf("whole UI frame, views redrawn (MSAA): %6.1f ms/frame\n", 1000 * Seconds(t0) / frames);
  const auto t1 = Clock::now();
  for (int i = 0; i < frames; ++i) {
    (*app)->Frame(**platform);
    glFinish();
  }
  std::printf("whole UI frame, views cached:         %6.1f ms/frame\n", 1000 * Seconds(t1) / frames);
  plain->reset();
  app->reset();
  return 0;
}
