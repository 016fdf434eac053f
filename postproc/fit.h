// Fits of the paper (Baran et al. 2006): correlation lengths from the log-linear decay of
// C(r)/C(0) (Sec. II.B, Eq. (9)), Pouliquen's L at C = 0.07 C(0), and the local shear rate of a
// profile.
#pragma once
#include <vector>

namespace chutecorr {

struct ExponentialFit {
  double lambda = 0;    // correlation length: C(r) = C0 exp(-r / lambda)
  double c0_fit = 0;    // C0 from the intercept, relative to the measured C(0)
  double residual = 0;  // rms residual of ln(C/C(0)) over the fitted points
  int points = 0;
  bool ok = false;  // false: too few points, or a non-positive C among them
};

// Least-squares line through (r_k, ln(C_k / C_0)) for the points with r in [rmin, rmax] and
// at most `points` of them (counted from the smallest r). c[0] must be C(r = 0).
ExponentialFit fit_exponential(const std::vector<double> &r, const std::vector<double> &c,
                               int points, double rmin = 0, double rmax = 1e300);

// First r where C falls to fraction * C(0), linearly interpolated; NaN if it never does.
double decay_length(const std::vector<double> &r, const std::vector<double> &c,
                    double fraction = 0.07);

struct LocalSlope {
  double value = 0, slope = 0;
  int points = 0;
  bool ok = false;
};

// Value and derivative at z0 of the least-squares polynomial through the (z, v) points within
// `half_window` of z0: cubic from six points on, quadratic from three, a line from two.
LocalSlope local_fit(const std::vector<double> &z, const std::vector<double> &v, double z0,
                     double half_window);

// Linear interpolation of y against ln(x) at x0 (x increasing, positive); extrapolates from the
// nearest pair outside the range and sets *extrapolated.
double interpolate_log(const std::vector<double> &x, const std::vector<double> &y, double x0,
                       bool *extrapolated = nullptr);

}  // namespace chutecorr
