#include "profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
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

namespace {
constexpr double kVolumeScale = 1099511627776.0;        // 2^40
constexpr double kMomentScale = 4294967296.0;           // 2^32
constexpr double kExact = 9007199254740992.0;           // 2^53: doubles are exact integers below it
constexpr long long kSumLimit = 4611686018427387904LL;  // 2^62
// slot k of a bin: 0 volume, 1 count, 2-4 sum v, 5-7 sum v^2
double scale_of(int k) {
  return k == 0 ? kVolumeScale : (k == 1 ? 1.0 : kMomentScale);
}

[[noreturn]] __attribute__((noinline)) void beyond_range(double x) {
  throw std::overflow_error("profile term " + KeywordArgs::show(x) +
                            " is beyond the profile's fixed-point range");
}

// the throw kept out of line, so that this inlines into the loop over grains
inline long long to_fixed(double x, double scale) {
  const double f = std::nearbyint(x * scale);
  if (!(std::fabs(f) < kExact)) beyond_range(x);
  return static_cast<long long>(f);
}

void add_checked(long long &sum, long long term) {
  long long out = 0;
  if (__builtin_add_overflow(sum, term, &out) || out > kSumLimit || out < -kSumLimit)
    throw std::overflow_error("a profile bin's sum is beyond the profile's fixed-point range");
  sum = out;
}
}  // namespace

ProfileSample::ProfileSample(const ProfileGrid &g) : grid_(g), raw_(8 * g.nbins + 1, 0) {}

long long ProfileSample::partial_limit(int nranks) {
  return kSumLimit / std::max(1, nranks);
}

void ProfileSample::add(double z, double radius, const double v[3]) {
  if (grid_.nbins <= 0) return;
  // the bins the sphere overlaps, clamped as doubles (a grain thrown far up is beyond an int)
  const double lowest = std::floor((z - radius - grid_.zlo) / grid_.bin);
  const double highest = std::floor((z + radius - grid_.zlo) / grid_.bin);
  const int first = static_cast<int>(std::max(0.0, lowest));
  const int last = static_cast<int>(std::min(grid_.nbins - 1.0, highest));
  for (int i = first; i <= last; ++i) {
    double a = grid_.zlo + i * grid_.bin;
    add_checked(raw_[8 * i],
                to_fixed(sphere_slab_volume(radius, z, a, a + grid_.bin), kVolumeScale));
  }
  const double centre_bin = std::floor((z - grid_.zlo) / grid_.bin);  // (a double, as above)
  if (centre_bin >= grid_.nbins) add_checked(raw_.back(), 1);
  if (!(centre_bin >= 0 && centre_bin < grid_.nbins)) return;
  const int c = static_cast<int>(centre_bin);
  long long *p = &raw_[8 * c];
  add_checked(p[1], 1);
  for (int k = 0; k < 3; ++k) {
    add_checked(p[2 + k], to_fixed(v[k], kMomentScale));
    add_checked(p[5 + k], to_fixed(v[k] * v[k], kMomentScale));
  }
}

void ProfileSample::add_raw(const std::vector<long long> &other) {
  if (other.size() != raw_.size())
    throw std::invalid_argument("profile partials of different sizes");
  for (size_t i = 0; i < raw_.size(); ++i) add_checked(raw_[i], other[i]);
}

void ProfileSample::finish(std::vector<double> &volume, std::vector<double> &count,
                           std::vector<double> &vx, std::vector<double> &v2) const {
  for (int i = 0; i < grid_.nbins; ++i) {
    const long long *r = &raw_[8 * i];
    double p[8];
    for (int k = 0; k < 8; ++k) p[k] = static_cast<double>(r[k]) / scale_of(k);
    volume[i] += p[0];
    count[i] += p[1];
    vx[i] += p[2];
    if (p[1] > 0)
      for (int k = 0; k < 3; ++k) v2[3 * i + k] += p[5 + k] - p[2 + k] * p[2 + k] / p[1];
  }
}

}  // namespace chutecorr
