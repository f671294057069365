#include "app/studio/options.h"

#include <charconv>
#include <cstdlib>
#include <vector>

#include "app/common/args.h"
#include "app/common/encoder_flags.h"
#include "app/studio/model.h"
#include "render/colormap.h"

namespace edmc::studio {

namespace {

cli::CommandSpec StudioSpec(size_t positionals) {
  cli::CommandSpec spec;
  spec.name = "studio";
  spec.synopsis = "[SEQUENCE_OR_EDM] [options]";
  spec.description =
      "Shows a dynamic mesh sequence beside its reconstruction and the error heatmap, and encodes\n"
      "it with the settings of the encoder panel. Without an argument it opens the bundled\n"
      "CesiumMan sequence. Without a display it runs headless (see --headless).";
  spec.positionals = positionals;
  spec.flags = {
      {"--headless", "", "", "render offscreen (EGL), no window; with --screenshot writes the UI as PNG"},
      {"--screenshot", "", "FILE", "write a PNG of the window once loading (and --encode) finished"},
      {"--view", "", "NAME", "with --screenshot: only one view (source, decoded or error)"},
      {"--frame", "", "N|worst", "frame shown at start (default 0); worst: the frame with the largest error"},
      {"--focus", "", "worst|region", "turn the camera to the frame's worst point (either direction) or its worst region"},
      {"--size", "", "WxH", "window or headless size (default 1600x900)"},
      {"--frames", "", "A:B[:STEP]", "load only these positions of the sorted frame list"},
      {"--source", "", "SEQ", "source sequence of a .edm input, for the error heatmap and RMSE"},
      {"--encode", "", "", "encode after opening, with the encoder flags below"},
      {"--sweep", "", "", "then run the rate-distortion sweep (node counts and all-intra)"},
      {"--record", "", "DIR", "write DIR/frame_0000.png ... of one playback, then quit"},
      {"--quit-after", "", "N", "quit N frames after opening (and --encode) finished (tests)"},
      {"--compare", "", "A.edm B.edm", "open two streams of one sequence as an A/B pair (SEQ or --source: their source)"},
      {"--video", "", "FILE.mp4", "export playback as MP4 through ffmpeg (PNG frames if ffmpeg is missing), then quit"},
      {"--turntable", "", "", "turn the camera around the person (with --video: one whole turn)"},
      {"--fps", "", "N", "frame rate of --video (default 30; one sequence frame per video frame)"},
      {"--present", "", "", "presentation layout: views and a caption (bpvf, ratio to Draco, RMSE)"},
      {"--camera", "", "NAME", "start from a camera preset: front, side, top or three-quarter"},
      {"--colormap", "", "NAME", "heatmap colours: turbo, viridis or coolwarm (diverging: signed error)"},
      {"--lock", "", "F", "lock the heatmap top at F x bbox diagonal (e.g. 0.001 or 0.1%)"},
      {"--nodes-csv", "", "FILE", "write the shown frame's key nodes (vertex, position, region, ADMM cost) as CSV"},
      {"--diff", "", "", "with two runs compared: the second heatmap shows A's error minus B's (blue: A better)"},
      {"--compare-draco", "", "", "then encode Draco all-intra at equal quality (the qp whose RMSE is nearest A's) and compare"},
      {"--draco-match", "", "quality|rate", "how --compare-draco pairs Draco: equal quality (default) or equal rate"},
      {"--report", "", "FILE.json", "with --screenshot: write what the picture shows (frame, scale, caption, pairing, winners) as JSON"},
      {"--error", "", "SIDE", "heatmap direction: decoded (decoded->source on M'_t), source (source->decoded on M_t,\n"
                              "missing surface) or both (default, side by side)"},
      {"--min-seconds", "", "S", "a playback --video lasts at least S seconds: short captures slow to 10 fps and loop (default 3)"},
      {"--sweep-fixed", "", "", "the sweep's node-count points with fixed GoFs (no I/P decision, no safety net)"},
      {"--face-origin", "", "", "colour the decoded faces by origin (refined, patch) and draw the frame's deleted faces (U)"},
  };
  for (const cli::FlagSpec& f : cli::EncoderFlagSpecs()) spec.flags.push_back(f);
  return spec;
}

// The shared parser names the program "edmc <command>"; the studio is its own program.
std::string Rename(std::string text) {
  const std::string from = "edmc studio", to = "edmc-studio";
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

Status ParseViewName(const std::string& name, int* view) {
  for (int v = 0; v < kViewCount; ++v)
    if (name == ViewName(ViewId(v))) {
      *view = v;
      return Status::Ok();
    }
  return UsageError("--view must be source, decoded, error, decoded-b or error-b (got '" + name + "')");
}

template <typename Enum, int N>
Status ParseName(const std::string& flag, const std::string& name, const char* (*name_of)(Enum), int* out) {
  std::string all;
  for (int v = 0; v < N; ++v) {
    if (name == name_of(Enum(v))) {
      *out = v;
      return Status::Ok();
    }
    all += std::string(v ? ", " : "") + name_of(Enum(v));
  }
  return UsageError(flag + " must be one of " + all + " (got '" + name + "')");
}

const char* MapName(render::Colormap m) { return render::ColormapName(m); }

// "0.001" or "0.1%": a fraction of the bbox diagonal in (0, 1].
Status ParseFraction(const std::string& text, double* out) {
  std::string t = text;
  const bool percent = !t.empty() && t.back() == '%';
  if (percent) t.pop_back();
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size() || !(v > 0)) return UsageError("--lock expects a positive fraction, e.g. 0.001 or 0.1% (got '" + text + "')");
  *out = percent ? v / 100 : v;
  if (*out > 1) return UsageError("--lock is a fraction of the bbox diagonal, at most 1 (got '" + text + "')");
  return Status::Ok();
}

Status ReadOptions(const cli::Args& args, StudioOptions* o) {
  o->help = args.help;
  if (!args.positionals().empty()) o->input = args.positionals()[0];
  o->headless = args.has("--headless");
  o->encode = args.has("--encode");
  o->sweep = args.has("--sweep");
  o->screenshot = args.get("--screenshot");
  o->record_dir = args.get("--record");
  o->source = args.get("--source");
  o->nodes_csv = args.get("--nodes-csv");
  if (args.get("--frame") == "worst") {
    o->frame_worst = true;
  } else {
    EDMC_ASSIGN_OR_RETURN(o->frame, args.GetInt("--frame", 0));
    o->frame_given = args.has("--frame");
    if (o->frame < 0) return UsageError("--frame must be >= 0 or worst");
  }
  o->focus = args.get("--focus");
  if (!o->focus.empty() && o->focus != "worst" && o->focus != "region")
    return UsageError("--focus must be worst or region (got '" + o->focus + "')");
  o->diff = args.has("--diff");
  o->compare_draco = args.has("--compare-draco");
  o->report = args.get("--report");
  if (args.has("--draco-match")) {
    const std::string v = args.get("--draco-match");
    if (v != "quality" && v != "rate") return UsageError("--draco-match must be quality or rate (got '" + v + "')");
    o->draco_rate = v == "rate";
  }
  o->sweep_fixed = args.has("--sweep-fixed");
  o->face_origin = args.has("--face-origin");
  if (args.has("--error"))
    EDMC_RETURN_IF_ERROR((ParseName<ErrorSide, 3>("--error", args.get("--error"), ErrorSideName, &o->error_side)));
  if (args.has("--min-seconds")) {
    char* end = nullptr;
    const std::string v = args.get("--min-seconds");
    o->min_seconds = std::strtod(v.c_str(), &end);
    if (v.empty() || end != v.c_str() + v.size() || !(o->min_seconds >= 0) || o->min_seconds > 600)
      return UsageError("--min-seconds expects 0..600 seconds (got '" + v + "')");
  }
  EDMC_ASSIGN_OR_RETURN(o->quit_after, args.GetInt("--quit-after", -1));
  if (args.has("--quit-after") && o->quit_after < 0) return UsageError("--quit-after must be >= 0");
  if (args.has("--size")) EDMC_RETURN_IF_ERROR(ParseSize(args.get("--size"), &o->width, &o->height));
  if (args.has("--frames")) {
    EDMC_ASSIGN_OR_RETURN(o->range, ParseFrameRange(args.get("--frames")));
  }
  if (args.has("--view")) {
    EDMC_RETURN_IF_ERROR(ParseViewName(args.get("--view"), &o->view_only));
    if (o->screenshot.empty()) return UsageError("--view needs --screenshot");
  }
  o->video = args.get("--video");
  o->turntable = args.has("--turntable");
  o->present = args.has("--present");
  EDMC_ASSIGN_OR_RETURN(o->fps, args.GetInt("--fps", 30));
  if (o->fps < 1 || o->fps > 120) return UsageError("--fps must be 1..120");
  if (args.has("--camera"))
    EDMC_RETURN_IF_ERROR((ParseName<CameraPreset, 4>("--camera", args.get("--camera"), CameraPresetName, &o->camera)));
  if (args.has("--colormap"))
    EDMC_RETURN_IF_ERROR(
        (ParseName<render::Colormap, render::kColormapCount>("--colormap", args.get("--colormap"), MapName, &o->colormap)));
  if (args.has("--lock")) EDMC_RETURN_IF_ERROR(ParseFraction(args.get("--lock"), &o->lock));
  return cli::ApplyEncoderFlags(args, &o->settings);
}

}  // namespace

const char* ViewName(ViewId v) {
  switch (v) {
    case ViewId::kSource: return "source";
    case ViewId::kDecoded: return "decoded";
    case ViewId::kError: return "error";
    case ViewId::kDecodedB: return "decoded-b";
    case ViewId::kErrorB: return "error-b";
  }
  return "?";
}

const char* CameraPresetName(CameraPreset p) {
  switch (p) {
    case CameraPreset::kFront: return "front";
    case CameraPreset::kSide: return "side";
    case CameraPreset::kTop: return "top";
    case CameraPreset::kThreeQuarter: return "three-quarter";
  }
  return "?";
}

std::string DefaultSequence() { return EDMC_DEFAULT_SEQUENCE; }

Status ParseSize(std::string_view text, int* width, int* height) {
  const size_t x = text.find('x');
  auto number = [](std::string_view s, int* v) {
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *v);
    return ec == std::errc() && end == s.data() + s.size() && *v >= 64 && *v <= 16384;
  };
  if (x == std::string_view::npos || !number(text.substr(0, x), width) || !number(text.substr(x + 1), height))
    return UsageError("--size expects WxH with each side 64..16384, e.g. 1600x900 (got '" + std::string(text) + "')");
  return Status::Ok();
}

