// Correlation kernels against the brute-force formula on random layers.
#include <gtest/gtest.h>

#include <cmath>

#include "correlation.h"
#include "random.h"

using namespace chutecorr;

namespace {

// Random layer with grains near the periodic edges on purpose, and velocities with a spatial
// structure (so the correlations are not trivially zero).
LayerFrame random_layer(const PeriodicPlane &p, int n, std::uint64_t seed) {
  Random rng(seed);
  LayerFrame f;
  for (int i = 0; i < n; ++i) {
    double x = rng.uniform(p.xlo, p.xlo + p.lx), y = rng.uniform(p.ylo, p.ylo + p.ly);
    if (i % 10 == 0) x = p.xlo + p.lx * (1 - 1e-9 * rng.uniform());  // straddling the edge
    if (i % 10 == 1) y = p.ylo + 1e-9 * rng.uniform();
    f.x.push_back(x);
    f.y.push_back(y);
    f.u.push_back({std::sin(x) + rng.uniform(-0.5, 0.5), std::cos(y) + rng.uniform(-0.5, 0.5),
                   rng.uniform(-1, 1)});
  }
  return f;
}

CorrelationSpec spec_for(const PeriodicPlane &p, double dr, int nr, const std::string &comps) {
  CorrelationSpec s;
  s.plane = p;
  s.dr = dr;
  s.nr = nr;
  s.components = parse_components(comps);
  return s;
}

// max |a - b| / max |b| over all numerator and denominator entries
double relative_difference(const CorrelationSums &a, const CorrelationSums &b) {
  double diff = 0, scale = 0;
  for (size_t i = 0; i < a.numerator.size(); ++i) {
    diff = std::max(diff, std::fabs(a.numerator[i] - b.numerator[i]));
    scale = std::max(scale, std::fabs(b.numerator[i]));
  }
  for (size_t i = 0; i < a.denominator.size(); ++i) {
    diff = std::max(diff, std::fabs(a.denominator[i] - b.denominator[i]));
    scale = std::max(scale, std::fabs(b.denominator[i]));
  }
  return diff / scale;
}

CorrelationSums run(const CorrelationSpec &s, Kernel k, const std::vector<LayerFrame> &frames) {
  CorrelationSums sums;
  sums.reset(s);
  auto c = make_correlator(s, k);
  for (const auto &f : frames) c->accumulate(f, sums);
  return sums;
}

}  // namespace

TEST(Components, ParseAllAndLists) {
  EXPECT_EQ(parse_components("all").size(), 6u);
  auto c = parse_components("yy,xz");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].name(), "yy");
  EXPECT_EQ(c[1].alpha, 0);
  EXPECT_EQ(c[1].beta, 2);
  EXPECT_THROW(parse_components("zz"), std::invalid_argument);
  EXPECT_THROW(parse_components("xx,xx"), std::invalid_argument);
}

TEST(Direct, MatchesBruteForceOnRandomLayers) {
  PeriodicPlane p{-3.0, 1.5, 10.0, 9.0};
  auto s = spec_for(p, 0.2, 23, "all");
  std::vector<LayerFrame> frames{random_layer(p, 120, 1), random_layer(p, 90, 2)};
  auto brute = run(s, Kernel::brute_force, frames);
  auto direct = run(s, Kernel::direct, frames);
  EXPECT_LT(relative_difference(direct, brute), 1e-12);
  EXPECT_EQ(direct.frames, 2);
}

TEST(Direct, MatchesBruteForceWhenTheBoxIsNarrowerThanThreeStrips) {
  PeriodicPlane p{0, 0, 6.0, 6.0};  // cut-off 3.1: fewer than three strips
  auto s = spec_for(p, 0.3, 11, "xy,yx,yz");
  std::vector<LayerFrame> frames{random_layer(p, 60, 3)};
  EXPECT_LT(
      relative_difference(run(s, Kernel::direct, frames), run(s, Kernel::brute_force, frames)),
      1e-12);
}

TEST(Fft, MatchesDirectWithinItsTolerance) {
  PeriodicPlane p{0.5, -2.0, 12.0, 10.0};
  auto s = spec_for(p, 0.25, 21, "all");
  std::vector<LayerFrame> frames{random_layer(p, 150, 4), random_layer(p, 150, 5)};
  auto direct = run(s, Kernel::direct, frames);
  auto fft = run(s, Kernel::fft, frames);
  // documented: relative error of the sums at most fft_tolerance (docs/compute_chute_corr.md)
  EXPECT_LT(relative_difference(fft, direct), s.fft_tolerance);
  s.fft_tolerance = 1e-12;
  EXPECT_LT(relative_difference(run(s, Kernel::fft, frames), direct), s.fft_tolerance);
}

