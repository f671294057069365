// One free function per panel (Tracy's lesson: no god class). Each draws its ImGui window at the
// place the Layout gives, edits the Model in place, and records what it wants done (open, encode,
// screenshot...) in UiRequests, which the app carries out after the frame.
#pragma once

#include <string>
#include <vector>

#include <imgui.h>

#include "app/studio/frame_queries.h"
#include "app/studio/model.h"
#include "app/studio/scene.h"
#include "app/studio/ui/layout.h"
#include "app/studio/worker.h"

namespace edmc::studio {

struct UiRequests {
  std::string open;            // a path to open
  bool encode = false;
  bool rd_sweep = false;
  bool cancel = false;
  bool screenshot = false;     // PNG of the window
  int view_screenshot = -1;    // PNG of one view (ViewId)
  bool record = false;         // PNG sequence of one playback
  bool video = false;          // MP4 of one playback (PNG frames without ffmpeg)
  bool turntable_video = false;  // MP4 of one whole turn of the camera
  bool export_runs = false;    // the run list as CSV
  bool export_nodes = false;   // the shown frame's key nodes as CSV (frame_queries.h NodesCsv)
  bool draco_reference = false;  // encode Draco all-intra at A's qp (the caption's ratio)
  bool equal_rate_draco = false; // encode Draco all-intra at A's rate and compare the pair
  bool equal_quality_draco = false; // the same at A's quality (RMSE)
  bool fixed_rerun = false;      // re-encode A's and B's settings with fixed GoFs, compare them
  bool quit = false;
};

struct PanelContext {
  Model& model;
  const Worker& worker;
  const Scene& scene;
  const Layout& layout;
  UiRequests& requests;
};

void DrawMenuBar(PanelContext& c);           // panel_menu.cpp
void DrawSidebar(PanelContext& c);           // panel_sidebar.cpp: the sections below, scrolled
void DrawEncoderPanel(PanelContext& c);      // panel_encoder.cpp
void DrawDisplayPanel(PanelContext& c);      // panel_display.cpp
void DrawNodePanel(PanelContext& c);         // panel_node.cpp
void DrawRunsPanel(PanelContext& c);         // panel_runs.cpp: the run list, A/B, CSV
void DrawDriftPanel(PanelContext& c);        // panel_drift.cpp: per-region errors, worst frame
// panel_drift.cpp: comparing, which run wins where in this frame, in the view area
// (layout.versus), drawn inside the source column's window.
void DrawVersusPanel(PanelContext& c);
void DrawCaption(PanelContext& c);           // panel_caption.cpp: the presentation caption
void DrawStatsPanel(PanelContext& c);        // panel_stats.cpp
void DrawViewsPanel(PanelContext& c);        // panel_views.cpp: three images, camera, picking
// panel_legend.cpp: in the error view's footer, or (overlay) as a strip over its image.
void DrawHeatLegend(PanelContext& c, const Rect& area, bool overlay);
// panel_legend.cpp: the A - B view's diverging bar (blue: A better, red: B better), its range.
void DrawDiffLegend(PanelContext& c, const Rect& area, bool overlay);
// panel_legend.cpp: the node-cost colour bar (cheapest to dearest, log scale) at x, y on one
// line of `width`; returns the x after it (x itself when there are no costs).
float DrawNodeCostLegend(ImDrawList* d, float x, float y, float width, const std::vector<double>& costs);
// panel_legend.cpp: the face-origin colours (reference, refined, patch, deleted) with the
// frame's face counts when there is room, at x, y on one line of `width`; returns the x after it.
float DrawOriginLegend(ImDrawList* d, float x, float y, float width, const FaceOriginCounts& counts);
void DrawTimelinePanel(PanelContext& c);     // panel_timeline.cpp
void DrawDriftPlot(PanelContext& c);         // panel_plots.cpp: error per frame
void DrawBitsPlot(PanelContext& c);          // panel_plots.cpp
void DrawRdPanel(PanelContext& c);           // panel_rd.cpp
void DrawHelpOverlay(PanelContext& c);       // panel_help.cpp
void DrawFileBrowser(PanelContext& c);       // panel_browser.cpp
// The browser's Go on the path typed (model.browser.typed): list a folder, open a file or a
// pattern (the list moving to its folder), or show an error and put the field back in step.
void BrowserGo(PanelContext& c);

// The keys of the help overlay, handled once per frame by the app (not while typing).
void HandleShortcuts(PanelContext& c);       // panel_help.cpp

// Drift actions shared by the panel and the keys (panel_drift.cpp): the worst frame of the
// sequence (or of the current GoF), and the next region in order of decreasing error.
void GoToWorstFrame(Model& m, bool gof_only);
void SelectNextWorseRegion(Model& m);

// Camera presets and the turntable (panel_menu.cpp), relative to the way the person faces.
void ApplyCameraPreset(Model& m, CameraPreset preset);

// The first of `longest_first` that fits in `width` pixels (else the last).
std::string FitText(const std::vector<std::string>& longest_first, float width);

// SameLine, or a new line when the next item (`width` pixels) would not fit beside.
void SameLineIfFits(float width);
// The width of ImGui::Checkbox(label).
float CheckboxWidth(const char* label);

// Inside a scrolling child (a table with ScrollY): the mouse wheel it could not use, being at
// the end of its scroll that way (0 if none). ImGui gives the wheel to the hovered child even
// then, and the sidebar around it stopped scrolling halfway.
float UnusedWheel();
// After the child: scrolls the current window by that wheel, as ImGui would have.
void ScrollByWheel(float wheel);

// Fixed-place window helper: no move, resize, collapse or saved state.
bool BeginFixedWindow(const char* name, const Rect& r, int extra_flags = 0);

}  // namespace edmc::studio
