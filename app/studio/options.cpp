#include "app/studio/options.h"

#include <charconv>

#include "app/common/args.h"
#include "app/common/encoder_flags.h"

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
      {"--frame", "", "N", "frame shown at start (default 0)"},
      {"--size", "", "WxH", "window or headless size (default 1600x900)"},
      {"--frames", "", "A:B[:STEP]", "load only these positions of the sorted frame list"},
      {"--source", "", "SEQ", "source sequence of a .edm input, for the error heatmap and RMSE"},
      {"--encode", "", "", "encode after opening, with the encoder flags below"},
      {"--sweep", "", "", "then run the rate-distortion sweep (node counts and all-intra)"},
      {"--record", "", "DIR", "write DIR/frame_0000.png ... of one playback, then quit"},
      {"--quit-after", "", "N", "quit N frames after opening (and --encode) finished (tests)"},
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
  return UsageError("--view must be source, decoded or error (got '" + name + "')");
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
  EDMC_ASSIGN_OR_RETURN(o->frame, args.GetInt("--frame", 0));
  if (o->frame < 0) return UsageError("--frame must be >= 0");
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
  return cli::ApplyEncoderFlags(args, &o->settings);
}

}  // namespace

const char* ViewName(ViewId v) {
  switch (v) {
    case ViewId::kSource: return "source";
    case ViewId::kDecoded: return "decoded";
    case ViewId::kError: return "error";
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
  if (options.input.empty()) options.input = DefaultSequence();
  return options;
}

std::string StudioHelpText() { return Rename(cli::HelpText(StudioSpec(1))); }

}  // namespace edmc::studio
