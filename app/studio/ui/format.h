// Numbers as the panels print them: thousands separators, kB/MB, seconds, 3 significant digits.
#pragma once

#include <cstdint>
#include <string>

namespace edmc::studio {

std::string FormatCount(uint64_t n);        // 20712 -> "20,712"
std::string FormatBytes(uint64_t bytes);    // 61234 -> "61.2 kB" (powers of 1000)
std::string FormatBits(uint64_t bits);      // 489904 -> "490 kbit"
std::string FormatSeconds(double seconds);  // 0.0123 -> "12.3 ms", 83.4 -> "83.4 s"
std::string FormatValue(double v);          // 3 significant digits: "0.00392", "1.2e-05"
std::string FormatPercent(double fraction); // 0.00178 -> "0.178 %"
// A column of small numbers in one unit: the power of ten k that puts `largest` in [10, 100),
// and each value in units of 10^k ("23.2" for 0.00232 with k = -4).
int ColumnExponent(double largest);
std::string FormatInUnits(double v, int exponent);

}  // namespace edmc::studio
