#include "fit.h"

#include <Eigen/Dense>
#include <cmath>

namespace chutecorr {

ExponentialFit fit_exponential(const std::vector<double> &r, const std::vector<double> &c,
                               int points, double rmin, double rmax) {
  ExponentialFit out;
  if (c.empty() || r.size() != c.size() || !(c[0] > 0)) return out;
  std::vector<double> xs, ys;
  for (size_t k = 0; k < r.size() && static_cast<int>(xs.size()) < points; ++k) {
    if (r[k] < rmin - 1e-12 || r[k] > rmax + 1e-12) continue;
    if (!(c[k] > 0)) return out;  // ln of a non-positive value: no fit
    xs.push_back(r[k]);
    ys.push_back(std::log(c[k] / c[0]));
  }
  out.points = static_cast<int>(xs.size());
  if (out.points < 2) return out;
  Eigen::MatrixXd a(out.points, 2);
  Eigen::VectorXd b(out.points);
  for (int i = 0; i < out.points; ++i) {
    a(i, 0) = 1.0;
    a(i, 1) = xs[i];
    b(i) = ys[i];
  }
  Eigen::Vector2d p = a.colPivHouseholderQr().solve(b);
  if (!(p(1) < 0)) return out;  // not decaying
  out.lambda = -1.0 / p(1);
  out.c0_fit = std::exp(p(0));
  out.residual = std::sqrt((a * p - b).squaredNorm() / out.points);
  out.ok = true;
  return out;
}

double decay_length(const std::vector<double> &r, const std::vector<double> &c, double fraction) {
  if (c.empty() || !(c[0] > 0)) return NAN;
  double target = fraction * c[0];
  for (size_t k = 1; k < c.size(); ++k)
    if (c[k] <= target) {
      double t = (c[k - 1] - target) / (c[k - 1] - c[k]);
      return r[k - 1] + t * (r[k] - r[k - 1]);
    }
  return NAN;
}

LocalSlope local_fit(const std::vector<double> &z, const std::vector<double> &v, double z0,
                     double half_window) {
  LocalSlope out;
  std::vector<double> zs, vs;
  for (size_t i = 0; i < z.size(); ++i)
    if (std::fabs(z[i] - z0) <= half_window && std::isfinite(v[i])) {
      zs.push_back(z[i] - z0);
      vs.push_back(v[i]);
    }
  out.points = static_cast<int>(zs.size());
  if (out.points < 2) return out;
  // cubic from six points on (its slope at z0 has no z^3 bias), quadratic from three, else a line
  int terms = out.points >= 6 ? 4 : out.points >= 3 ? 3 : 2;
  Eigen::MatrixXd a(out.points, terms);
  Eigen::VectorXd b(out.points);
  for (int i = 0; i < out.points; ++i) {
    for (int t = 0; t < terms; ++t) a(i, t) = std::pow(zs[i], t);
    b(i) = vs[i];
  }
  Eigen::VectorXd p = a.colPivHouseholderQr().solve(b);
  out.value = p(0);
  out.slope = p(1);
  out.ok = true;
  return out;
}

double interpolate_log(const std::vector<double> &x, const std::vector<double> &y, double x0,
                       bool *extrapolated) {
  if (extrapolated) *extrapolated = false;
  size_t n = x.size();
  if (n == 0) return NAN;
  if (n == 1) {
    if (extrapolated) *extrapolated = x[0] != x0;
    return y[0];
  }
  size_t k = 1;
  while (k < n - 1 && x[k] < x0) ++k;
  if (extrapolated) *extrapolated = x0 < x[0] || x0 > x[n - 1];
  double t = (std::log(x0) - std::log(x[k - 1])) / (std::log(x[k]) - std::log(x[k - 1]));
  return y[k - 1] + t * (y[k] - y[k - 1]);
}

}  // namespace chutecorr
