#include "app/studio/ui/format.h"

#include <cmath>
#include <cstdio>

namespace edmc::studio {

std::string FormatCount(uint64_t n) {
  std::string digits = std::to_string(n), out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

namespace {
std::string Scaled(double v, const char* const* units, int count) {
  int u = 0;
  while (u + 1 < count && std::abs(v) >= 999.5) v /= 1000, ++u;
  char buf[48];
  if (u == 0) std::snprintf(buf, sizeof buf, "%.0f %s", v, units[0]);
  else std::snprintf(buf, sizeof buf, v < 9.995 ? "%.2f %s" : v < 99.95 ? "%.1f %s" : "%.0f %s", v, units[u]);
  return buf;
}
}  // namespace

std::string FormatBytes(uint64_t bytes) {
  static const char* const units[] = {"B", "kB", "MB", "GB"};
  return Scaled(double(bytes), units, 4);
}

std::string FormatBits(uint64_t bits) {
  static const char* const units[] = {"bit", "kbit", "Mbit", "Gbit"};
  return Scaled(double(bits), units, 4);
}

std::string FormatSeconds(double s) {
  char buf[32];
  if (s < 0) return "-";
  if (s < 1) std::snprintf(buf, sizeof buf, "%.1f ms", 1000 * s);
  else if (s < 120) std::snprintf(buf, sizeof buf, "%.2f s", s);
  else std::snprintf(buf, sizeof buf, "%d min %02d s", int(s) / 60, int(s) % 60);
  return buf;
}

std::string FormatValue(double v) {
  char buf[32];
  if (!std::isfinite(v)) return v > 0 ? "inf" : "-";
  std::snprintf(buf, sizeof buf, "%.3g", v);  // switches to 1.2e-05 by itself below 1e-4
  return buf;
}

std::string FormatPercent(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g %%", 100 * fraction);
  return buf;
}

int ColumnExponent(double largest) {
  if (!(largest > 0) || !std::isfinite(largest)) return 0;
  return int(std::floor(std::log10(largest))) - 1;
}

std::string FormatInUnits(double v, int exponent) {
  char buf[32];
  if (!std::isfinite(v)) return v > 0 ? "inf" : "-";
  std::snprintf(buf, sizeof buf, "%.3g", v / std::pow(10.0, exponent));
  return buf;
}

}  // namespace edmc::studio
