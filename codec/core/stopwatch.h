// Wall-clock laps for the encoder's time per stage (EncodedFrame::stages, edmc-bench speed).
#pragma once

#include <chrono>

namespace edmc {

class Stopwatch {
 public:
  // Seconds since construction or the previous Lap.
  double Lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - t0_).count();
    t0_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

// Adds the seconds of its scope to *to, however the scope is left (continue, early return).
class ScopedCharge {
 public:
  explicit ScopedCharge(double* to) : to_(to) {}
  ScopedCharge(const ScopedCharge&) = delete;
  ScopedCharge& operator=(const ScopedCharge&) = delete;
  ~ScopedCharge() { *to_ += watch_.Lap(); }

 private:
  double* to_;
  Stopwatch watch_;
};

}  // namespace edmc
