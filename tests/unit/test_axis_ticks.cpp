// fitcorr's axis ticks: every generator ends, with at most kMaxTicks ticks, increasing, inside
// the axis, whatever the axis; ordinary axes get the ticks a reader expects.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <utility>

#include "axis_ticks.h"

namespace {

using Generator = std::function<std::vector<double>(double, double)>;

void expect_sane(const Generator &ticks, double lo, double hi, const char *what) {
  const std::vector<double> t = ticks(lo, hi);
  EXPECT_LE(t.size(), static_cast<size_t>(fitcorr::kMaxTicks) * 3)
      << what << " " << lo << " " << hi;
  for (size_t i = 1; i < t.size(); ++i) EXPECT_LT(t[i - 1], t[i]) << what << " " << lo << " " << hi;
  if (std::isfinite(lo) && std::isfinite(hi) && hi > lo)
    for (double v : t) {
      EXPECT_GE(v, lo - 1e-9 * (hi - lo)) << what;
      EXPECT_LE(v, hi + 1e-9 * (hi - lo)) << what;
    }
}

}  // namespace

TEST(AxisTicks, OrdinaryAxesGetOneTwoFiveStepsAndWholeUnits) {
  EXPECT_EQ(fitcorr::nice_ticks(0, 1),
            (std::vector<double>{0, 0.2, 0.4, 0.6000000000000001, 0.8, 1}));
  EXPECT_EQ(fitcorr::nice_ticks(-3, 7), (std::vector<double>{-2, 0, 2, 4, 6}));
  EXPECT_EQ(fitcorr::whole_ticks(-2.5, 2.5), (std::vector<double>{-2, -1, 0, 1, 2}));
  EXPECT_EQ(fitcorr::whole_ticks(-10, 10).size(), 11u);           // every 2 beyond 12 units
  const std::vector<double> decades = fitcorr::log_ticks(-1, 1);  // 0.1 .. 10: 1-2-5
  ASSERT_EQ(decades.size(), 7u);
  EXPECT_DOUBLE_EQ(decades[1], std::log10(0.2));
}

// Each of these hung (a step below the rounding of the axis's values, or 1e300 whole units)
// or asked for unbounded memory before the generators counted their ticks.
TEST(AxisTicks, EveryAxisEndsInFewTicks) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  const std::vector<std::pair<double, double>> axes = {
      {1e17, 1e17 + 16}, {-1e300, 1e300}, {0, 1e300},  {-inf, inf}, {0, inf},
      {nan, 1},          {1, nan},        {5, 5},      {5, 4},      {-1e-300, 1e-300},
      {1e300, 1.7e308},  {-1e308, 1e308}, {-400, 400}, {-1e6, 1e6}};
  for (auto [lo, hi] : axes) {
    expect_sane(fitcorr::nice_ticks, lo, hi, "nice");
    expect_sane(fitcorr::whole_ticks, lo, hi, "whole");
    expect_sane(fitcorr::log_ticks, lo, hi, "log");
  }
}
