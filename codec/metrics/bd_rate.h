// Bjontegaard delta rate and delta quality between two rate-distortion curves (method.md 8).
//
// G. Bjontegaard, "Calculation of average PSNR differences between RD-curves", VCEG-M33, 2001:
// log10(rate) is interpolated as a function of quality on each curve, both are integrated over
// the quality interval the curves share, and the mean gap d gives BD-rate = (10^d - 1) * 100 %;
// BD-PSNR swaps the axes (quality over log10 rate, on the shared log-rate interval).
// Interpolation (BdMethod):
//  - kPchip (default): piecewise cubic Hermite with shape-preserving slopes (Fritsch-Carlson,
//    the weighted-harmonic-mean form of Fritsch & Butland and Moler's pchip; three-point ends),
//    as in the Excel sheets of the JCT-VC and JVET common test conditions (JCTVC-L1100,
//    JVET-T2010) that replaced the single cubic after VCEG-AI11 showed its overshoots;
//    integrated exactly;
//  - kCubic: VCEG-M33's least-squares cubic polynomial through all points.
// Both curves must have at least 4 points with quality rising strictly with rate.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "codec/core/status.h"

namespace edmc {

struct RdPoint {
  double rate = 0;     // > 0, any unit (the same for both curves)
  double quality = 0;  // dB, higher is better
};

enum class BdMethod { kPchip, kCubic };

// Each delta exists when the curves share its interval: a codec whose whole curve lies at lower
// rates than the other's can still be compared at equal quality (BD-rate), not at equal rate.
struct BdResult {
  std::optional<double> rate_percent;   // test against anchor at equal quality; negative = fewer bits
  std::optional<double> quality_delta;  // test minus anchor at equal rate (dB)
  double quality_lo = 0, quality_hi = 0;  // the shared quality interval BD-rate averages over
  double rate_lo = 0, rate_hi = 0;        // the shared rate interval BD-PSNR averages over
  std::string rate_missing, quality_missing;  // why a delta is absent
};

inline constexpr size_t kMinBdPoints = 4;

// kBadInput for fewer than kMinBdPoints points, a non-positive or non-finite rate, a curve whose
// quality does not rise strictly with its rate, or curves that share neither interval.
Expected<BdResult> Bjontegaard(const std::vector<RdPoint>& anchor, const std::vector<RdPoint>& test,
                               BdMethod method = BdMethod::kPchip);

// A piecewise cubic Hermite interpolant through (x[i], y[i]), x strictly increasing, with pchip
// slopes; exposed for its tests.
class Pchip {
 public:
  Pchip(std::vector<double> x, std::vector<double> y);
  double operator()(double x) const;
  double Integral(double a, double b) const;  // of the interpolant over [a, b] within [x0, xn]
  const std::vector<double>& slopes() const { return d_; }

 private:
  std::vector<double> x_, y_, d_;
};

}  // namespace edmc
