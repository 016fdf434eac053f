#include "axis_ticks.h"

#include <algorithm>
#include <cmath>

namespace fitcorr {

std::vector<double> nice_ticks(double lo, double hi) {
  const double span = hi - lo;
  if (!(span > 0) || !std::isfinite(span)) return {lo};
  double step = std::pow(10.0, std::floor(std::log10(span / 5)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (span / (step * m) <= 6) {
      step *= m;
      break;
    }
  std::vector<double> t;
  const double first = std::ceil(lo / step);
  for (int k = 0; k < kMaxTicks; ++k) {
    const double v = (first + k) * step;
    if (!(v <= hi + 1e-9 * span)) break;
    if (!t.empty() && v <= t.back()) continue;  // a step below v's rounding: v repeated
    t.push_back(std::fabs(v) < 1e-12 * span ? 0 : v);
  }
  return t;
}

std::vector<double> log_ticks(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return nice_ticks(lo, hi);
  const double span = hi - lo;
  const std::vector<double> mantissas = span <= 3   ? std::vector<double>{1, 2, 5}
                                        : span <= 6 ? std::vector<double>{1, 3}
                                                    : std::vector<double>{1};
  // decades beyond kMaxTicks of them: every n-th
  const double decades = std::ceil(hi) - std::floor(lo);
  const double every = std::max(1.0, std::ceil(decades / kMaxTicks));
  std::vector<double> t;
  for (int k = 0; k <= kMaxTicks; ++k) {
    const double d = std::floor(lo) + k * every;
    if (d > std::ceil(hi)) break;
    for (double m : mantissas) {
      const double v = d + std::log10(m);
      if (v >= lo - 1e-9 && v <= hi + 1e-9 && (t.empty() || v > t.back())) t.push_back(v);
    }
  }
  if (t.size() < 2) return nice_ticks(lo, hi);  // less than a decade: linear-looking ticks
  return t;
}

std::vector<double> whole_ticks(double lo, double hi) {
  const double step = hi - lo > 12 ? 2 : 1;
  if (!((hi - lo) / step <= kMaxTicks)) return nice_ticks(lo, hi);
  std::vector<double> t;
  const double first = std::ceil(lo / step) * step;
  for (int k = 0; k <= kMaxTicks; ++k) {
    const double v = first + k * step;
    if (!(v <= hi)) break;
    if (t.empty() || v > t.back()) t.push_back(v);  // (a step below v's rounding repeats v)
  }
  return t;
}

}  // namespace fitcorr
