// Bjontegaard deltas (see bd_rate.h; VCEG-M33, JCTVC-L1100's piecewise cubic).
#include "codec/metrics/bd_rate.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

namespace edmc {
namespace {

int Sign(double v) { return (v > 0) - (v < 0); }

// Slope at an end of the data: the three-point formula, kept shape-preserving (zero when it
// points against the first secant, at most three times the secant when the data turn), as in
// Moler's pchip and scipy's PchipInterpolator. h0, m0: the end interval; h1, m1: its neighbour.
double EndSlope(double h0, double h1, double m0, double m1) {
  double d = ((2 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
  if (Sign(d) != Sign(m0)) return 0;
  if (Sign(m0) != Sign(m1) && std::abs(d) > 3 * std::abs(m0)) return 3 * m0;
  return d;
}

// Integral over t in [0, t] of the Hermite basis: y0 h00 + h d0 h10 + y1 h01 + h d1 h11.
double HermiteIntegral(double t, double y0, double y1, double hd0, double hd1) {
  const double t2 = t * t, t3 = t2 * t, t4 = t3 * t;
  return y0 * (t4 / 2 - t3 + t) + hd0 * (t4 / 4 - 2 * t3 / 3 + t2 / 2) + y1 * (t3 - t4 / 2) + hd1 * (t4 / 4 - t3 / 3);
}

// An interpolant y(x) of a curve, and its integral over [a, b].
using Integral = std::function<double(double a, double b)>;

template <typename Spline>
Integral SplineIntegral(const std::vector<double>& x, const std::vector<double>& y) {
  const Spline p(x, y);
  return [p](double a, double b) { return p.Integral(a, b); };
}

std::vector<double> PchipSlopes(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = x.size();
  std::vector<double> d(n, 0);
  if (n < 2) return d;
  std::vector<double> h(n - 1), m(n - 1);  // interval widths and secant slopes
  for (size_t k = 0; k + 1 < n; ++k) {
    h[k] = x[k + 1] - x[k];
    m[k] = (y[k + 1] - y[k]) / h[k];
  }
  if (n == 2) return {m[0], m[0]};
  // Interior: the weighted harmonic mean of the neighbouring secants, zero at a local extremum.
  for (size_t k = 1; k + 1 < n; ++k) {
    if (m[k - 1] * m[k] <= 0) continue;
    const double w1 = 2 * h[k] + h[k - 1], w2 = h[k] + 2 * h[k - 1];
    d[k] = (w1 + w2) / (w1 / m[k - 1] + w2 / m[k]);
  }
  d[0] = EndSlope(h[0], h[1], m[0], m[1]);
  d[n - 1] = EndSlope(h[n - 2], h[n - 3], m[n - 2], m[n - 3]);
  return d;
}

// Akima's slopes, as scipy's Akima1DInterpolator computes them: the secants s[2..n] padded with
// two linear extrapolations at each end; at point i the mean of s[i+1] and s[i+2] weighted by
// |s[i+3] - s[i+2]| and |s[i+1] - s[i]|, or (s[i] + s[i+3]) / 2 when both weights vanish.
std::vector<double> AkimaSlopes(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = x.size();
  if (n < 2) return std::vector<double>(n, 0);
  std::vector<double> s(n + 3);
  for (size_t k = 0; k + 1 < n; ++k) s[k + 2] = (y[k + 1] - y[k]) / (x[k + 1] - x[k]);
  s[1] = 2 * s[2] - s[3 < n + 1 ? 3 : 2];
  s[0] = 2 * s[1] - s[2];
  s[n + 1] = 2 * s[n] - s[n - 1 >= 2 ? n - 1 : n];
  s[n + 2] = 2 * s[n + 1] - s[n];
  std::vector<double> w1(n), w2(n);
  double largest = 0;
  for (size_t i = 0; i < n; ++i) {
    w1[i] = std::abs(s[i + 3] - s[i + 2]);
    w2[i] = std::abs(s[i + 1] - s[i]);
    largest = std::max(largest, w1[i] + w2[i]);
  }
  std::vector<double> d(n);
  for (size_t i = 0; i < n; ++i)
    d[i] = w1[i] + w2[i] > 1e-9 * largest ? (w1[i] * s[i + 1] + w2[i] * s[i + 2]) / (w1[i] + w2[i])
                                          : 0.5 * (s[i] + s[i + 3]);
  return d;
}

// VCEG-M33: the least-squares cubic through the points (exact through 4), integrated exactly.
Integral CubicIntegral(const std::vector<double>& x, const std::vector<double>& y) {
  Eigen::MatrixXd a(Eigen::Index(x.size()), 4);
  Eigen::VectorXd b(Eigen::Index(x.size()));
  for (size_t i = 0; i < x.size(); ++i) {
    a.row(Eigen::Index(i)) << 1, x[i], x[i] * x[i], x[i] * x[i] * x[i];
    b(Eigen::Index(i)) = y[i];
  }
  const Eigen::Vector4d c = a.colPivHouseholderQr().solve(b);
  auto primitive = [c](double v) { return v * (c[0] + v * (c[1] / 2 + v * (c[2] / 3 + v * c[3] / 4))); };
  return [primitive](double lo, double hi) { return primitive(hi) - primitive(lo); };
}

// One curve ready for both deltas: sorted by rate, log10 rate and quality, both increasing.
struct Curve {
  std::vector<double> log_rate, quality;
};

Expected<Curve> Prepare(std::vector<RdPoint> points, const char* name) {
  if (points.size() < kMinBdPoints)
    return BadInput(std::string(name) + " has " + std::to_string(points.size()) + " RD points; BD-rate needs at least " +
                    std::to_string(kMinBdPoints));
  for (const RdPoint& p : points)
    if (!(p.rate > 0) || !std::isfinite(p.rate) || !std::isfinite(p.quality))
      return BadInput(std::string(name) + ": every rate must be a positive number and every quality finite");
  std::sort(points.begin(), points.end(), [](const RdPoint& a, const RdPoint& b) { return a.rate < b.rate; });
  Curve c;
  for (size_t i = 0; i < points.size(); ++i) {
    if (i && !(points[i].rate > points[i - 1].rate && points[i].quality > points[i - 1].quality))
      return BadInput(std::string(name) + ": quality must rise strictly with rate (rate " + std::to_string(points[i].rate) +
                      " has quality " + std::to_string(points[i].quality) + ", rate " + std::to_string(points[i - 1].rate) +
                      " has " + std::to_string(points[i - 1].quality) + ")");
    c.log_rate.push_back(std::log10(points[i].rate));
    c.quality.push_back(points[i].quality);
  }
  return c;
}

// The mean gap test - anchor of y over the x interval both curves cover.
Expected<double> MeanGap(const std::vector<double>& xa, const std::vector<double>& ya, const std::vector<double>& xt,
                         const std::vector<double>& yt, BdMethod method, double* lo, double* hi) {
  *lo = std::max(xa.front(), xt.front());
  *hi = std::min(xa.back(), xt.back());
  if (!(*hi > *lo)) return BadInput("the curves share no interval");
  auto make = method == BdMethod::kPchip   ? SplineIntegral<Pchip>
              : method == BdMethod::kAkima ? SplineIntegral<Akima>
                                           : CubicIntegral;
  return (make(xt, yt)(*lo, *hi) - make(xa, ya)(*lo, *hi)) / (*hi - *lo);
}

// The shared interval [lo, hi] over the longer of the two curves' intervals (x sorted).
double Overlap(const std::vector<double>& xa, const std::vector<double>& xt, double lo, double hi) {
  const double longer = std::max(xa.back() - xa.front(), xt.back() - xt.front());
  return hi > lo && longer > 0 ? (hi - lo) / longer : 0;
}

std::string Percent(double fraction) { return std::to_string(int(std::floor(100 * fraction + 1e-9))) + " %"; }

std::string OverlapWarning(const BdResult& r) {
  std::string out;
  if (r.rate_percent && r.quality_overlap < kMinBdOverlap)
    out = "BD-rate: the curves share only " + Percent(r.quality_overlap) + " of their quality interval";
  if (r.quality_delta && r.rate_overlap < kMinBdOverlap)
    out += std::string(out.empty() ? "" : "; ") + "BD-PSNR: the curves share only " + Percent(r.rate_overlap) +
           " of their log-rate interval";
  if (!out.empty()) out += " (under " + Percent(kMinBdOverlap) + ": the delta extrapolates; add RD points)";
  return out;
}

}  // namespace

Pchip::Pchip(std::vector<double> x, std::vector<double> y) : HermiteSpline(x, y, PchipSlopes(x, y)) {}
Akima::Akima(std::vector<double> x, std::vector<double> y) : HermiteSpline(x, y, AkimaSlopes(x, y)) {}

double HermiteSpline::operator()(double x) const {
  const size_t k = std::min<size_t>(x_.size() - 2, size_t(std::max<ptrdiff_t>(
                                      0, std::upper_bound(x_.begin(), x_.end(), x) - x_.begin() - 1)));
  const double h = x_[k + 1] - x_[k], t = (x - x_[k]) / h, t2 = t * t, t3 = t2 * t;
  return y_[k] * (2 * t3 - 3 * t2 + 1) + h * d_[k] * (t3 - 2 * t2 + t) + y_[k + 1] * (3 * t2 - 2 * t3) +
         h * d_[k + 1] * (t3 - t2);
}

double HermiteSpline::Integral(double a, double b) const {
  double sum = 0;
  for (size_t k = 0; k + 1 < x_.size(); ++k) {
    const double lo = std::max(a, x_[k]), hi = std::min(b, x_[k + 1]);
    if (!(hi > lo)) continue;
    const double h = x_[k + 1] - x_[k];
    auto part = [&](double x) { return HermiteIntegral((x - x_[k]) / h, y_[k], y_[k + 1], h * d_[k], h * d_[k + 1]); };
    sum += h * (part(hi) - part(lo));
  }
  return sum;
}

Expected<BdResult> Bjontegaard(const std::vector<RdPoint>& anchor, const std::vector<RdPoint>& test, BdMethod method) {
  EDMC_ASSIGN_OR_RETURN(const Curve a, Prepare(anchor, "the anchor"));
  EDMC_ASSIGN_OR_RETURN(const Curve t, Prepare(test, "the test"));
  BdResult r;
  Expected<double> rate_gap = MeanGap(a.quality, a.log_rate, t.quality, t.log_rate, method, &r.quality_lo, &r.quality_hi);
  if (rate_gap.ok()) r.rate_percent = (std::pow(10.0, *rate_gap) - 1) * 100;
  else
    r.rate_missing = "the curves share no quality interval (anchor " + std::to_string(a.quality.front()) + ".." +
                     std::to_string(a.quality.back()) + " dB, test " + std::to_string(t.quality.front()) + ".." +
                     std::to_string(t.quality.back()) + " dB)";
  double log_lo = 0, log_hi = 0;
  Expected<double> quality_gap = MeanGap(a.log_rate, a.quality, t.log_rate, t.quality, method, &log_lo, &log_hi);
  if (quality_gap.ok()) r.quality_delta = *quality_gap;
  else
    r.quality_missing = "the curves share no rate interval (anchor " + std::to_string(std::pow(10.0, a.log_rate.front())) +
                        ".." + std::to_string(std::pow(10.0, a.log_rate.back())) + ", test " +
                        std::to_string(std::pow(10.0, t.log_rate.front())) + ".." +
                        std::to_string(std::pow(10.0, t.log_rate.back())) + ")";
  if (!r.rate_percent && !r.quality_delta)
    return BadInput(r.rate_missing + ", nor a rate interval" + r.quality_missing.substr(r.quality_missing.find(" (")));
  r.rate_lo = std::pow(10.0, log_lo);
  r.rate_hi = std::pow(10.0, log_hi);
  r.quality_overlap = Overlap(a.quality, t.quality, r.quality_lo, r.quality_hi);
  r.rate_overlap = Overlap(a.log_rate, t.log_rate, log_lo, log_hi);
  r.warning = OverlapWarning(r);
  return r;
}

}  // namespace edmc
