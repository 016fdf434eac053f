// The block's shape, accessors, accumulation and histogram binning, against hand counts.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "block.h"
#include "random.h"
#include "runfile.h"

using namespace chutecorr;

TEST(HistogramBin, EdgesBelongToTheBinAboveAndTheTopEdgeIsOutside) {
  // 4 bins over [-2, 2): [-2,-1) [-1,0) [0,1) [1,2)
  EXPECT_EQ(histogram_bin(-2.0, 2.0, 4), 0);
  EXPECT_EQ(histogram_bin(-1.0, 2.0, 4), 1);
  EXPECT_EQ(histogram_bin(-0.0, 2.0, 4), 2);
  EXPECT_EQ(histogram_bin(0.999, 2.0, 4), 2);
  EXPECT_EQ(histogram_bin(1.999999, 2.0, 4), 3);
  EXPECT_EQ(histogram_bin(2.0, 2.0, 4), -1);
  EXPECT_EQ(histogram_bin(-2.000001, 2.0, 4), -1);
}

TEST(HistogramBin, HugeAndNonFiniteValuesAreOutsideWithoutOverflow) {
  // a cast of floor(1e300) to int would be undefined behaviour; the bin is checked first
  EXPECT_EQ(histogram_bin(1e300, 5.0, 100), -1);
  EXPECT_EQ(histogram_bin(-1e300, 5.0, 100), -1);
  EXPECT_EQ(histogram_bin(std::numeric_limits<double>::infinity(), 5.0, 100), -1);
  EXPECT_EQ(histogram_bin(std::nan(""), 5.0, 100), -1);
}

namespace {
Block shaped(int nlags, int ncomp, int nr, int nhist, int nz) {
  Block b;
  b.resize({nlags, ncomp, nr, nhist, nz});
  return b;
}
}  // namespace

TEST(Block, AccessorsFollowTheDocumentedLayout) {
  // docs/run-file.md: corr/numerator [lag][comp][r], corr/denominator [lag][alpha][r],
  // layer/vbar and layer/u2 [lag][3], hist/u [lag][3][bin], profile/v2 [z][3]
  Block b = shaped(3, 4, 5, 6, 7);
  EXPECT_EQ(b.corr_numerator.size(), 3u * 4 * 5);
  EXPECT_EQ(b.corr_denominator.size(), 3u * 2 * 5);
  EXPECT_EQ(b.hist.size(), 3u * 3 * 6);
  EXPECT_EQ(b.profile_v2.size(), 7u * 3);
  b.numerator(2, 1, 3) = 1;
  b.denominator(1, 1, 4) = 2;
  b.vbar(2, 0) = 3;
  b.u2(1, 2) = 4;
  b.hist_count(2, 1, 5) = 5;
  b.profile_temperature(6, 2) = 6;
  EXPECT_EQ(b.corr_numerator[(2 * 4 + 1) * 5 + 3], 1);
  EXPECT_EQ(b.corr_denominator[(1 * 2 + 1) * 5 + 4], 2);
  EXPECT_EQ(b.layer_vbar[3 * 2 + 0], 3);
  EXPECT_EQ(b.layer_u2[3 * 1 + 2], 4);
  EXPECT_EQ(b.hist[(2 * 3 + 1) * 6 + 5], 5);
  EXPECT_EQ(b.profile_v2[3 * 6 + 2], 6);
}

TEST(Block, OptionalArraysExistOnlyWhenAskedFor) {
  Block b = shaped(1, 1, 1, 0, 0);
  EXPECT_TRUE(b.hist.empty());
  EXPECT_TRUE(b.profile_volume.empty());
  int names = 0;
  for (const BlockArray &a : Block::arrays({1, 1, 1, 0, 0}))
    names +=
        std::string(a.name).rfind("hist", 0) == 0 || std::string(a.name).rfind("profile", 0) == 0;
  EXPECT_EQ(names, 0);
  EXPECT_EQ(Block::arrays({1, 1, 1, 8, 2}).size(), Block::arrays({1, 1, 1, 0, 0}).size() + 5);
}

TEST(Block, CorrelationIsTheRatioAndNaNWithoutWeight) {
  Block b = shaped(1, 2, 3, 0, 0);
  b.numerator(0, 1, 2) = 0.6;
  b.denominator(0, 1, 2) = 2.0;
  EXPECT_DOUBLE_EQ(b.correlation(0, 1, 1, 2), 0.3);
  EXPECT_TRUE(std::isnan(b.correlation(0, 1, 0, 2)));
}

