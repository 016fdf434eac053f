// The stationarity verdict on synthetic series with known drift and noise: exact on a line, its
// false-alarm rate on stationary noise and its detection power on a drifting series (the numbers
// are stated in docs/fix_chute_base.md).
#include <gtest/gtest.h>

#include <cmath>

#include "random.h"
#include "stationarity.h"

using namespace chutecorr;

namespace {

// AR(1) noise of relative size `sigma` and lag-one correlation `rho` on top of 1 + drift t/W.
StationarityMonitor series(Random &rng, double drift, double sigma, double rho, int n = 2000) {
  const double window = 2e6, every = window / (n - 1);
  StationarityMonitor m(window, 1);
  double e = 0;
  for (int i = 0; i < n; ++i) {
    double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
    double g = std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
    e = rho * e + std::sqrt(1 - rho * rho) * sigma * g;
    const double t = i * every;
    m.add(static_cast<std::int64_t>(std::llround(t)), {1.0 + drift * t / window + e});
  }
  return m;
}

}  // namespace

TEST(Stationarity, ALineGivesItsDriftExactly) {
  StationarityMonitor m(1000, 2);
  for (int i = 0; i <= 1000; ++i) m.add(i, {5.0 + 0.001 * i, 3.0});
  ASSERT_TRUE(m.full());
  Drift d = m.drift(0);
  // block means of a line lie on it: the drift is slope x (span of the samples) / mean, the mean
  // over the 10 x 100 samples in blocks (0 .. 999; as bench/validation/stationarity.py)
  EXPECT_NEAR(d.drift, 0.001 * 1000 / 5.4995, 1e-12);
  EXPECT_NEAR(d.drift_se, 0.0, 1e-12);
  EXPECT_NEAR(m.drift(1).drift, 0.0, 1e-15);
  EXPECT_EQ(m.verdict(), Stationarity::relaxing);  // 18 % over the window
}

TEST(Stationarity, UnknownUntilTheWindowIsFullThenOnlyTheWindowCounts) {
  StationarityMonitor m(100, 1);
  for (int i = 0; i < 100; ++i) m.add(i, {1.0 + i});  // a steep start...
  EXPECT_FALSE(m.full());
  EXPECT_EQ(m.verdict(), Stationarity::unknown);
  for (int i = 100; i <= 400; ++i) m.add(i, {1000.0});  // ...then flat: the start drops out
  EXPECT_TRUE(m.full());
  EXPECT_EQ(m.verdict(), Stationarity::stationary);
  EXPECT_NEAR(m.drift(0).drift, 0.0, 1e-12);
}

TEST(Stationarity, ASampleFromAnEarlierStepStartsTheWindowAfresh) {
  // a flat series over steps 0..400, then the timestep reset to 0 and a steep rise: mixed, the
  // two time lines would give a window "full" at once and a drift of neither
  StationarityMonitor m(100, 1);
  for (int i = 0; i <= 400; ++i) m.add(i, {1000.0});
  ASSERT_EQ(m.verdict(), Stationarity::stationary);
  for (int i = 0; i < 100; ++i) m.add(i, {1.0 + i});
  EXPECT_FALSE(m.full());
  EXPECT_EQ(m.verdict(), Stationarity::unknown);
  EXPECT_DOUBLE_EQ(m.last_step(), 99.0);
  for (int i = 100; i <= 130; ++i) m.add(i, {1.0 + i});
  ASSERT_TRUE(m.full());
  EXPECT_EQ(m.verdict(), Stationarity::relaxing);  // the rise alone: +120 % of the mean
  EXPECT_GT(m.drift(0).drift, 1.0);
}

TEST(Stationarity, RestartRoundTripKeepsTheWindow) {
  StationarityMonitor a(500, 3), b(500, 3);
  for (int i = 0; i < 800; ++i) a.add(i * 3, {1.0 + 1e-4 * i, 2.0, 3.0 - 1e-5 * i});
  b.unpack(a.pack());
  for (int q = 0; q < 3; ++q) EXPECT_DOUBLE_EQ(a.drift(q).drift, b.drift(q).drift);
  EXPECT_EQ(a.verdict(), b.verdict());
}

// 1 % noise per sample, correlated over ~10 samples (rho 0.9), 2000 samples in the window, as a
// chute's thermo at every 1000 steps over 2e6 steps.
TEST(Stationarity, FewFalseAlarmsOnStationaryNoise) {
  Random rng(2024);
  int relaxing = 0, stationary = 0;
  const int trials = 300;
  for (int t = 0; t < trials; ++t) {
    auto v = series(rng, 0.0, 0.01, 0.9).verdict();
    relaxing += v == Stationarity::relaxing;
    stationary += v == Stationarity::stationary;
  }
  EXPECT_LE(relaxing, 0.03 * trials);  // measured 2 of 300 (0.7 %)
  EXPECT_GE(stationary, 0.95 * trials);
}

TEST(Stationarity, DetectsADriftOfThreePercent) {
  Random rng(7);
  int relaxing = 0;
  const int trials = 300;
  for (int t = 0; t < trials; ++t)
    relaxing += series(rng, 0.03, 0.01, 0.9).verdict() == Stationarity::relaxing;
  EXPECT_GE(relaxing, 0.99 * trials);  // measured 300 of 300
  // at the limit (1 %) it cannot tell, and says so rather than "stationary" most of the time
  int stationary_at_limit = 0;
  for (int t = 0; t < trials; ++t)
    stationary_at_limit += series(rng, 0.015, 0.01, 0.9).verdict() == Stationarity::stationary;
  EXPECT_LE(stationary_at_limit, 0.2 * trials);
}

TEST(Stationarity, WindowScalesAsHeightSquared) {
  EXPECT_DOUBLE_EQ(stationarity_window_steps(20, 1e-4), 2e6);
  EXPECT_DOUBLE_EQ(stationarity_window_steps(40, 1e-4), 8e6);
}

TEST(Stationarity, AShorterWindowKeepsTheSamplesAndIsFullAtOnce) {
  // a loose fill's height gave a long window; once the pile settles the window shrinks
  StationarityMonitor m(1e6, 1, 0.01);
  for (int k = 0; k <= 300; ++k) m.add(1000 * k, {1.0});
  EXPECT_FALSE(m.full());  // 3e5 steps of a 1e6-step window
  m.set_window(2e5);
  EXPECT_TRUE(m.full());  // the samples already span the new window
  EXPECT_EQ(m.verdict(), Stationarity::stationary);
  m.add(301000, {1.0});  // the next sample drops those older than the window
  EXPECT_LE(m.pack().size() / 2, 202u);
  EXPECT_TRUE(m.full());
}
