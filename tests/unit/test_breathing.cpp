// The breathing-mode detector against series whose answer is known: a sinusoid in noise (its
// period and amplitude), and noise, red noise and a settling trend (no oscillation).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "breathing.h"

using chutecorr::find_oscillation;

namespace {
std::vector<double> series(int n, double period, double amplitude, double noise, double trend,
                           unsigned seed, double ar = 0.0) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, noise);
  std::vector<double> x(n);
  double red = 0;
  for (int i = 0; i < n; ++i) {
    red = ar * red + gauss(rng);
    x[i] = 20.0 + trend * i + (period > 0 ? amplitude * std::sin(2 * M_PI * i / period + 0.3) : 0) +
           red;
  }
  return x;
}
}  // namespace

TEST(Breathing, FindsThePeriodAndAmplitudeOfASinusoidInNoise) {
  // periods on and between frequency bins, in samples of 0.1 tau
  for (double period : {25.6, 40.0, 77.7, 90.0}) {
    auto x = series(512, period, 0.3, 0.3, 1e-4, 7);
    auto o = find_oscillation(x, 0.1);
    ASSERT_TRUE(o.found) << period << " significance " << o.significance;
    EXPECT_NEAR(o.period, 0.1 * period, 0.03 * 0.1 * period) << period;
    // the Hann window loses at most 15 % between bins (scalloping)
    EXPECT_GT(o.amplitude, 0.3 * 0.8) << period;
    EXPECT_LT(o.amplitude, 0.3 * 1.1) << period;
  }
}

TEST(Breathing, WhiteNoiseRedNoiseAndATrendAreNotOscillations) {
  int false_alarms = 0;
  for (unsigned seed = 1; seed <= 50; ++seed) {
    false_alarms += find_oscillation(series(512, 0, 0, 0.3, 0, seed), 0.1).found;
    false_alarms += find_oscillation(series(512, 0, 0, 0.1, 0, seed, 0.95), 0.1).found;
    false_alarms += find_oscillation(series(512, 0, 0, 0.01, -2e-3, seed), 0.1).found;
  }
  EXPECT_EQ(false_alarms, 0);  // the largest of 200 white-noise series reached 15 (threshold 20)
}

TEST(Breathing, TooShortOrNonFiniteSeriesFindNothing) {
  EXPECT_FALSE(find_oscillation(std::vector<double>(8, 1.0), 0.1).found);
  auto x = series(512, 40, 0.3, 0.01, 0, 3);
  x[100] = NAN;
  EXPECT_FALSE(find_oscillation(x, 0.1).found);
  EXPECT_FALSE(find_oscillation(std::vector<double>(512, 1.0), 0.1).found);  // constant
  // round-off on a pile at rest: a sinusoid far below the amplitude floor
  EXPECT_FALSE(find_oscillation(series(512, 40, 1e-13, 1e-15, 0, 3), 0.1, 20, 3, 1e-3).found);
  EXPECT_TRUE(find_oscillation(series(512, 40, 1e-13, 1e-15, 0, 3), 0.1).found);
}
