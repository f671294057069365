// Bjontegaard deltas (codec/metrics/bd_rate.h): a published curve pair, curves with a closed-form
// answer, the pchip interpolant itself, and the refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "codec/metrics/bd_rate.h"

namespace edmc {
namespace {

std::vector<RdPoint> Curve(const std::vector<double>& rate, const std::vector<double>& quality) {
  std::vector<RdPoint> c;
  for (size_t i = 0; i < rate.size(); ++i) c.push_back({rate[i], quality[i]});
  return c;
}

// The example pair of the FAU-LMS `bjontegaard` package's README (libx265 presets, rate in kbps,
// PSNR in dB; github.com/FAU-LMS/bjontegaard, BSD-3-Clause). That package's pchip, which its
// authors checked against the JVET-T2010 Excel sheet to 10 decimals, gives BD-rate
// -4.417485350589045 % and BD-PSNR 0.11969278542479489 dB; numpy's polyfit cubic (VCEG-M33)
// gives -4.420462706 %. docs/results.md (issue 18) has the commands.
const std::vector<RdPoint> kAnchor = Curve({9487.76, 4593.60, 2486.44, 1358.24}, {40.037, 38.615, 36.845, 34.851});
const std::vector<RdPoint> kTest = Curve({9787.80, 4469.00, 2451.52, 1356.24}, {40.121, 38.651, 36.970, 34.987});

TEST(BdRate, PublishedExamplePchip) {
  Expected<BdResult> r = Bjontegaard(kAnchor, kTest);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_NEAR(*r->rate_percent, -4.417485350589045, 1e-9);
  EXPECT_NEAR(*r->quality_delta, 0.11969278542479489, 1e-9);
  EXPECT_DOUBLE_EQ(r->quality_lo, 34.987);  // the shared interval
  EXPECT_DOUBLE_EQ(r->quality_hi, 40.037);
}

TEST(BdRate, PublishedExampleCubic) {
  Expected<BdResult> r = Bjontegaard(kAnchor, kTest, BdMethod::kCubic);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(*r->rate_percent, -4.420462706, 1e-6);
}

TEST(BdRate, HalfTheRateAtEveryQualityIsMinusFiftyPercent) {
  const std::vector<double> q = {30, 33, 35.5, 38, 40};
  const std::vector<double> rate = {100, 180, 300, 520, 800};
  std::vector<double> half;
  for (double x : rate) half.push_back(x / 2);
  for (BdMethod m : {BdMethod::kPchip, BdMethod::kCubic}) {
    Expected<BdResult> r = Bjontegaard(Curve(rate, q), Curve(half, q), m);
    ASSERT_TRUE(r.ok());
    EXPECT_NEAR(*r->rate_percent, -50.0, 1e-9);
    // And the anchor against the test costs twice the bits.
    EXPECT_NEAR(*Bjontegaard(Curve(half, q), Curve(rate, q), m)->rate_percent, 100.0, 1e-9);
  }
}

TEST(BdRate, LogLinearCurvesHaveClosedFormDeltas) {
  // quality = 10 + 8 log10(rate): a test curve 1 dB higher at every rate has BD-PSNR 1 dB exactly
  // and needs 10^(-1/8) of the rate at equal quality: BD-rate = 10^(-1/8) - 1.
  std::vector<double> rate = {2, 5, 13, 30, 70}, qa, qt;
  for (double r : rate) {
    qa.push_back(10 + 8 * std::log10(r));
    qt.push_back(11 + 8 * std::log10(r));
  }
  for (BdMethod m : {BdMethod::kPchip, BdMethod::kCubic}) {
    Expected<BdResult> r = Bjontegaard(Curve(rate, qa), Curve(rate, qt), m);
    ASSERT_TRUE(r.ok());
    EXPECT_NEAR(*r->quality_delta, 1.0, 1e-9);
    EXPECT_NEAR(*r->rate_percent, (std::pow(10.0, -1.0 / 8) - 1) * 100, 1e-9);
  }
}

TEST(BdRate, SymmetryAndPointOrder) {
  std::vector<RdPoint> shuffled = kTest;
  std::reverse(shuffled.begin(), shuffled.end());
  std::swap(shuffled[1], shuffled[2]);
  EXPECT_DOUBLE_EQ(*Bjontegaard(kAnchor, shuffled)->rate_percent, *Bjontegaard(kAnchor, kTest)->rate_percent);
  EXPECT_NEAR(*Bjontegaard(kTest, kAnchor)->quality_delta, -*Bjontegaard(kAnchor, kTest)->quality_delta, 1e-12);
  EXPECT_DOUBLE_EQ(*Bjontegaard(kAnchor, kAnchor)->rate_percent, 0.0);
}

TEST(BdRate, PchipIsShapePreservingAndExactOnLines) {
  // Monotone data with a flat step: pchip neither overshoots nor undershoots (a cubic spline would).
  const Pchip p({0, 1, 2, 3}, {0, 1, 1, 2});
  EXPECT_EQ(p.slopes()[1], 0.0);  // a local plateau: zero slope
  EXPECT_EQ(p.slopes()[2], 0.0);
  for (double x = 0; x <= 3; x += 0.01) {
    EXPECT_GE(p(x), -1e-12);
    EXPECT_LE(p(x), 2 + 1e-12);
  }
  EXPECT_DOUBLE_EQ(p(1.0), 1.0);
  // Points on a line: the interpolant is that line and its integral exact.
  const Pchip line({0, 1, 3, 4}, {1, 3, 7, 9});
  EXPECT_NEAR(line(2.5), 6.0, 1e-12);
  EXPECT_NEAR(line.Integral(0.5, 3.5), 15.0, 1e-12);  // [x + x^2] from 0.5 to 3.5
  // Interior slope: the weighted harmonic mean of the secants (Fritsch-Butland), here 1 and 3
  // on intervals of 1 and 2: w1 = 2*2 + 1 = 5, w2 = 2 + 2*1 = 4, (5 + 4) / (5/1 + 4/3) = 27/19.
  const Pchip bent({0, 1, 3, 4}, {0, 1, 7, 8});
  EXPECT_NEAR(bent.slopes()[1], 27.0 / 19, 1e-12);
}

TEST(BdRate, AkimaSlopesAreAkimasAndExactOnLines) {
  // Secants 1, 0, 1, 1.5, extended by 2, 3 before and 2, 2.5 after. At x = 1: weights
  // |1 - 0| and |1 - 2|, so (1 + 0) / 2; the values scipy 1.10's Akima1DInterpolator gives.
  const Akima a({0, 1, 3, 4, 6}, {0, 1, 1, 2, 5});
  const std::vector<double> expected = {1.5, 0.5, 2.0 / 3, 4.0 / 3, 1.75};
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(a.slopes()[i], expected[i], 1e-12) << i;
  EXPECT_NEAR(a(2.2), 0.904, 1e-12);
  EXPECT_NEAR(a.Integral(0.5, 5.5), 8.378797743055557, 1e-12);
  for (double x : {0.0, 1.0, 3.0, 4.0, 6.0}) EXPECT_NEAR(a(x), Pchip({0, 1, 3, 4, 6}, {0, 1, 1, 2, 5})(x), 1e-12);
  const Akima line({0, 1, 3, 4}, {1, 3, 7, 9});
  EXPECT_NEAR(line(2.5), 6.0, 1e-12);
  EXPECT_NEAR(line.Integral(0.5, 3.5), 15.0, 1e-12);
}

TEST(BdRate, OverlapIsTheSharedPartOfTheLongerInterval) {
  Expected<BdResult> same = Bjontegaard(kAnchor, kAnchor);
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(same->quality_overlap, 1.0);
  EXPECT_EQ(same->rate_overlap, 1.0);
  EXPECT_TRUE(same->warning.empty());
  // The anchor's quality shifted up by 3/4 of its span: a quarter shared; BD-PSNR's rates all shared.
  std::vector<RdPoint> up = kAnchor;
  const double span = kAnchor.front().quality - kAnchor.back().quality;
  for (RdPoint& p : up) p.quality += 0.75 * span;
  Expected<BdResult> r = Bjontegaard(kAnchor, up);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->quality_overlap, 0.25, 1e-12);
  EXPECT_EQ(r->rate_overlap, 1.0);
  EXPECT_NE(r->warning.find("BD-rate: the curves share only 25 % of their quality interval"), std::string::npos) << r->warning;
  EXPECT_EQ(r->warning.find("BD-PSNR"), std::string::npos) << r->warning;
}

TEST(BdRate, EachDeltaNeedsOnlyItsOwnOverlap) {
  // A test curve far cheaper than the anchor, over the same qualities (edmc against Draco on
  // samba): BD-rate exists (equal quality), BD-PSNR does not (no rate both curves reach).
  std::vector<RdPoint> cheap = kAnchor;
  for (RdPoint& p : cheap) p.rate /= 100;
  Expected<BdResult> r = Bjontegaard(kAnchor, cheap);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_NEAR(*r->rate_percent, -99.0, 1e-9);
  EXPECT_FALSE(r->quality_delta.has_value());
  EXPECT_NE(r->quality_missing.find("no rate interval"), std::string::npos);
  // The other way round: the same rates, far better quality.
  std::vector<RdPoint> better = kAnchor;
  for (RdPoint& p : better) p.quality += 20;
  r = Bjontegaard(kAnchor, better);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(*r->quality_delta, 20.0, 1e-9);
  EXPECT_FALSE(r->rate_percent.has_value());
}

TEST(BdRate, Refusals) {
  const std::vector<RdPoint> three(kAnchor.begin(), kAnchor.begin() + 3);
  Expected<BdResult> r = Bjontegaard(three, kTest);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("at least 4"), std::string::npos);
  std::vector<RdPoint> falling = kTest;
  falling[1].quality = 41;  // more bits, less quality than the next point
  EXPECT_EQ(Bjontegaard(kAnchor, falling).status().code(), ErrorCode::kBadInput);
  std::vector<RdPoint> apart = kTest;
  for (RdPoint& p : apart) {  // shares neither quality nor rate
    p.quality += 20;
    p.rate *= 100;
  }
  r = Bjontegaard(kAnchor, apart);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("no quality interval"), std::string::npos) << r.status().message();
  EXPECT_NE(r.status().message().find("nor a rate interval"), std::string::npos) << r.status().message();
  std::vector<RdPoint> zero = kTest;
  zero[0].rate = 0;
  EXPECT_FALSE(Bjontegaard(kAnchor, zero).ok());
}

}  // namespace
}  // namespace edmc
