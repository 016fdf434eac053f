#include "profile.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "keyword_args.h"

namespace chutecorr {

bool ProfileGrid::parse_keyword(KeywordArgs &a) {
  if (!a.is("profile", 1)) return false;
  if (std::string(a.text(1)) == "none") {
    bin = 0;
    return true;
  }
  const std::string message =
      std::string("profile bin must be at least 0.001 (or none), got ") + a.text(1);
  bin = a.number_or(1, message);
  if (!(bin >= 1e-3)) a.fail(message);
  return true;
}

double sphere_slab_volume(double r, double zc, double a, double b) {
  double lo = std::max(a - zc, -r), hi = std::min(b - zc, r);
  if (hi <= lo) return 0.0;
  // integral of pi (r^2 - s^2) ds from lo to hi
  auto prim = [r](double s) { return r * r * s - s * s * s / 3.0; };
  return M_PI * (prim(hi) - prim(lo));
}

ProfileSample::ProfileSample(const ProfileGrid &g) : grid_(g), raw_(8 * g.nbins, 0.0) {}

void ProfileSample::add(double z, double radius, const double v[3]) {
  if (grid_.nbins <= 0) return;
  int first = std::max(0, static_cast<int>(std::floor((z - radius - grid_.zlo) / grid_.bin)));
  int last =
      std::min(grid_.nbins - 1, static_cast<int>(std::floor((z + radius - grid_.zlo) / grid_.bin)));
  for (int i = first; i <= last; ++i) {
    double a = grid_.zlo + i * grid_.bin;
    raw_[8 * i] += sphere_slab_volume(radius, z, a, a + grid_.bin);
  }
  int c = static_cast<int>(std::floor((z - grid_.zlo) / grid_.bin));
  if (c < 0 || c >= grid_.nbins) return;
  double *p = &raw_[8 * c];
  p[1] += 1;
  for (int k = 0; k < 3; ++k) {
    p[2 + k] += v[k];
    p[5 + k] += v[k] * v[k];
  }
}

void ProfileSample::finish(std::vector<double> &volume, std::vector<double> &count,
                           std::vector<double> &vx, std::vector<double> &v2) const {
  for (int i = 0; i < grid_.nbins; ++i) {
    const double *p = &raw_[8 * i];
    volume[i] += p[0];
    count[i] += p[1];
    vx[i] += p[2];
    if (p[1] > 0)
      for (int k = 0; k < 3; ++k) v2[3 * i + k] += p[5 + k] - p[2 + k] * p[2 + k] / p[1];
  }
}

}  // namespace chutecorr
