// The block's shape, accessors, accumulation and histogram binning, against hand counts.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "block.h"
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