TEST(Block, FramesAccumulateSumsAndLayerStatistics) {
  CorrelationSpec spec;
  spec.nr = 3;
  spec.components = parse_components("xx,yy");
  Block b = shaped(2, 2, 3, 0, 0);
  CorrelationSums s;
  s.reset(spec);
  for (size_t i = 0; i < s.numerator.size(); ++i) s.numerator[i] = 1.0 + i;
  for (size_t i = 0; i < s.denominator.size(); ++i) s.denominator[i] = 10.0 + i;
  LayerVelocities v;
  v.count = 7;
  v.mean = {1, 2, 3};
  v.mean_square = {0.5, 0.25, 0.125};
  b.begin_sample(100);
  b.add_frame(1, s, v);
  b.begin_sample(200);
  b.add_frame(1, s, v);
  EXPECT_EQ(b.samples, 2);
  EXPECT_EQ(b.step_first, 100);
  EXPECT_EQ(b.step_last, 200);
  // CorrelationSums: numerator[c * nr + k], denominator[alpha * nr + k]
  EXPECT_EQ(b.numerator(1, 1, 2), 2 * (1.0 + 1 * 3 + 2));
  EXPECT_EQ(b.denominator(1, 0, 1), 2 * (10.0 + 1));
  EXPECT_EQ(b.numerator(0, 1, 2), 0);  // the other lag is untouched
  EXPECT_EQ(b.corr_frames[1], 2);
  EXPECT_EQ(b.layer_samples[0], 0);
  EXPECT_EQ(b.layer_count[1], 14);
  EXPECT_EQ(b.vbar(1, 2), 6);
  EXPECT_EQ(b.u2(1, 1), 0.5);
  CorrelationSpec other = spec;
  other.nr = 4;
  CorrelationSums wrong;
  wrong.reset(other);
  EXPECT_THROW(b.add_frame(0, wrong, v), std::invalid_argument);
}

TEST(Block, InstantaneousFluctuationsCountOnlyNonEmptyLayers) {
  Block b = shaped(1, 1, 1, 0, 0);
  LayerVelocities empty, full;
  full.count = 3;
  full.mean_square = {1, 2, 3};
  b.add_instant(empty);
  b.add_instant(full);
  b.add_instant(full);
  EXPECT_EQ(b.layer_u2_inst[3], 2);
  EXPECT_EQ(b.layer_u2_inst[1], 4);
}

TEST(Block, VelocityHistogramMatchesAHandCount) {
  // sigma_x = 2, sigma_y = 1, sigma_z = 0 (no counts); 4 bins over [-2, 2) in units of sigma
  Block b = shaped(2, 1, 1, 4, 0);
  std::vector<Vec3> u = {
      {-3.9, 0.5, 0}, {-0.1, -1.5, 0}, {1.0, 1.99, 0}, {4.0, 2.0, 0}, {9, -9, 0}};
  b.add_velocity_histogram(1, u, {4.0, 1.0, 0.0}, 2.0);
  // x / 2: -1.95 -0.05 0.5 2.0(out) 4.5(out) -> bins 0 1 2
  EXPECT_EQ(b.hist_count(1, 0, 0), 1);
  EXPECT_EQ(b.hist_count(1, 0, 1), 1);
  EXPECT_EQ(b.hist_count(1, 0, 2), 1);
  EXPECT_EQ(b.hist_count(1, 0, 3), 0);
  // y: 0.5 -1.5 1.99 2.0(out) -9(out) -> bins 2 0 3
  EXPECT_EQ(b.hist_count(1, 1, 0), 1);
  EXPECT_EQ(b.hist_count(1, 1, 1), 0);
  EXPECT_EQ(b.hist_count(1, 1, 2), 1);
  EXPECT_EQ(b.hist_count(1, 1, 3), 1);
  double z = 0, lag0 = 0;
  for (int i = 0; i < 4; ++i) {
    z += b.hist_count(1, 2, i);
    for (int a = 0; a < 3; ++a) lag0 += b.hist_count(0, a, i);
  }
  EXPECT_EQ(z, 0);
  EXPECT_EQ(lag0, 0);
}

TEST(Block, AddingBlocksOfAnotherShapeThrows) {
  Block a = shaped(1, 2, 3, 0, 0), b = shaped(1, 2, 4, 0, 0), c = shaped(1, 2, 3, 0, 0);
  c.numerator(0, 1, 2) = 1;
  c.samples = 5;
  c.step_first = 10;
  c.step_last = 20;
  EXPECT_THROW(a.add(b), RunFileError);
  a.add(c);
  a.add(c);
  EXPECT_EQ(a.numerator(0, 1, 2), 2);
  EXPECT_EQ(a.samples, 10);
  EXPECT_EQ(a.step_first, 10);
}

