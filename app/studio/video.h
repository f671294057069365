// Where recorded frames go: an MP4 through the `ffmpeg` program (Debian package ffmpeg) when it
// is installed, else numbered PNG files. The studio writes the window frame by frame; nothing
// here knows about GL or ImGui.
#pragma once

#include <algorithm>
#include <memory>
#include <string>

#include "codec/core/status.h"
#include "render/image_io.h"

namespace edmc::studio {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // One frame; all frames have the size of the first.
  virtual Status Write(const render::Image& frame) = 0;
  // Closes the output (an MP4 is renamed into place only now, complete). Idempotent.
  virtual Status Finish() = 0;
  // What is being written, for messages: "out.mp4" or "out_frames/frame_%04d.png".
  virtual std::string where() const = 0;
  virtual int frames() const = 0;
};

// The full path of an executable found on PATH, or "" if none.
std::string FindProgram(const std::string& name);

// PNG files dir/frame_0000.png ... (the folder is created).
std::unique_ptr<FrameSink> OpenPngSink(const std::string& dir);
// An H.264 MP4 at `fps` frames per second, through ffmpeg (odd sizes are padded to even ones,
// as yuv420p needs). kIoError if ffmpeg does not start; a partial file never replaces `path`.
Expected<std::unique_ptr<FrameSink>> OpenFfmpegSink(const std::string& path, const std::string& ffmpeg, int fps);
// The MP4 when ffmpeg is on PATH; else PNG frames in `path` minus its extension + "_frames",
// and `note` says so.
Expected<std::unique_ptr<FrameSink>> OpenVideoSink(const std::string& path, int fps, std::string* note);

// What one recorded frame shows: which sequence frame, and (turntable) the camera's yaw.
struct VideoPlan {
  int total = 0;          // frames to write
  int sequence_frames = 0;
  bool turntable = false;
  float start_yaw = 0;
  int hold = 1;           // playback: video frames per sequence frame
  int loops = 1;          // playback: whole passes of the sequence
  // Playback: every sequence frame, held for `hold` video frames (a capture too short for
  // `min_seconds` plays slower, down to 10 frames a second) and looped until the video lasts
  // min_seconds. Turntable: one whole turn of `turn_seconds` at `fps` (at least one pass of the
  // sequence), the sequence looping meanwhile.
  static VideoPlan Make(int sequence_frames, bool turntable, int fps, float turn_seconds, float start_yaw,
                        double min_seconds = 0);
  int FrameAt(int i) const { return sequence_frames > 0 ? (i / std::max(1, hold)) % sequence_frames : 0; }
  float YawAt(int i) const;
};

}  // namespace edmc::studio