TEST(Kernels, UncorrelatedUniformFieldGivesTheAnalyticRatio) {
  // u identical for every grain: numerator = u^2 * denominator exactly, so C(r) = u^2.
  PeriodicPlane p{0, 0, 8, 8};
  auto s = spec_for(p, 0.5, 9, "xx,yz");
  LayerFrame f = random_layer(p, 50, 6);
  for (auto &u : f.u) u = {0.3, -0.2, 0.7};
  for (Kernel k : {Kernel::brute_force, Kernel::direct, Kernel::fft}) {
    auto sums = run(s, k, {f});
    for (int i = 0; i < s.nr; ++i) {
      EXPECT_NEAR(sums.correlation(s, 0, i), 0.09, 1e-8);
      EXPECT_NEAR(sums.correlation(s, 1, i), 0.49, 1e-8);
    }
  }
}

TEST(Kernels, SinglePairHasTheClosedForm) {
  // Two grains a distance d apart along x, u = 1 and -1: the i = j terms give 2 D(r)D(0), the
  // cross terms 2 D(r +- d) D(0) summed -> closed form for the numerator and denominator.
  PeriodicPlane p{0, 0, 20, 20};
  auto s = spec_for(p, 0.25, 9, "xx");
  LayerFrame f;
  f.x = {5.0, 6.0};
  f.y = {5.0, 5.0};
  f.u = {Vec3{1, 0, 0}, Vec3{-1, 0, 0}};
  const double w = 0.4;
  auto D = [&](double v) { return std::exp(-v * v / (2 * w * w)) / std::sqrt(2 * M_PI * w * w); };
  for (Kernel k : {Kernel::brute_force, Kernel::direct, Kernel::fft}) {
    auto sums = run(s, k, {f});
    for (int i = 0; i < s.nr; ++i) {
      double r = i * s.dr;
      double den = D(0) * (2 * D(r) + D(r + 1) + D(r - 1));
      double num = D(0) * (2 * D(r) - D(r + 1) - D(r - 1));
      // fft: documented error up to 3 x fft_tolerance of the largest term (measured 2.1x)
      double tol = (k == Kernel::fft ? 3 * s.fft_tolerance : 1e-11) * D(0) * D(0);
      EXPECT_NEAR(sums.denominator[i], den, tol);
      EXPECT_NEAR(sums.numerator[i], num, tol);
    }
  }
}

TEST(Kernels, EmptyLayerGivesZeroSumsAndNoNaN) {
  PeriodicPlane p{0, 0, 8, 8};
  auto s = spec_for(p, 0.5, 5, "all");
  for (Kernel k : {Kernel::brute_force, Kernel::direct, Kernel::fft}) {
    auto sums = run(s, k, {LayerFrame{}});
    for (double v : sums.numerator) EXPECT_EQ(v, 0.0);
    for (double v : sums.denominator) EXPECT_EQ(v, 0.0);
  }
}

TEST(Spec, RejectsRmaxBeyondHalfTheBox) {
  PeriodicPlane p{0, 0, 8, 8};
  auto s = spec_for(p, 0.5, 10, "xx");  // rmax 4.5 > 4
  EXPECT_THROW(make_correlator(s, Kernel::direct), std::invalid_argument);
}

TEST(Fft, SharedDepositionOfSeveralLagsEqualsSeparateFrames) {
  PeriodicPlane p{0, 0, 10, 10};
  auto s = spec_for(p, 0.25, 21, "xx,yy,yz");
  LayerFrame a = random_layer(p, 80, 11), b = a;
  for (auto &u : b.u) u = {u[1], -u[0], 0.5 * u[2]};  // another velocity set, same grains
  auto fft = make_correlator(s, Kernel::fft);
  CorrelationSums sa, sb, ma, mb;
  for (auto *x : {&sa, &sb, &ma, &mb}) x->reset(s);
  fft->accumulate(a, sa);
  fft->accumulate(b, sb);
  fft->accumulate_many(a.x, a.y, {&a.u, &b.u}, {&ma, &mb});
  EXPECT_LT(relative_difference(ma, sa), 1e-14);
  EXPECT_LT(relative_difference(mb, sb), 1e-14);
  EXPECT_EQ(ma.frames, 1);
}

TEST(Kernels, AutoPicksFftForPaperSizedLayersAndDirectForTinyOnes) {
  // measured (docs/benchmarks.md): at 420 grains on 20 x 20 the fft kernel is 23x faster, for
  // every component set; a handful of grains is cheaper pair by pair
  for (const char *comps : {"all", "yy", "xx,yz"}) {
    auto s = spec_for(PeriodicPlane{0, 0, 20, 20}, 0.25, 41, comps);
    EXPECT_EQ(choose_kernel(s, 420), Kernel::fft) << comps;
    EXPECT_EQ(choose_kernel(s, 5), Kernel::direct) << comps;
  }
}

