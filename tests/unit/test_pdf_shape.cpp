// The PDF shape of Appendix A from binned counts, against distributions with known moments.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "pdf_shape.h"

using namespace chutecorr;

namespace {
// Counts of `total` samples of a distribution with CDF `cdf` in `n` bins over [-range, range)
PdfShape binned(const std::function<double(double)> &cdf, int n, double range, double total) {
  const double w = 2 * range / n;
  std::vector<double> centres, counts;
  for (int i = 0; i < n; ++i) {
    const double lo = -range + i * w;
    centres.push_back(lo + w / 2);
    counts.push_back(total * (cdf(lo + w) - cdf(lo)));
  }
  return pdf_shape(centres, counts, w);
}
double gaussian_cdf(double s) {
  return 0.5 * std::erfc(-s / std::sqrt(2.0));
}
double laplace_cdf(double s) {  // unit variance: scale 1/sqrt(2)
  const double b = 1 / std::sqrt(2.0);
  return s < 0 ? 0.5 * std::exp(s / b) : 1 - 0.5 * std::exp(-s / b);
}
}  // namespace

TEST(PdfShape, GaussianBinsGiveKurtosisThreeAndTheGaussianTail) {
  // fix chute/h5's default histogram: 60 bins over [-6, 6)
  PdfShape g = binned(gaussian_cdf, 60, 6, 1e6);
  EXPECT_NEAR(g.variance, 1.0, 1e-4);  // Sheppard's correction removes the bin width's h^2/12
  EXPECT_NEAR(g.kurtosis, kGaussianKurtosis, 2e-3);
  EXPECT_NEAR(g.beyond_3, kGaussianBeyond3, 1e-6);  // bin edges at +-3: the exact tail
  // coarse bins: the correction still holds to a few 1e-3
  EXPECT_NEAR(binned(gaussian_cdf, 12, 6, 1e6).kurtosis, 3.0, 0.02);
}

TEST(PdfShape, AnExponentialPdfIsTold) {
  PdfShape l = binned(laplace_cdf, 120, 12, 1e6);
  EXPECT_NEAR(l.variance, 1.0, 2e-3);
  EXPECT_NEAR(l.kurtosis, 6.0, 0.05);
  EXPECT_NEAR(l.beyond_3, std::exp(-3 * std::sqrt(2.0)), 1e-4);
}

// Bins that cannot tell a quantity give NaN for it, not a number: 10 bins over [-1e300, 1e300)
// put every count "beyond 3" (1.0 for a Gaussian's 0.0027), 30 bins over [-2, 2) none (0), and
// bins wider than sigma no kurtosis worth the name.
TEST(PdfShape, BinsThatCannotTellAQuantityGiveNaNForIt) {
  PdfShape huge = binned(gaussian_cdf, 10, 1e300, 1e6);
  EXPECT_TRUE(std::isnan(huge.beyond_3));
  EXPECT_TRUE(std::isnan(huge.kurtosis));
  EXPECT_FALSE(huge.resolves_beyond_3);
  PdfShape narrow = binned(gaussian_cdf, 30, 2, 1e6);
  EXPECT_TRUE(std::isnan(narrow.beyond_3));
  EXPECT_TRUE(std::isnan(narrow.kurtosis));
  PdfShape off_edge = binned(gaussian_cdf, 61, 6, 1e6);  // no edge at +-3
  EXPECT_TRUE(std::isnan(off_edge.beyond_3));
  EXPECT_NEAR(off_edge.kurtosis, 3.0, 2e-3);
  PdfShape wide = binned(gaussian_cdf, 4, 6, 1e6);  // bins of 3 sigma
  EXPECT_TRUE(std::isnan(wide.kurtosis));
  EXPECT_NEAR(wide.beyond_3, kGaussianBeyond3, 1e-6);               // an edge at 3 still
  EXPECT_TRUE(binned(gaussian_cdf, 60, 6, 1e6).resolves_beyond_3);  // the default tells both
  EXPECT_TRUE(binned(gaussian_cdf, 60, 6, 1e6).resolves_kurtosis);
}

TEST(PdfShape, NoCountsGiveNaN) {
  PdfShape e = pdf_shape({-0.5, 0.5}, {0, 0}, 1);
  EXPECT_TRUE(std::isnan(e.kurtosis));
  EXPECT_TRUE(std::isnan(e.beyond_3));
}
