// The shape of a velocity PDF from its histogram (the paper's Appendix A: "a simple Gaussian
// distribution is observed in all cases, such that the variance completely characterizes the
// fluctuations"): variance and kurtosis of the binned variable s = u / sigma, with Sheppard's
// corrections for the bin width, and the fraction of counts beyond 3 (0.0027 for a Gaussian).
#pragma once
#include <cmath>
#include <vector>

namespace chutecorr {

struct PdfShape {
  double variance = NAN;  // of s; 1 if sigma is the rms of the same samples
  double kurtosis = NAN;  // <s^4> / <s^2>^2: 3 for a Gaussian, 6 for an exponential (Laplace)
  double beyond_3 = NAN;  // fraction of the counts in bins whose centre lies beyond |s| = 3
  double count = 0;
  // what the bins cannot tell is NaN above, and said here: beyond_3 needs bins to reach past
  // |s| = 3 with an edge there (hist 10 1e300 made every count "beyond 3": 1.0); the kurtosis
  // needs bins no wider than sigma reaching |s| = 4 (Sheppard's corrections, the tails)
  bool resolves_beyond_3 = true, resolves_kurtosis = true;
};

// `counts` in equal bins of width `width` centred at `centres` (over [-range, range): range =
// the outermost centre + width/2); NaN fields if there are none, or if the bins cannot tell.
PdfShape pdf_shape(const std::vector<double> &centres, const std::vector<double> &counts,
                   double width);

constexpr double kGaussianKurtosis = 3.0;
constexpr double kGaussianBeyond3 = 0.0026998;  // erfc(3 / sqrt 2)

}  // namespace chutecorr
