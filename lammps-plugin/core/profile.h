// Depth profiles of a chute: volume fraction phi(z) from the exact volume of each sphere inside
// each slab (not from counting centres, which is biased near the base and the surface), and the
// mean downslope velocity and granular temperature of the grains whose centres lie in a slab.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

namespace chutecorr {

// Volume of a sphere of radius r centred at zc between the planes z = a and z = b (a < b).
// Inline: the profiles call it for every grain and bin of every sample (a call through the
// plugin's PLT each time, issue #12).
inline double sphere_slab_volume(double r, double zc, double a, double b) {
  const double lo = std::max(a - zc, -r), hi = std::min(b - zc, r);
  if (hi <= lo) return 0.0;
  // integral of pi (r^2 - s^2) ds from lo to hi
  auto prim = [r](double s) { return r * r * s - s * s * s / 3.0; };
  return M_PI * (prim(hi) - prim(lo));
}

struct ProfileGrid {
  double zlo = 0;    // lower edge of the first bin (relative to the base top)
  double bin = 0.9;  // bin width
  int nbins = 0;
  double centre(int i) const { return zlo + (i + 0.5) * bin; }
  // fix chute/h5's "profile bin|none" (none: bin 0): true if the current keyword was it
  bool parse_keyword(class KeywordArgs &a);
};

// One sample's sums: add each grain, then fold the velocity moments into temperature sums.
// The sums are exact: every grain's terms are rounded once to fixed point (volume to 2^-40,
// v and v^2 to 2^-32) and added as integers, so that partial samples from any number of ranks
// add up, in any order, to the same bits as one rank's sum (fix chute/h5 on 1 and 2 ranks writes
// identical profiles for one trajectory). A term or a sum beyond the integers' range throws
// std::overflow_error (|v| above ~1400 sqrt(g d), or a bin's sum beyond 2^62), never wraps.
class ProfileSample {
 public:
  explicit ProfileSample(const ProfileGrid &g);
  void add(double z, double radius, const double v[3]);
  // Per-bin sums for this sample: volume, count, sum v_x, and sum over grains of
  // (v_a - mean_a)^2 for a = x, y, z (mean over the bin's grains in this sample).
  void finish(std::vector<double> &volume, std::vector<double> &count, std::vector<double> &vx,
              std::vector<double> &v2) const;
  // Raw fixed-point sums, so that partial samples from several ranks can be added (as integers,
  // MPI_INT64_T) before finish(); add_raw() adds another partial, checked like add().
  std::vector<long long> &raw() { return raw_; }
  const std::vector<long long> &raw() const { return raw_; }
  void add_raw(const std::vector<long long> &other);
  // the largest |sum| a rank's partial may hold so that NRANKS partials cannot overflow
  static long long partial_limit(int nranks);
  // grains whose centre is at or above the top of the last bin: in no bin (the grid ends where
  // the box top was when it was made, and a thrown grain can rise beyond it)
  long long above_top() const { return raw_.back(); }

 private:
  ProfileGrid grid_;
  // per bin: volume, count, sum v[3], sum v^2[3], in fixed point; then the count above the top
  std::vector<long long> raw_;
};

}  // namespace chutecorr
