// fitcorr's analysis on synthetic run files with known answers.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "analysis.h"
#include "fit.h"
#include "synthetic_run.h"

using namespace chutecorr;

TEST(Analysis, ExactExponentialsGiveTheirLambdaTo1e10) {
  SyntheticRun s;
  RunAnalysis a = analyse_synthetic(s);
  ASSERT_EQ(a.lags.size(), s.lags_tau.size());
  for (size_t l = 0; l < a.lags.size(); ++l)
    for (size_t c = 0; c < s.comps.size(); ++c) {
      double truth = s.lambda(static_cast<int>(c), static_cast<int>(l));
      EXPECT_NEAR(a.lags[l].comps[c].lambda, truth, 1e-10 * truth) << s.comps[c] << " lag " << l;
      // Pouliquen's L for a pure exponential: C(L) = 0.07 C(0) -> L = ln(1/0.07) lambda, up to
      // the linear interpolation between grid points (exact L lies between them)
      double L = std::log(1 / 0.07) * truth;
      EXPECT_NEAR(a.lags[l].comps[c].length_L, L, 0.02 * L);
    }
}

TEST(Fit, DecayLengthIsExactWhenTheCurveIsLinearBetweenPoints) {
  std::vector<double> r{0, 1, 2, 3}, c{1.0, 0.5, 0.05, 0.0};
  EXPECT_NEAR(decay_length(r, c, 0.07), 1 + (0.5 - 0.07) / 0.45, 1e-14);
  // for an exponential sampled finely L -> ln(1/0.07) lambda
  std::vector<double> rf, cf;
  for (int k = 0; k < 4001; ++k) {
    rf.push_back(k * 0.001);
    cf.push_back(std::exp(-rf.back() / 1.3));
  }
  EXPECT_NEAR(decay_length(rf, cf), std::log(1 / 0.07) * 1.3, 1e-6);
}

TEST(Fit, NonPositiveOrTooFewPointsFailCleanly) {
  std::vector<double> r{0, 0.25, 0.5, 0.75};
  EXPECT_FALSE(fit_exponential(r, {0.2, 0.1, -0.01, 0.01}, 4).ok);
  EXPECT_FALSE(fit_exponential(r, {-0.2, 0.1, 0.05, 0.01}, 4).ok);
  EXPECT_FALSE(fit_exponential({0}, {1.0}, 4).ok);
  EXPECT_TRUE(fit_exponential(r, {0.2, 0.1, 0.05, 0.025}, 4).ok);
  EXPECT_NEAR(fit_exponential(r, {0.2, 0.1, 0.05, 0.025}, 4).lambda, 0.25 / std::log(2.0), 1e-12);
}

TEST(Analysis, ShearRateStrainAndInertialNumberOnABagnoldProfile) {
  SyntheticRun s;
  RunAnalysis a = analyse_synthetic(s);
  double truth = s.gammadot(s.z_layer);
  EXPECT_NEAR(a.gammadot, truth, 2e-4 * truth);  // local cubic fit of a z^1.5 law
  EXPECT_NEAR(a.phi_bulk, s.phi, 1e-12);
  // strain per lag
  for (size_t l = 0; l < a.lags.size(); ++l)
    EXPECT_NEAR(a.lags[l].strain, a.gammadot * s.lags_tau[l], 1e-12);
  // lambda_yy is linear in ln(dt), so interpolation at eps = 0.1 is exact given gdot
  double lyy = s.lambda0[4] + s.lambda_slope * std::log(0.1 / a.gammadot);
  EXPECT_NEAR(a.lambda_yy_eps, lyy, 1e-9);
  // I = gdot d / sqrt(g cos(theta) int_z^top phi dz); phi = 0.58 up to the last filled bin edge
  double top = 22 * s.bin;
  double pressure = std::cos(s.theta * M_PI / 180) * s.phi * (top - s.z_layer);
  EXPECT_NEAR(a.inertial, a.gammadot / std::sqrt(pressure), 1e-12);
  EXPECT_NEAR(a.vx, 7.0, 1e-12);
  EXPECT_NEAR(a.u2[1], 0.11, 1e-12);
}

// A surface layer's height comes from the profiles; without them it is unknown (a file without
// profiles had "z_layer 0.00" printed, its zcenter attribute).
TEST(Analysis, ASurfaceLayersHeightIsTheProfilesOrUnknown) {
  SyntheticRun s;
  s.surface = true;
  RunAnalysis with = analyse_synthetic(s);
  EXPECT_GT(with.z_layer, 10);  // the top 400 grains of a pile 19.8 high
  s.nz = 0;
  RunAnalysis without = analyse_synthetic(s);
  EXPECT_TRUE(std::isnan(without.z_layer)) << without.z_layer;
}

