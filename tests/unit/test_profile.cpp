// Depth profiles (core/profile.h): the slab volumes against the sphere's volume, the fixed-point
// sums against plain double sums, and the property fix chute/h5 relies on: partial samples
// from any split of the grains add up to the same bits.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "profile.h"

using chutecorr::ProfileGrid;
using chutecorr::ProfileSample;

namespace {
ProfileGrid grid() {
  ProfileGrid g;
  g.zlo = 0;
  g.bin = 0.9;
  g.nbins = 12;
  return g;
}

struct Grain {
  double z, r, v[3];
};

std::vector<Grain> grains(int n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> z(0.5, 10.0), u(-1.0, 1.0);
  std::vector<Grain> out;
  for (int i = 0; i < n; ++i) {
    const double zi = z(rng);
    out.push_back({zi, 0.5, {0.6 * zi + 0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng)}});
  }
  return out;
}

struct Finished {
  std::vector<double> volume, count, vx, v2;
};

Finished finish(const ProfileSample &p, int nbins) {
  Finished f{std::vector<double>(nbins), std::vector<double>(nbins), std::vector<double>(nbins),
             std::vector<double>(3 * nbins)};
  p.finish(f.volume, f.count, f.vx, f.v2);
  return f;
}
}  // namespace

TEST(Profile, SlabVolumesOfASphereAddUpToItsVolume) {
  const double r = 0.5, whole = 4.0 / 3.0 * M_PI * r * r * r;
  for (double zc : {2.0, 2.31, 2.7}) {
    double sum = 0;
    for (int i = 0; i < 12; ++i)
      sum += chutecorr::sphere_slab_volume(r, zc, 0.9 * i, 0.9 * (i + 1));
    EXPECT_NEAR(sum, whole, 1e-14);
  }
  // a half sphere above its centre plane
  EXPECT_NEAR(chutecorr::sphere_slab_volume(r, 1.0, 1.0, 5.0), whole / 2, 1e-15);
}

TEST(Profile, PartialsFromAnySplitAddUpToTheSameBits) {
  const auto all = grains(2000);
  ProfileSample one(grid());
  for (const auto &g : all) one.add(g.z, g.r, g.v);
  // three "ranks" holding every third grain, added in two different orders
  std::vector<ProfileSample> parts(3, ProfileSample(grid()));
  for (size_t i = 0; i < all.size(); ++i) parts[i % 3].add(all[i].z, all[i].r, all[i].v);
  ProfileSample forward = parts[0], backward = parts[2];
  forward.add_raw(parts[1].raw());
  forward.add_raw(parts[2].raw());
  backward.add_raw(parts[1].raw());
  backward.add_raw(parts[0].raw());
  EXPECT_EQ(forward.raw(), one.raw());
  EXPECT_EQ(backward.raw(), one.raw());
  const Finished a = finish(one, 12), b = finish(backward, 12);
  EXPECT_EQ(a.volume, b.volume);
  EXPECT_EQ(a.vx, b.vx);
  EXPECT_EQ(a.v2, b.v2);
}

TEST(Profile, FixedPointSumsMatchPlainSumsToRoundOff) {
  const auto all = grains(2000);
  ProfileSample p(grid());
  std::vector<double> volume(12), count(12), sv(36), sv2(36);
  for (const auto &g : all) {
    p.add(g.z, g.r, g.v);
    for (int i = 0; i < 12; ++i)
      volume[i] += chutecorr::sphere_slab_volume(g.r, g.z, 0.9 * i, 0.9 * (i + 1));
    const int c = static_cast<int>(std::floor(g.z / 0.9));
    count[c] += 1;
    for (int k = 0; k < 3; ++k) {
      sv[3 * c + k] += g.v[k];
      sv2[3 * c + k] += g.v[k] * g.v[k];
    }
  }
  const Finished f = finish(p, 12);
  for (int i = 0; i < 12; ++i) {
    EXPECT_NEAR(f.volume[i], volume[i], 1e-10);
    EXPECT_EQ(f.count[i], count[i]);
    EXPECT_NEAR(f.vx[i], sv[3 * i], 1e-7);
    for (int k = 0; k < 3; ++k)
      if (count[i] > 0) {
        const double t = sv2[3 * i + k] - sv[3 * i + k] * sv[3 * i + k] / count[i];
        EXPECT_NEAR(f.v2[3 * i + k], t, 1e-7 * (1 + t));
        EXPECT_GT(t, 0);
      }
  }
}

TEST(Profile, AVelocityBeyondTheFixedPointRangeThrowsInsteadOfWrapping) {
  ProfileSample p(grid());
  const double fast[3] = {2.0e3, 0, 0};  // v^2 = 4e6: beyond 2^53 / 2^32
  EXPECT_THROW(p.add(3.0, 0.5, fast), std::overflow_error);
  const double nan[3] = {std::nan(""), 0, 0};
  EXPECT_THROW(p.add(3.0, 0.5, nan), std::overflow_error);
  const double ok[3] = {1.0e3, 0, 0};
  EXPECT_NO_THROW(p.add(3.0, 0.5, ok));
  EXPECT_GT(ProfileSample::partial_limit(1), ProfileSample::partial_limit(4));
}
