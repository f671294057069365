// Command line of edmc-studio: what to open, how to run (window or headless), and the CLI's own
// encoder flags for --encode, so the studio accepts exactly what `edmc encode` accepts.
#pragma once

#include <string>
#include <string_view>

#include "codec/io/sequence.h"
#include "codec/settings.h"
#include "codec/core/status.h"

namespace edmc::studio {

// The images the scene draws. B ones show run B while two runs are compared side by side.
enum class ViewId : int { kSource = 0, kDecoded = 1, kError = 2, kDecodedB = 3, kErrorB = 4 };
inline constexpr int kViewCount = 5;
// "source", "decoded", "error", "decoded-b", "error-b" (the --view values)
const char* ViewName(ViewId v);

// Where the camera looks from, relative to the way the person faces (camera_home.h).
enum class CameraPreset : int { kFront = 0, kSide = 1, kTop = 2, kThreeQuarter = 3 };
const char* CameraPresetName(CameraPreset p);  // "front", "side", "top", "three-quarter"

struct StudioOptions {
  std::string input;          // sequence (folder, pattern, mesh file) or .edm stream
  FrameRange range;           // --frames
  std::string source;         // --source: the source sequence of a .edm input (for the heatmap)
  bool headless = false;      // --headless: no window, render offscreen
  std::string screenshot;     // --screenshot FILE
  int view_only = -1;         // --view NAME: the screenshot shows one view (ViewId), -1 = window
  int frame = 0;              // --frame N: frame shown at start
  bool frame_given = false;   // --frame N was given (it wins over a comparison's worst P-frame)
  bool frame_worst = false;   // --frame worst: the worst frame of the sequence (after the startup jobs)
  std::string focus;          // --focus worst|region: the camera on the worst point / the worst region
  int width = 1600, height = 900;  // --size WxH
  bool encode = false;        // --encode: encode after opening
  bool sweep = false;         // --sweep: then run the rate-distortion sweep
  EncoderSettings settings;   // --gof, --nodes, --qp, --level, --intra, --rt
  std::string record_dir;     // --record DIR: PNG of every frame of one playback, then quit
  int quit_after = -1;        // --quit-after N: quit N frames after the startup jobs finish
  std::string compare_a, compare_b;  // --compare A.edm B.edm: open two streams as an A/B pair
  std::string video;          // --video FILE.mp4: export playback (ffmpeg; PNG frames without it)
  bool turntable = false;     // --turntable: the camera turns (with --video: one whole turn)
  int fps = 30;               // --fps N: the video's frame rate (one sequence frame per video frame)
  bool present = false;       // --present: the presentation layout
  int camera = -1;            // --camera NAME: a CameraPreset to start from, -1: home
  int colormap = -1;          // --colormap NAME: render::Colormap, -1: default
  double lock = 0;            // --lock F: lock the heatmap top at F x bbox diagonal (0: not given)
  std::string nodes_csv;      // --nodes-csv FILE: the shown frame's key nodes (position, cost) as CSV
  bool diff = false;          // --diff: comparing, the second heatmap shows A - B
  bool compare_draco = false; // --compare-draco: then Draco all-intra at A's quality, compared with A
  bool draco_rate = false;    // --draco-match rate: the Draco demo at A's rate instead
  std::string report;         // --report FILE.json: what the screenshot shows (report.h)
  int error_side = -1;        // --error decoded|source|both: the heatmap's direction (ErrorSide)
  double min_seconds = 3;     // --min-seconds S: a playback video lasts at least this long
  bool sweep_fixed = false;   // --sweep-fixed: the sweep's points with fixed GoFs
  bool face_origin = false;   // --face-origin: the decoded view's faces by origin (U)
  bool help = false;
};

// The bundled CesiumMan sequence (assets/cesiumman), opened when no input is given.
std::string DefaultSequence();

// argv without the program name. kUsage (message names the flag) on unknown flags, missing or
// malformed values, more than one input, or invalid encoder settings.
Expected<StudioOptions> ParseStudioOptions(int argc, char** argv);
std::string StudioHelpText();

// "1600x900" -> 1600, 900 (each 64..16384).
Status ParseSize(std::string_view text, int* width, int* height);

}  // namespace edmc::studio
