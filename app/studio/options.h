// Command line of edmc-studio: what to open, how to run (window or headless), and the CLI's own
// encoder flags for --encode, so the studio accepts exactly what `edmc encode` accepts.
#pragma once

#include <string>
#include <string_view>

#include "codec/io/sequence.h"
#include "codec/settings.h"
#include "codec/core/status.h"

namespace edmc::studio {

enum class ViewId : int { kSource = 0, kDecoded = 1, kError = 2 };
inline constexpr int kViewCount = 3;
const char* ViewName(ViewId v);  // "source", "decoded", "error" (the --view values)

struct StudioOptions {
  std::string input;          // sequence (folder, pattern, mesh file) or .edm stream
  FrameRange range;           // --frames
  std::string source;         // --source: the source sequence of a .edm input (for the heatmap)
  bool headless = false;      // --headless: no window, render offscreen
  std::string screenshot;     // --screenshot FILE
  int view_only = -1;         // --view NAME: the screenshot shows one view (ViewId), -1 = window
  int frame = 0;              // --frame N: frame shown at start
  int width = 1600, height = 900;  // --size WxH
  bool encode = false;        // --encode: encode after opening
  bool sweep = false;         // --sweep: then run the rate-distortion sweep
  EncoderSettings settings;   // --gof, --nodes, --qp, --level, --intra, --rt
  std::string record_dir;     // --record DIR: PNG of every frame of one playback, then quit
  int quit_after = -1;        // --quit-after N: quit N frames after the startup jobs finish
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
