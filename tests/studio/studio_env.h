// Shared by the headless studio tests: a headless platform plus a StudioApp on a generated
// sequence, a frame pump, and the golden-image check (tests/golden/studio_*.png).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <map>
#include <vector>

#include <imgui.h>

#include "app/studio/coding_result.h"
#include "app/studio/jobs.h"
#include "app/studio/model_queries.h"
#include "app/studio/platform/platform_headless.h"
#include "app/studio/studio_app.h"
#include "codec/deform/gof_model.h"
#include "render/headless.h"
#include "render/image_diff.h"
#include "render/image_io.h"
#include "tests/support/mesh_generators.h"
#include "tests/support/test_data.h"

namespace edmc::studio {

struct StudioEnv {
  std::unique_ptr<HeadlessPlatform> platform;
  std::unique_ptr<StudioApp> app;

  // Frames until the worker and the queue are idle (the UI keeps drawing meanwhile, as it does
  // for a user); returns the frames drawn while a job was running.
  int RunUntilIdle(int max_frames = 4000) {
    int busy_frames = 0;
    for (int i = 0; i < max_frames && !app->idle(); ++i) {
      busy_frames += app->worker().busy();
      app->Frame(*platform);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return busy_frames;
  }
  void Frames(int n) {
    for (int i = 0; i < n; ++i) app->Frame(*platform);
  }
  ~StudioEnv() {
    app.reset();  // GL objects before the context
    platform.reset();
  }
};

// Skips when this machine has no EGL display at all; fails on any other setup error.
inline void MakeEnv(StudioEnv* env, int width, int height) {
  if (!render::HeadlessContext::DisplayAvailable()) GTEST_SKIP() << "no EGL display on this machine";
  PlatformOptions po{width, height, /*ttf_font=*/false};  // ImGui's built-in font: same everywhere
  auto p = HeadlessPlatform::Create(po);
  ASSERT_TRUE(p.ok()) << p.error();
  env->platform = std::move(*p);
  StudioOptions o;
  o.input.clear();  // the test puts a generated sequence into the model
  auto app = StudioApp::Create(o);
  ASSERT_TRUE(app.ok()) << app.status().message();
  env->app = std::move(*app);
}

inline std::shared_ptr<const LoadedSequence> GeneratedFigure(int frames) {
  return std::make_shared<const LoadedSequence>(
      MakeLoadedSequence(test::MakeFigureSequence(frames, /*changing_topology=*/true), "generated", "figure"));
}

// The walking figure with one topology for all frames (a GoF's reconstructions share one).
inline std::shared_ptr<const LoadedSequence> StillFigure(int frames) {
  return std::make_shared<const LoadedSequence>(
      MakeLoadedSequence(test::MakeFigureSequence(frames, /*changing_topology=*/false), "generated", "figure"));
}

// A coding result made up in code (no encoder run), so the golden images depend on the studio and
// the renderer only, not on how well the solver of the day predicts: every GoF of `gof` frames
// starts with the exact source frame (I), and each P-frame is the source pushed off along a
// fixed pattern that grows with its place in the GoF (drift). 24 key nodes per GoF. The source
// side (source_to_decoded) is the same distances on the source's vertices, doubled on its
// left half (x < 0): missing surface where the two directions differ.
inline std::shared_ptr<const CodingResult> SyntheticResult(const LoadedSequence& seq, int gof) {
  auto r = std::make_shared<CodingResult>();
  std::shared_ptr<const GofModel> model;
  double rms_sum = 0;
  for (size_t t = 0; t < seq.frames.size(); ++t) {
    const int k = int(t) % gof;
    EncodedFrame f;
    f.mesh = seq.frames[t];
    f.info = {k == 0 ? format::FrameType::kIntra : format::FrameType::kPredicted, uint32_t(t), uint32_t(int(t) / gof),
              uint32_t(f.mesh.vertex_count()), k == 0 ? 40000u : 5000u + 150u * uint32_t(k)};
    if (k == 0) {
      std::vector<uint32_t> nodes;
      for (uint32_t v = 0; v < f.mesh.vertex_count() && nodes.size() < 24; v += uint32_t(f.mesh.vertex_count() / 24))
        nodes.push_back(v);
      model = std::make_shared<GofModel>(BuildGofModel(f.mesh, nodes, 4, false));
    }
    f.model = model;
    f.transforms.resize(model->node_vertices.size());
    double sq = 0, worst = 0;
    for (Vec3& p : f.mesh.positions) {
      const Vec3 d = 0.006f * float(k) * Vec3(std::sin(9 * p.x()), std::cos(7 * p.y()), std::sin(5 * p.z()));
      p += d;
      f.vertex_error.push_back(d.norm());
      sq += d.squaredNorm(), worst = std::max(worst, double(d.norm()));
    }
    std::vector<float> on_source = f.vertex_error;
    for (size_t v = 0; v < on_source.size(); ++v) on_source[v] *= seq.frames[t].positions[v].x() < 0 ? 2.0f : 1.0f;
    r->source_error.push_back(std::move(on_source));
    FrameError e;
    e.rms_source_to_decoded = e.rms_decoded_to_source = e.rms_sym = std::sqrt(sq / double(f.mesh.vertex_count()));
    e.hausdorff = worst;
    rms_sum += e.rms_sym;
    r->summary.hausdorff = std::max(r->summary.hausdorff, worst);
    r->frame_errors.push_back(e);
    r->stream_bytes += f.info.bits / 8;
    r->source_vertices += f.info.source_vertices;
    r->frames.push_back(std::move(f));
  }
  r->label = "synthetic";
  r->settings.gof_size = gof;
  r->settings.nodes = 24;
  r->settings.iframe.qp = 10;
  r->evaluated = r->from_encoder = true;
  r->summary.diag = seq.diag;
  r->summary.rmse_seq = rms_sum / double(seq.frames.size());
  r->summary.rmse_seq_over_diag = r->summary.rmse_seq / seq.diag;
  r->summary.hausdorff_over_diag = r->summary.hausdorff / seq.diag;
  PrepareDerivedData(r.get(), &seq.frames);
  return r;
}

inline void SmallEncoderSettings(EncoderSettings& s) {
  s = PaperSettings();  // the generated figure predicts poorly: keep its P-frames (no mode decision)
  s.gof_size = 4;
  s.nodes = 24;
  s.iframe.qp = 10;
}

// A key node whose own pixel picks it (in front, inside the view), and that pixel; -1 if none.
inline int VisibleNode(const Model& m, glm::ivec2 size, glm::vec2* pixel) {
  const std::vector<float> c = NodeCentres(m);
  for (size_t j = 0; j < c.size() / 3; ++j) {
    const glm::vec3 p = m.camera.WorldToPixel({c[3 * j], c[3 * j + 1], c[3 * j + 2]}, size.x, size.y);
    if (p.x < 2 || p.y < 2 || p.x > size.x - 2 || p.y > size.y - 2) continue;
    if (PickNode(m, p.x, p.y, size.x, size.y) == int(j)) {
      *pixel = {p.x, p.y};
      return int(j);
    }
  }
  return -1;
}

inline std::filesystem::path StudioGoldenDir() {
  return std::filesystem::path(__FILE__).parent_path().parent_path() / "golden";
}

// Compares with tests/golden/<name>.png allowing software-rasteriser noise: per channel 10,
// 0.25% of the pixels beyond that, mean difference 1. On a mismatch the actual image and a
// diff go to the test tmp dir; EDMC_UPDATE_GOLDEN=1 rewrites the golden instead.
inline void ExpectGolden(const render::Image& actual, const std::string& name) {
  const std::filesystem::path golden = StudioGoldenDir() / (name + ".png");
  if (const char* u = std::getenv("EDMC_UPDATE_GOLDEN"); u && std::string(u) == "1") {
    ASSERT_TRUE(render::WritePng(golden.string(), actual).ok());
    std::cout << "[golden] rewrote " << golden << "\n";
    return;
  }
  const std::string dir = test::TempDir("golden_" + name);
  const std::string actual_path = dir + "/" + name + ".actual.png", diff_path = dir + "/" + name + ".diff.png";
  render::Result<render::Image> expected = render::ReadPng(golden.string());
  if (!expected) {
    (void)render::WritePng(actual_path, actual);
    FAIL() << "golden " << golden << " unreadable (" << expected.error() << "); actual: " << actual_path
           << "; EDMC_UPDATE_GOLDEN=1 creates it";
  }
  const render::ImageDiff d = render::CompareImages(*expected, actual, 10);
  const long long allowed = (long long)actual.width * actual.height / 400;
  const bool ok = d.same_size && d.pixels_over <= allowed && d.mean_abs_diff <= 1.0;
  if (!ok) {
    (void)render::WritePng(actual_path, actual);
    if (d.same_size) (void)render::WritePng(diff_path, d.visual);
  }
  EXPECT_TRUE(ok) << "differs from " << golden << ": same_size=" << d.same_size << " pixels_over=" << d.pixels_over
                  << " (allowed " << allowed << ") mean=" << d.mean_abs_diff << "\n  actual: " << actual_path
                  << "\n  diff:   " << diff_path;
}

}  // namespace edmc::studio

namespace edmc::studio {

// Calls f(top_left, bottom_right, clip) for every quad of the font atlas's texture in the last
// rendered frame: two triangles (v, v+1, v+2), (v, v+2, v+3), as ImGui writes glyphs and
// rectangles. Walking the indices by that pattern keeps step over triangles, lines and fringes
// that share the texture (a header's arrow is one triangle).
template <typename F>
void ForEachAtlasQuad(F f) {
  ImDrawData* data = ImGui::GetDrawData();
  ImFontAtlas* atlas = ImGui::GetIO().Fonts;
  for (int l = 0; data && l < data->CmdListsCount; ++l) {
    const ImDrawList* dl = data->CmdLists[l];
    int quad = 0;
    for (const ImDrawCmd& cmd : dl->CmdBuffer) {
      if (cmd.UserCallback || cmd.TextureId != atlas->TexID) continue;
      const ImDrawIdx* idx = &dl->IdxBuffer[int(cmd.IdxOffset)];
      for (unsigned k = 0; k + 3 <= cmd.ElemCount;) {
        const bool is_quad = k + 6 <= cmd.ElemCount && idx[k + 1] == idx[k] + 1 && idx[k + 2] == idx[k] + 2 &&
                             idx[k + 3] == idx[k] && idx[k + 4] == idx[k + 2] && idx[k + 5] == idx[k] + 3;
        if (!is_quad) {
          k += 3;
          continue;
        }
        f(dl->VtxBuffer[int(cmd.VtxOffset + idx[k])], dl->VtxBuffer[int(cmd.VtxOffset + idx[k + 2])], cmd.ClipRect, l, quad++);
        k += 6;
      }
    }
  }
}

// Text cut short sideways in the last rendered frame: a glyph whose quad the GPU clip rectangle
// crosses, or that ImGui trimmed on the CPU (its texture rectangle is part of a glyph's, as
// ImFont::RenderText leaves a glyph cut by a fine clip rectangle: buttons, table cells, the
// progress bar). Returns a description of the first few ("'G' at 120,40 cut at 124"), empty
// when all text fits. Vertical cuts are not counted: scrolled panels clip rows on purpose.
inline std::vector<std::string> CutText() {
  if (!ImGui::GetDrawData()) return {"no draw data"};
  std::vector<const ImFontGlyph*> glyphs;
  for (ImFont* f : ImGui::GetIO().Fonts->Fonts)
    for (const ImFontGlyph& g : f->Glyphs)
      if (g.Visible) glyphs.push_back(&g);
  // The glyph whose texture rectangle holds (u, v) on its top row, and whether u is its left edge.
  auto glyph_of = [&](float u, float v, bool* exact) -> const ImFontGlyph* {
    const ImFontGlyph* inside = nullptr;
    for (const ImFontGlyph* g : glyphs) {
      if (std::abs(g->V0 - v) > 1e-6f || u < g->U0 - 1e-6f || u > g->U1 + 1e-6f) continue;
      if (std::abs(g->U0 - u) < 1e-6f) return *exact = true, g;
      if (u < g->U1 - 1e-6f) inside = g;
    }
    *exact = false;
    return inside;
  };
  // Every glyph (to name the string a cut one belongs to), and the cut ones.
  struct Seen {
    int list, quad;
    float y;
    unsigned ch;
  };
  std::vector<Seen> all, cut;
  std::vector<ImVec4> cut_clip;
  ForEachAtlasQuad([&](const ImDrawVert& a, const ImDrawVert& c, const ImVec4& clip, int list, int quad) {
    bool exact = false;
    const ImFontGlyph* g = glyph_of(a.uv.x, a.uv.y, &exact);
    if (!g) return;
    all.push_back({list, quad, a.pos.y, g->Codepoint});
    if (c.pos.y <= clip.y || a.pos.y >= clip.w) return;  // scrolled away
    const bool trimmed = !exact || c.uv.x < g->U1 - 1e-6f;
    const bool outside = c.pos.x > clip.x + 0.5f && a.pos.x < clip.z - 0.5f && (a.pos.x < clip.x - 0.5f || c.pos.x > clip.z + 0.5f);
    if (trimmed || outside) cut.push_back(all.back()), cut_clip.push_back(clip);
  });
  std::vector<std::string> out;
  for (size_t i = 0; i < cut.size() && out.size() < 8; ++i) {
    std::string text;
    for (const Seen& s : all)
      if (s.list == cut[i].list && std::abs(s.quad - cut[i].quad) <= 24 && std::abs(s.y - cut[i].y) < 6) text += char(s.ch);
    char buf[200];
    std::snprintf(buf, sizeof buf, "'%c' of \"%s\" cut at x %.0f..%.0f (y %.0f)", char(cut[i].ch), text.c_str(), cut_clip[i].x,
                  cut_clip[i].z, cut[i].y);
    if (out.empty() || out.back() != buf) out.push_back(buf);
  }
  return out;
}

// Text drawn over other text in the last rendered frame: every glyph quad of the font atlas
// (from ImGui's draw data, clipped as the GPU clips it) that overlaps another glyph of a
// different string by more than a pixel each way. Returns a description of the first few
// overlaps ("'a' at 120,40 over 'b' ..."), empty when no text overlaps.
inline std::vector<std::string> OverlappingText() {
  struct Glyph {
    float x0, y0, x1, y1;
    int list, quad;
    unsigned ch;
  };
  std::vector<Glyph> glyphs;
  if (!ImGui::GetDrawData()) return {"no draw data"};
  // The top-left UV of every glyph of every font: a quad starting there is that glyph.
  std::map<std::pair<float, float>, unsigned> glyph_uv;
  for (ImFont* f : ImGui::GetIO().Fonts->Fonts)
    for (const ImFontGlyph& g : f->Glyphs)
      if (g.Visible) glyph_uv[{g.U0, g.V0}] = g.Codepoint;
  ForEachAtlasQuad([&](const ImDrawVert& a, const ImDrawVert& c, const ImVec4& clip, int list, int quad) {
    auto it = glyph_uv.find({a.uv.x, a.uv.y});
    if (it == glyph_uv.end()) return;
    Glyph g{std::max(a.pos.x, clip.x), std::max(a.pos.y, clip.y), std::min(c.pos.x, clip.z), std::min(c.pos.y, clip.w), list,
            quad, it->second};
    if (g.x1 - g.x0 > 1 && g.y1 - g.y0 > 1) glyphs.push_back(g);
  });
  std::vector<std::string> out;
  for (size_t i = 0; i < glyphs.size() && out.size() < 8; ++i)
    for (size_t j = i + 1; j < glyphs.size() && out.size() < 8; ++j) {
      const Glyph &p = glyphs[i], &q = glyphs[j];
      if (p.list == q.list && std::abs(p.quad - q.quad) <= 1) continue;  // neighbours in one string
      const float w = std::min(p.x1, q.x1) - std::max(p.x0, q.x0), h = std::min(p.y1, q.y1) - std::max(p.y0, q.y0);
      if (w > 1.5f && h > 1.5f) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "'%c' at %.0f,%.0f over '%c' at %.0f,%.0f", char(p.ch), p.x0, p.y0, char(q.ch), q.x0, q.y0);
        out.push_back(buf);
      }
    }
  return out;
}

}  // namespace edmc::studio
