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
//  - kCubic: VCEG-M33's least-squares cubic polynomial through all points;
//  - kAkima: piecewise cubic Hermite with Akima's slopes (H. Akima, J. ACM 17(4), 1970: the
//    weighted mean of the neighbouring secants, weights |differences of the secants beyond|,
//    two secants extrapolated linearly past each end), as scipy's Akima1DInterpolator and the
//    FAU-LMS bjontegaard package's 'akima'; integrated exactly. Follows local data without
//    pchip's monotone clamping.
// Both curves must have at least 4 points with quality rising strictly with rate.
//
// A delta averages over the interval the curves share; when that is a small part of either
// curve's own interval (less than kMinBdOverlap, the JCT-VC/JVET sheets' rule of thumb), the
// delta extrapolates one curve's shape over little data: BdResult states the overlap and
// `warning` says so.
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

enum class BdMethod { kPchip, kCubic, kAkima };

// Each delta exists when the curves share its interval: a codec whose whole curve lies at lower
// rates than the other's can still be compared at equal quality (BD-rate), not at equal rate.
struct BdResult {
  std::optional<double> rate_percent;   // test against anchor at equal quality; negative = fewer bits
  std::optional<double> quality_delta;  // test minus anchor at equal rate (dB)
  double quality_lo = 0, quality_hi = 0;  // the shared quality interval BD-rate averages over
  double rate_lo = 0, rate_hi = 0;        // the shared rate interval BD-PSNR averages over
  std::string rate_missing, quality_missing;  // why a delta is absent
  // The shared interval's length over the longer of the two curves' own (quality in dB; rate in
  // log10): 1 when the curves cover the same interval, 0 when they share none.
  double quality_overlap = 0, rate_overlap = 0;
  std::string warning;  // non-empty when an existing delta's overlap is under kMinBdOverlap
};

inline constexpr size_t kMinBdPoints = 4;
inline constexpr double kMinBdOverlap = 0.75;

// kBadInput for fewer than kMinBdPoints points, a non-positive or non-finite rate, a curve whose
// quality does not rise strictly with its rate, or curves that share neither interval.
Expected<BdResult> Bjontegaard(const std::vector<RdPoint>& anchor, const std::vector<RdPoint>& test,
                               BdMethod method = BdMethod::kPchip);

// A piecewise cubic Hermite interpolant through (x[i], y[i]), x strictly increasing, with the
// slopes d[i] at the points.
class HermiteSpline {
 public:
  HermiteSpline(std::vector<double> x, std::vector<double> y, std::vector<double> d)
      : x_(std::move(x)), y_(std::move(y)), d_(std::move(d)) {}
  double operator()(double x) const;
  double Integral(double a, double b) const;  // of the interpolant over [a, b] within [x0, xn]
  const std::vector<double>& slopes() const { return d_; }

 private:
  std::vector<double> x_, y_, d_;
};

// With pchip slopes, and with Akima's; exposed for their tests.
class Pchip : public HermiteSpline {
 public:
  Pchip(std::vector<double> x, std::vector<double> y);
};
class Akima : public HermiteSpline {
 public:
  Akima(std::vector<double> x, std::vector<double> y);
};

}  // namespace edmc
