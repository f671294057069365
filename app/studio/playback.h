// Timeline state and its rules: play at fps * speed, loop or stop at the end, step, seek.
// Plain logic without ImGui, so the timeline panel and the keys share it and tests can drive it.
#pragma once

namespace edmc::studio {

struct Playback {
  int frame = 0;
  bool playing = false;
  bool loop = true;
  float speed = 1.0f;   // multiplies fps; 0.05 .. 8
  float fps = 30.0f;    // the sequences carry no frame rate; captures are usually 30 fps
  double carry = 0;     // seconds not yet turned into whole frames
};

inline constexpr float kMinSpeed = 0.05f, kMaxSpeed = 8.0f;

// Moves on by dt seconds of wall time. At the last frame it wraps to 0 when looping, else
// stops there. Does nothing when paused or for fewer than two frames. Returns true if the
// frame changed.
bool AdvancePlayback(Playback& p, double dt, int frame_count);
// Steps by delta frames (clamped to the sequence), pausing playback.
void StepFrame(Playback& p, int delta, int frame_count);
// Jumps to a frame (clamped), keeping play/pause.
void SeekFrame(Playback& p, int frame, int frame_count);
// Space: play/pause. Starting at the last frame without loop restarts from 0.
void TogglePlay(Playback& p, int frame_count);
// Speed times factor, clamped.
void ScaleSpeed(Playback& p, float factor);

}  // namespace edmc::studio