// A phi window beyond the pile's surface averaged its empty bins in (--phi-window 1e300: 0.241 for
// 0.585 on a real run, exit 0). The synthetic pile fills 22 of 25 bins at phi = 0.58.
TEST(Analysis, PhiBulkLeavesOutBinsThatNoGrainReached) {
  SyntheticRun s;
  AnalysisOptions wide;
  wide.phi_window = 1e300;
  RunAnalysis a = analyse_synthetic(s, wide);
  EXPECT_NEAR(a.phi_bulk, s.phi, 1e-12);
  bool said = false;
  for (const auto &w : a.warnings)
    said = said || w.find("3 bins from z = 20.25") != std::string::npos;
  EXPECT_TRUE(said);
  RunAnalysis usual = analyse_synthetic(s);  // the default window lies in the pile: no word
  for (const auto &w : usual.warnings) EXPECT_EQ(w.find("phi window"), std::string::npos) << w;
}

TEST(Analysis, BootstrapErrorBarsCoverTheTruthAbout68PercentOfTheTime) {
  int covered = 0, trials = 100;
  AnalysisOptions opt;
  opt.bootstrap = 100;
  for (int t = 0; t < trials; ++t) {
    SyntheticRun s;
    s.noise = 0.03;
    s.blocks = 30;
    s.lags_tau = {1.0};
    s.comps = {"yy"};
    s.lambda0 = {1.2};
    s.seed = 1000 + t;
    opt.seed = 77 + t;
    RunAnalysis a = analyse_synthetic(s, opt);
    const auto &c = a.lags[0].comps[0];
    if (std::fabs(c.lambda - 1.2) <= c.lambda_err) ++covered;
  }
  double fraction = static_cast<double>(covered) / trials;
  // 68 % expected; with 100 trials the binomial 3-sigma band is +-14 %
  EXPECT_GT(fraction, 0.54);
  EXPECT_LT(fraction, 0.82);
}

// A uniform column of c grains per bin of width b up to height H: the top n = k c grains fill the
// top k bins exactly, whose mean height is H - k b / 2; a partial bin counts at its centre.
TEST(Analysis, LambdaYyIsExtrapolatedAtMostOneLagSpacingBeyondTheLags) {
  // lambda_yy is linear in ln(dt) here, so a straight-line extrapolation is exact; but far out
  // a straight line is no measurement (--epsilon 1e-300 gave lambda_yy = -70, exit 0)
  SyntheticRun s;
  RunAnalysis base = analyse_synthetic(s);
  const double eps0 = base.gammadot * s.lags_tau.front();  // the smallest lag's strain
  auto at = [&](double eps) {
    AnalysisOptions o;
    o.epsilon = eps;
    return analyse_synthetic(s, o);
  };
  const RunAnalysis near = at(eps0 / 2);  // within the 3x spacing of the first two lags
  EXPECT_TRUE(near.lambda_yy_extrapolated);
  EXPECT_NEAR(near.lambda_yy_eps, s.lambda0[4] + s.lambda_slope * std::log(0.5 * s.lags_tau[0]),
              1e-9);
  for (double far : {eps0 / 10, 1e-300, 1e300}) {
    const RunAnalysis a = at(far);
    EXPECT_TRUE(std::isnan(a.lambda_yy_eps)) << far;
    bool said = false;
    for (const auto &w : a.warnings)
      said = said || w.find("no lambda_yy there") != std::string::npos;
    EXPECT_TRUE(said) << far;
  }
}

TEST(SurfaceLayer, TopLayerHeightOfAUniformColumn) {
  const double zlo = -1, bin = 0.25, c = 10;
  std::vector<double> column(100, c);  // up to H = zlo + 100 bin = 24
  const double H = zlo + 100 * bin;
  EXPECT_NEAR(chutecorr::top_layer_height(column, zlo, bin, 4 * c), H - 4 * bin / 2, 1e-12);
  // 4.5 bins: 4 full bins and half of the fifth at its centre H - 4.5 bin
  double expect = (4 * c * (H - 2 * bin) + 0.5 * c * (H - 4.5 * bin)) / (4.5 * c);
  EXPECT_NEAR(chutecorr::top_layer_height(column, zlo, bin, 4.5 * c), expect, 1e-12);
  // empty bins above the surface do not count
  column.resize(140, 0.0);
  EXPECT_NEAR(chutecorr::top_layer_height(column, zlo, bin, 4 * c), H - 4 * bin / 2, 1e-12);
  EXPECT_TRUE(std::isnan(chutecorr::top_layer_height(column, zlo, bin, 101 * c)));
  EXPECT_TRUE(std::isnan(chutecorr::top_layer_height(column, zlo, bin, 0)));
}
