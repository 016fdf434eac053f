// The blocking analysis against AR(1) series, whose standard error of the mean is known exactly,
// and the moving-block bootstrap of fitcorr against the truth of correlated synthetic runs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "analysis.h"
#include "blocking.h"
#include "random.h"
#include "synthetic_run.h"

using namespace chutecorr;

namespace {

// x_k = phi x_(k-1) + sqrt(1 - phi^2) e_k: stationary, unit variance
std::vector<double> ar1(double phi, size_t n, std::uint64_t seed) {
  Random rng(seed);
  auto gauss = [&] {
    double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
  };
  std::vector<double> x(n);
  x[0] = gauss();
  for (size_t k = 1; k < n; ++k) x[k] = phi * x[k - 1] + std::sqrt(1 - phi * phi) * gauss();
  return x;
}

// Var(mean of n) of a unit-variance AR(1): (1/n) [(1+phi)/(1-phi) - 2 phi (1-phi^n)/(n (1-phi)^2)]
double ar1_standard_error(double phi, size_t n) {
  double nn = static_cast<double>(n);
  return std::sqrt(
      ((1 + phi) / (1 - phi) - 2 * phi * (1 - std::pow(phi, nn)) / (nn * (1 - phi) * (1 - phi))) /
      nn);
}

}  // namespace

TEST(Blocking, WhiteNoiseNeedsNoLongGroups) {
  for (std::uint64_t seed : {1, 2, 3}) {
    auto x = ar1(0.0, 1024, seed);
    BlockingResult r = blocking_analysis(x);
    EXPECT_TRUE(r.plateau);
    EXPECT_LE(r.group, 4);
    EXPECT_NEAR(r.standard_error, 1 / std::sqrt(1024.0), 0.15 / std::sqrt(1024.0));
  }
}

TEST(Blocking, CorrelatedSeriesGetsTheExactStandardErrorWithin20Percent) {
  for (std::uint64_t seed : {4, 5, 6}) {
    auto x = ar1(0.7, 4096, seed);
    BlockingResult r = blocking_analysis(x);
    double truth = ar1_standard_error(0.7, 4096);  // 2.4x the naive sigma / sqrt(n)
    EXPECT_TRUE(r.plateau);
    EXPECT_GE(r.group, 8);
    EXPECT_NEAR(r.standard_error / truth, 1.0, 0.2) << "seed " << seed;
  }
}

TEST(Blocking, SeriesSlowerThanItsLengthIsReportedUnresolved) {
  auto x = ar1(0.995, 256, 7);  // correlation time ~200 values
  BlockingResult r = blocking_analysis(x);
  EXPECT_FALSE(r.plateau);
  EXPECT_EQ(r.group, 32);  // the longest with 8 groups
  EXPECT_LT(r.standard_error, ar1_standard_error(0.995, 256));
}

TEST(Blocking, TooShortSeriesIsUnresolved) {
  BlockingResult r = blocking_analysis(ar1(0.0, 10, 8));
  EXPECT_FALSE(r.plateau);
  EXPECT_EQ(r.group, 1);
}

// Correlated blocks (AR(1) 0.8 in the layer's <v_x>: the variance of the mean 9x that of
// independent blocks): single-block resampling covers the truth far less than 68 % of the time;
// the blocking analysis's choice brings it back.
TEST(Bootstrap, CorrelatedBlocksAreResampledInRunsLongEnoughToCoverTheTruth) {
  int trials = 60, covered_auto = 0, covered_single = 0;
  long longest = 0;
  for (int t = 0; t < trials; ++t) {
    SyntheticRun s;
    s.blocks = 128;
    s.lags_tau = {1.0};
    s.comps = {"yy"};
    s.lambda0 = {1.2};
    s.vx_ar1 = 0.8;
    s.vx_sigma = 0.01;
    s.seed = 5000 + t;
    AnalysisOptions opt;
    opt.bootstrap = 100;
    opt.seed = 11 + t;
    RunAnalysis a = analyse_synthetic(s, opt);
    if (std::fabs(a.vx - 7.0) <= a.vx_err) ++covered_auto;
    longest = std::max<long>(longest, a.bootstrap_block);
    opt.bootstrap_block = 1;
    RunAnalysis single = analyse_synthetic(s, opt);
    EXPECT_EQ(single.bootstrap_block, 1);
    if (std::fabs(single.vx - 7.0) <= single.vx_err) ++covered_single;
  }
  double f_auto = static_cast<double>(covered_auto) / trials;
  double f_single = static_cast<double>(covered_single) / trials;
  RecordProperty("coverage_auto", std::to_string(f_auto));
  RecordProperty("coverage_single", std::to_string(f_single));
  std::printf("coverage of the true <v_x>: runs chosen by blocking %.2f, single blocks %.2f\n",
              f_auto, f_single);
  // independent blocks would be covered 68 % of the time; 1/3 of the true error bar covers 26 %
  // (the choice stops at runs of 16 here, 85 % of the true error bar: coverage ~60 %)
  EXPECT_GT(f_auto, 0.45);
  EXPECT_GT(f_auto, f_single + 0.15);
  EXPECT_LT(f_auto, 0.85);
  EXPECT_LT(f_single, 0.42);
  EXPECT_GE(longest, 8);
}
