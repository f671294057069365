#include "app/studio/video.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <system_error>

namespace edmc::studio {

namespace fs = std::filesystem;

std::string FindProgram(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const fs::path p = fs::path(dir) / name;
    std::error_code ec;
    if (fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0) return p.string();
  }
  return "";
}

namespace {

class PngSink final : public FrameSink {
 public:
  explicit PngSink(std::string dir) : dir_(std::move(dir)) {}
  Status Write(const render::Image& frame) override {
    std::error_code ec;
    fs::create_directories(dir_, ec);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", count_);
    render::Status st = render::WritePng((fs::path(dir_) / name).string(), frame);
    if (!st) return IoError(st.error());
    ++count_;
    return Status::Ok();
  }
  Status Finish() override { return Status::Ok(); }
  std::string where() const override { return (fs::path(dir_) / "frame_%04d.png").string(); }
  int frames() const override { return count_; }

 private:
  std::string dir_;
  int count_ = 0;
};

// A path inside single quotes for /bin/sh, any quote in it closed, escaped and reopened.
std::string ShellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

class FfmpegSink final : public FrameSink {
 public:
  FfmpegSink(std::string ffmpeg, std::string path, int fps) : ffmpeg_(std::move(ffmpeg)), path_(std::move(path)), fps_(fps) {
    tmp_ = path_ + ".part";
  }
  ~FfmpegSink() override {
    if (pipe_) {  // abandoned: stop ffmpeg and leave no partial file
      pclose(pipe_);
      std::error_code ec;
      fs::remove(tmp_, ec);
    }
  }
  Status Write(const render::Image& frame) override {
    if (finished_) return InternalError("video already finished");
    if (!pipe_) {
      width_ = frame.width, height_ = frame.height;
      // Raw RGBA frames on stdin; H.264 in yuv420p (what players expect) needs even sizes.
      const std::string cmd = ShellQuoted(ffmpeg_) + " -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgba -s " +
                              std::to_string(width_) + "x" + std::to_string(height_) + " -r " + std::to_string(fps_) +
                              " -i - -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 -preset veryfast -crf 20"
                              " -pix_fmt yuv420p -movflags +faststart -f mp4 " + ShellQuoted(tmp_);
      // An ffmpeg that stops early must surface as an error of fwrite, not kill the studio.
      std::signal(SIGPIPE, SIG_IGN);
      pipe_ = popen(cmd.c_str(), "w");
      if (!pipe_) return IoError("cannot start " + ffmpeg_);
    }
    if (frame.width != width_ || frame.height != height_)
      return InternalError("video frames changed size (" + std::to_string(frame.width) + "x" +
                           std::to_string(frame.height) + ")");
    if (std::fwrite(frame.rgba.data(), 1, frame.rgba.size(), pipe_) != frame.rgba.size())
      return IoError("ffmpeg stopped reading (see its message above) while writing " + path_);
    ++count_;
    return Status::Ok();
  }
  Status Finish() override {
    if (finished_) return Status::Ok();
    finished_ = true;
    if (!pipe_) return IoError("no frames for " + path_);
    const int st = pclose(pipe_);
    pipe_ = nullptr;
    std::error_code ec;
    if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
      fs::remove(tmp_, ec);
      return IoError("ffmpeg failed writing " + path_);
    }
    fs::rename(tmp_, path_, ec);
    if (ec) return IoError("cannot move the video to " + path_ + ": " + ec.message());
    return Status::Ok();
  }
  std::string where() const override { return path_; }
  int frames() const override { return count_; }

 private:
  std::string ffmpeg_, path_, tmp_;
  int fps_ = 30, width_ = 0, height_ = 0, count_ = 0;
  FILE* pipe_ = nullptr;
  bool finished_ = false;
};

}  // namespace

std::unique_ptr<FrameSink> OpenPngSink(const std::string& dir) { return std::make_unique<PngSink>(dir); }

Expected<std::unique_ptr<FrameSink>> OpenFfmpegSink(const std::string& path, const std::string& ffmpeg, int fps) {
  std::error_code ec;
  const fs::path parent = fs::absolute(path, ec).parent_path();
  if (!fs::is_directory(parent, ec)) return IoError("cannot write " + path + ": no folder " + parent.string());
  return std::unique_ptr<FrameSink>(std::make_unique<FfmpegSink>(ffmpeg, path, fps));
}

Expected<std::unique_ptr<FrameSink>> OpenVideoSink(const std::string& path, int fps, std::string* note) {
  const std::string ffmpeg = FindProgram("ffmpeg");
  if (!ffmpeg.empty()) return OpenFfmpegSink(path, ffmpeg, fps);
  fs::path dir(path);
  dir.replace_extension();
  const std::string frames = dir.string() + "_frames";
  if (note) *note = "ffmpeg is not installed (Debian: apt-get install ffmpeg): writing PNG frames to " + frames;
  return OpenPngSink(frames);
}

VideoPlan VideoPlan::Make(int sequence_frames, bool turntable, int fps, float turn_seconds, float start_yaw,
                          double min_seconds) {
  VideoPlan p;
  p.sequence_frames = std::max(1, sequence_frames);
  p.turntable = turntable;
  p.start_yaw = start_yaw;
  if (turntable) {
    p.total = std::max(p.sequence_frames, int(std::lround(double(turn_seconds) * fps)));
    return p;
  }
  // A short capture would flash by (10 frames: 0.33 s at 30 fps): hold each frame (playing no
  // slower than 10 frames a second), then loop whole passes until it lasts min_seconds.
  const int wanted = int(std::ceil(std::max(0.0, min_seconds) * fps - 1e-9));
  p.hold = std::clamp((wanted + p.sequence_frames - 1) / p.sequence_frames, 1, std::max(1, fps / 10));
  const int pass = p.sequence_frames * p.hold;
  p.loops = std::max(1, (wanted + pass - 1) / pass);
  p.total = pass * p.loops;
  return p;
}

float VideoPlan::YawAt(int i) const {
  return turntable && total > 0 ? start_yaw + 2 * std::numbers::pi_v<float> * float(i) / float(total) : start_yaw;
}

}  // namespace edmc::studio