Expected<StudioOptions> ParseStudioOptions(int argc, char** argv) {
  // --compare takes two values, which the shared parser cannot: take them out first.
  std::vector<char*> rest;
  std::string compare_a, compare_b;
  for (int i = 0; i < argc; ++i) {
    if (std::string(argv[i]) != "--compare") {
      rest.push_back(argv[i]);
      continue;
    }
    if (i + 2 >= argc || argv[i + 1][0] == '-' || argv[i + 2][0] == '-')
      return UsageError("--compare expects two streams: --compare A.edm B.edm");
    compare_a = argv[i + 1], compare_b = argv[i + 2];
    i += 2;
  }
  argc = int(rest.size());
  argv = rest.data();
  // The input is optional, and the shared parser wants an exact count: try one, then none.
  Expected<cli::Args> args = cli::ParseArgs(StudioSpec(1), argc, argv);
  if (!args.ok()) {
    Expected<cli::Args> without = cli::ParseArgs(StudioSpec(0), argc, argv);
    if (!without.ok()) return UsageError(Rename(args.status().message()));
    args = std::move(without);
  }
  StudioOptions options;
  Status read = ReadOptions(*args, &options);
  if (!read.ok()) return UsageError(Rename(read.message()));
  if (options.diff && compare_a.empty() && !options.compare_draco)
    return UsageError("--diff needs two runs: --compare A.edm B.edm or --encode --compare-draco");
  if (!compare_a.empty()) {
    // SEQ --compare A B: SEQ is their source (as --source would say).
    if (!options.input.empty() && !options.source.empty())
      return UsageError("--compare: give the source once, as SEQ or as --source");
    if (options.source.empty()) options.source = options.input;
    options.input.clear();
    options.compare_a = compare_a;
    options.compare_b = compare_b;
    return options;
  }
  if (options.input.empty()) options.input = DefaultSequence();
  return options;
}

std::string StudioHelpText() { return Rename(cli::HelpText(StudioSpec(1))); }

}  // namespace edmc::studio
