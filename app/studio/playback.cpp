#include "app/studio/playback.h"

#include <algorithm>
#include <cmath>

namespace edmc::studio {

namespace {
int Clamp(int frame, int count) { return count <= 0 ? 0 : std::clamp(frame, 0, count - 1); }
}  // namespace

bool AdvancePlayback(Playback& p, double dt, int frame_count) {
  p.frame = Clamp(p.frame, frame_count);
  if (!p.playing || frame_count < 2 || !(dt > 0)) return false;
  p.carry += dt * double(p.fps) * double(p.speed);
  const double whole = std::floor(p.carry);
  if (whole < 1) return false;
  p.carry -= whole;
  const int before = p.frame;
  // Wrap in 64 bits: a long stall (dt of minutes) must not overflow.
  const long long next = (long long)p.frame + (long long)whole;
  if (next < frame_count) {
    p.frame = int(next);
  } else if (p.loop) {
    p.frame = int(next % frame_count);
  } else {
    p.frame = frame_count - 1;
    p.playing = false;
    p.carry = 0;
  }
  return p.frame != before;
}

void StepFrame(Playback& p, int delta, int frame_count) {
  p.playing = false;
  p.carry = 0;
  p.frame = Clamp(p.frame + delta, frame_count);
}

void SeekFrame(Playback& p, int frame, int frame_count) {
  p.frame = Clamp(frame, frame_count);
  p.carry = 0;
}

void TogglePlay(Playback& p, int frame_count) {
  if (!p.playing && !p.loop && p.frame >= frame_count - 1) p.frame = 0;
  p.playing = !p.playing;
  p.carry = 0;
}

void ScaleSpeed(Playback& p, float factor) { p.speed = std::clamp(p.speed * factor, kMinSpeed, kMaxSpeed); }

}  // namespace edmc::studio