namespace {
double mixed_difference(const CorrelationSums &a, const CorrelationSums &b) {
  double diff = 0, scale = 0;
  for (size_t i = 0; i < b.mixed.size(); ++i) {
    diff = std::max(diff, std::fabs(a.mixed[i] - b.mixed[i]));
    scale = std::max(scale, std::fabs(b.mixed[i]));
  }
  return diff / scale;
}
}  // namespace

TEST(Kernels, MixedSumsMatchBruteForceAndGiveTheShiftedNumerator) {
  PeriodicPlane p{-1.0, 0.5, 11.0, 9.0};
  auto s = spec_for(p, 0.25, 19, "all");
  s.mixed_sums = true;
  std::vector<LayerFrame> frames{random_layer(p, 110, 7)};
  auto brute = run(s, Kernel::brute_force, frames);
  ASSERT_EQ(brute.mixed.size(), brute.numerator.size());
  EXPECT_LT(mixed_difference(run(s, Kernel::direct, frames), brute), 1e-12);
  EXPECT_LT(mixed_difference(run(s, Kernel::fft, frames), brute), 1e-7);
  // the identity the time-averaged mean rests on: u + delta gives N + delta M + delta^2 D,
  // checked against a brute-force run on the shifted velocities
  const Vec3 delta{0.3, -0.7, 0.2};
  LayerFrame shifted = frames[0];
  for (auto &u : shifted.u)
    for (int b = 0; b < 3; ++b) u[b] += delta[b];
  auto direct = run(s, Kernel::brute_force, {shifted});
  for (size_t c = 0; c < s.components.size(); ++c)
    for (int k = 0; k < s.nr; ++k) {
      const int a = s.components[c].alpha, b = s.components[c].beta;
      const size_t i = c * s.nr + k;
      const double predicted = brute.numerator[i] + delta[b] * brute.mixed[i] +
                               delta[b] * delta[b] * brute.denominator[a * s.nr + k];
      EXPECT_NEAR(direct.numerator[i], predicted,
                  1e-10 * std::fabs(direct.denominator[a * s.nr + k]));
    }
  // without the request the kernels keep no mixed sums (and do not compute them)
  s.mixed_sums = false;
  EXPECT_TRUE(run(s, Kernel::fft, frames).mixed.empty());
}

TEST(Fft, TheTwoDimensionalMapMatchesBruteForceAtEveryWindowPoint) {
  PeriodicPlane p{0.0, -1.0, 10.0, 8.0};
  auto s = spec_for(p, 0.25, 9, "xx,yz");  // velocity components x and z used, y not
  s.map_half = 1.5;
  std::vector<LayerFrame> frames{random_layer(p, 90, 11), random_layer(p, 90, 12)};
  auto fft = run(s, Kernel::fft, frames);
  const MapGrid g = map_grid(s);
  ASSERT_GE(g.kx, 3);
  ASSERT_EQ(fft.map_denominator.size(), static_cast<size_t>(g.cells()));
  const double w2 = s.width * s.width, norm = 1.0 / (2 * M_PI * w2);
  double scale = 0, worst = 0;
  for (double v : fft.map_denominator) scale = std::max(scale, std::fabs(v));
  for (int i = 0; i < g.nx(); ++i)
    for (int j = 0; j < g.ny(); ++j) {
      const double dx = (i - g.kx) * g.hx, dy = (j - g.ky) * g.hy;
      double den = 0, num[3] = {0, 0, 0};
      for (const auto &f : frames)
        for (size_t a = 0; a < f.x.size(); ++a)
          for (size_t b = 0; b < f.x.size(); ++b) {
            const double sx = PeriodicPlane::minimum_image(f.x[a] - f.x[b] + dx, p.lx);
            const double sy = PeriodicPlane::minimum_image(f.y[a] - f.y[b] + dy, p.ly);
            const double w = norm * std::exp(-(sx * sx + sy * sy) / (2 * w2));
            den += w;
            for (int v = 0; v < 3; ++v) num[v] += w * f.u[a][v] * f.u[b][v];
          }
      const int cell = i * g.ny() + j;
      worst = std::max(worst, std::fabs(fft.map_denominator[cell] - den));
      worst = std::max(worst, std::fabs(fft.map_numerator[0 * g.cells() + cell] - num[0]));
      worst = std::max(worst, std::fabs(fft.map_numerator[2 * g.cells() + cell] - num[2]));
      EXPECT_EQ(fft.map_numerator[1 * g.cells() + cell], 0);  // y: no component asked for it
    }
  EXPECT_LT(worst / scale, s.fft_tolerance);
  // the map's row through dy = 0 is the 1-d C_xx(r) where r falls on the grid: r = 0
  const int centre = g.kx * g.ny() + g.ky;
  EXPECT_NEAR(fft.map_numerator[centre], fft.numerator[0], 1e-9 * scale);
  EXPECT_NEAR(fft.map_denominator[centre], fft.denominator[0], 1e-9 * scale);
  // only the fft kernel makes maps
  EXPECT_THROW(make_correlator(s, Kernel::direct), std::invalid_argument);
}