TEST(CorrelationColumns, LayoutOfTheComputeArray) {
  // all six: per lag 6 numerators then the x and y denominators
  CorrelationColumns all(parse_components("all"));
  EXPECT_EQ(all.per_lag(), 8);
  EXPECT_EQ(all.count(2), 17);
  EXPECT_EQ(all.numerator(1, 4), 1 + 8 + 4);
  EXPECT_EQ(all.denominator(0, 0), 7);
  EXPECT_EQ(all.denominator(1, 1), 1 + 8 + 7);
  // yy alone: one numerator, the y denominator right after it, no x denominator
  CorrelationColumns yy(parse_components("yy"));
  EXPECT_EQ(yy.per_lag(), 2);
  EXPECT_EQ(yy.numerator(2, 0), 5);
  EXPECT_EQ(yy.denominator(2, 1), 6);
  EXPECT_EQ(yy.denominator(2, 0), -1);
  // xz alone: the x denominator
  CorrelationColumns xz(parse_components("xz"));
  EXPECT_EQ(xz.denominator(0, 0), 2);
  EXPECT_EQ(xz.denominator(0, 1), -1);
}

namespace {
// A layer frame with positions and raw velocities whose layer mean fluctuates from frame to
// frame (the situation of the paper's Fig. frame_surf).
LayerFrame drifting_frame(const PeriodicPlane &p, int n, int t, std::uint64_t seed) {
  Random rng(seed);
  LayerFrame f;
  const Vec3 mean{1.0 + 0.4 * std::sin(1.3 * t), 0.2 * std::cos(0.7 * t), -0.1 * t};
  for (int i = 0; i < n; ++i) {
    f.x.push_back(rng.uniform(p.xlo, p.xlo + p.lx));
    f.y.push_back(rng.uniform(p.ylo, p.ylo + p.ly));
    f.u.push_back({mean[0] + std::sin(f.x.back()) + rng.uniform(-0.3, 0.3),
                   mean[1] + std::cos(f.y.back()) + rng.uniform(-0.3, 0.3),
                   mean[2] + rng.uniform(-1, 1)});
  }
  return f;
}
}  // namespace

TEST(Block, TimeAveragedMeanIsExactAgainstBruteForceOnTheShiftedVelocities) {
  const PeriodicPlane plane{0, 0, 9, 8};
  CorrelationSpec spec;
  spec.plane = plane;
  spec.dr = 0.5;
  spec.nr = 9;
  spec.components = parse_components("all");
  spec.mixed_sums = true;
  auto kernel = make_correlator(spec, Kernel::direct);
  const int frames = 6;
  std::vector<LayerFrame> raw;
  for (int t = 0; t < frames; ++t) raw.push_back(drifting_frame(plane, 40, t, 100 + t));
  // the blocks as fix chute/h5 fills them: u = v - vbar(t), plus the time-mean terms; two blocks
  BlockShape shape{1, 6, spec.nr, 0, 0, true};
  Block first, second;
  first.resize(shape);
  second.resize(shape);
  Vec3 time_mean{0, 0, 0};
  for (int t = 0; t < frames; ++t) {
    LayerVelocities v = layer_fluctuations(raw[t].u, true);
    for (int a = 0; a < 3; ++a) time_mean[a] += v.mean[a] / frames;
    LayerFrame f{raw[t].x, raw[t].y, v.u};
    CorrelationSums s;
    s.reset(spec);
    kernel->accumulate(f, s);
    Block &b = t < 4 ? first : second;
    b.begin_sample(t);
    b.add_frame(0, s, v);
    b.add_time_mean_terms(0, s, v, spec.components);
  }
  Block all = first;
  all.add(second);
  // the reference: brute force on u = v - Vbar, Vbar the mean over all frames
  CorrelationSpec plain = spec;
  plain.mixed_sums = false;
  auto brute = make_correlator(plain, Kernel::brute_force);
  CorrelationSums reference;
  reference.reset(plain);
  for (int t = 0; t < frames; ++t) {
    LayerFrame f = raw[t];
    for (auto &u : f.u)
      for (int a = 0; a < 3; ++a) u[a] -= time_mean[a];
    brute->accumulate(f, reference);
  }
  double largest_change = 0;
  for (int c = 0; c < 6; ++c) {
    const int alpha = spec.components[c].alpha, beta = spec.components[c].beta;
    for (int k = 0; k < spec.nr; ++k) {
      const double expected = reference.correlation(plain, c, k);
      EXPECT_NEAR(all.time_mean_correlation(0, c, alpha, beta, k), expected,
                  1e-10 * (1 + std::fabs(expected)))
          << spec.components[c].name() << " k " << k;
      largest_change =
          std::max(largest_change, std::fabs(expected - all.correlation(0, c, alpha, k)));
    }
  }
  EXPECT_GT(largest_change, 0.01);  // the two means differ measurably on these frames
  Block plain_block;
  plain_block.resize({1, 6, spec.nr, 0, 0});
  EXPECT_THROW(plain_block.time_mean_correlation(0, 0, 0, 0, 0), std::logic_error);
}
