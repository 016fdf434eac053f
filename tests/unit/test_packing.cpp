// Base and fill generators against brute-force checks.
#include <gtest/gtest.h>

#include <cmath>

#include "packing.h"

using namespace chutecorr;

namespace {

BaseSpec default_base(double l, std::uint64_t seed) {
  BaseSpec s;
  s.plane = {-l / 2, 3.0, l, l};  // off-origin, so wrapping bugs show
  s.seed = seed;
  return s;
}

// Smallest horizontal distance from (x, y) to any grain centre: brute force over all grains.
double nearest_horizontal(const std::vector<Sphere> &g, const PeriodicPlane &p, double x,
                          double y) {
  double best = 1e300;
  for (const Sphere &s : g) best = std::min(best, std::hypot(p.dx(x, s.x), p.dy(y, s.y)));
  return best;
}

}  // namespace

TEST(RoughBase, NoOverlapsCoverageAndInsidePlane) {
  BaseSpec spec = default_base(12, 11);
  auto base = make_rough_base(spec);
  EXPECT_EQ(count_overlaps_brute_force(base, spec.plane), 0);
  EXPECT_GE(static_cast<double>(base.size()), spec.coverage * spec.plane.area() - 0.5);
  for (const Sphere &s : base) {
    EXPECT_GE(s.x, spec.plane.xlo);
    EXPECT_LT(s.x, spec.plane.xlo + spec.plane.lx);
    EXPECT_GE(s.y, spec.plane.ylo);
    EXPECT_LT(s.y, spec.plane.ylo + spec.plane.ly);
    EXPECT_LE(s.z, spec.ztop);
    EXPECT_GE(s.z, spec.ztop - spec.thickness - spec.diameter);  // sealing grains may sit lower
  }
}

TEST(RoughBase, ReproducibleFromSeedAndDifferentOtherwise) {
  auto a = make_rough_base(default_base(10, 5));
  auto b = make_rough_base(default_base(10, 5));
  auto c = make_rough_base(default_base(10, 6));
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].z, b[i].z);
  }
  EXPECT_NE(a[0].x, c[0].x);
}

TEST(RoughBase, PeriodicNoOverlapAcrossTheBoundary) {
  // Brute force with minimum image already; also check that grains near opposite edges exist,
  // i.e. the periodic edges are used, not avoided.
  BaseSpec spec = default_base(10, 3);
  auto base = make_rough_base(spec);
  int near_low = 0, near_high = 0;
  for (const Sphere &s : base) {
    if (s.x - spec.plane.xlo < 0.5) ++near_low;
    if (spec.plane.xlo + spec.plane.lx - s.x < 0.5) ++near_high;
  }
  EXPECT_GT(near_low, 0);
  EXPECT_GT(near_high, 0);
  EXPECT_EQ(count_overlaps_brute_force(base, spec.plane), 0);
}

TEST(RoughBase, SealedAgainstTheProbeByAnIndependentColumnTest) {
  // Independent of the voxel flood: on a fine grid of vertical columns, a probe sphere falling
  // straight down must meet a base grain, i.e. some grain centre lies within (probe + d)/2
  // horizontally. (Necessary for sealing; the flood fill also rules out oblique paths.)
  BaseSpec spec = default_base(10, 9);
  auto base = make_rough_base(spec);
  double reach = 0.5 * (spec.probe + spec.diameter);
  double worst = 0;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j) {
      double x = spec.plane.xlo + (i + 0.5) * spec.plane.lx / 100;
      double y = spec.plane.ylo + (j + 0.5) * spec.plane.ly / 100;
      worst = std::max(worst, nearest_horizontal(base, spec.plane, x, y));
    }
  EXPECT_LT(worst, reach);
  EXPECT_FALSE(base_has_hole(base, spec.plane, spec.probe));
}

// A base whose grains lie far apart in z (a data file's grain at z = 1e6) needs a seal-check grid
// of that depth: std::length_error, an abort in LAMMPS. It is refused, bounded before allocation.
TEST(HoleTest, ABaseTooDeepForTheSealCheckIsRefused) {
  PeriodicPlane p{0, 0, 8, 8};
  std::vector<Sphere> square;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) square.push_back({i + 0.5, j + 0.5, 0, 1});
  square.push_back({1, 1, 1e6, 1});
  try {
    base_has_hole(square, p, 0.9);
    ADD_FAILURE() << "a base 1e6 deep was checked";
  } catch (const PackingError &e) {
    EXPECT_NE(std::string(e.what()).find("too deep to check its seal"), std::string::npos)
        << e.what();
  }
  square.back().z = 0.5;  // a rough base of normal depth is checked as before
  EXPECT_NO_THROW(base_has_hole(square, p, 0.9));
}

TEST(HoleTest, FindsTheHoleOfASquareLatticeAndNotOfAHexagonalOne) {
  // Square lattice of touching unit spheres: the hole at the centre of each square has a radius
  // to the four centres of sqrt(2)/2 = 0.707, so a probe passes iff (probe + 1)/2 < 0.707, i.e.
  // probe < 0.414. The voxel test may call a hole open up to half a voxel diagonal (0.017 at
  // spacing 0.02) past that, never the other way round.
  PeriodicPlane p{0, 0, 8, 8};
  std::vector<Sphere> square;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) square.push_back({i + 0.5, j + 0.5, 0, 1});
  EXPECT_TRUE(base_has_hole(square, p, 0.40, 0.02));
  EXPECT_FALSE(base_has_hole(square, p, 0.46, 0.02));
  // Hexagonal layer of touching unit spheres: hole radius 1/sqrt(3) = 0.577 -> probe 0.155.
  PeriodicPlane h{0, 0, 8, 8 * std::sqrt(3) / 2};
  std::vector<Sphere> hex;
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) hex.push_back({i + 0.5 * (j % 2), j * std::sqrt(3) / 2, 0, 1});
  EXPECT_TRUE(base_has_hole(hex, h, 0.14, 0.02));
  EXPECT_FALSE(base_has_hole(hex, h, 0.20, 0.02));
}

TEST(RoughBase, ClearErrorsForImpossibleRequests) {
  BaseSpec spec = default_base(10, 1);
  spec.thickness = 0;
  spec.coverage = 1.2;  // more than a random monolayer holds
  EXPECT_THROW(make_rough_base(spec), PackingError);
  spec = default_base(2, 1);  // smaller than 3 diameters
  EXPECT_THROW(make_rough_base(spec), PackingError);
}

TEST(Fill, NoOverlapWithEachOtherOrTheBaseAndReproducible) {
  BaseSpec bspec = default_base(8, 4);
  auto base = make_rough_base(bspec);
  FillSpec f;
  f.plane = bspec.plane;
  f.zlo = 0.5;
  f.zhi = 12;
  f.count = 150;
  f.seed = 77;
  auto grains = fill_grains(f, base);
  ASSERT_EQ(static_cast<long>(grains.size()), f.count);
  std::vector<Sphere> all = base;
  all.insert(all.end(), grains.begin(), grains.end());
  EXPECT_EQ(count_overlaps_brute_force(all, f.plane), 0);
  for (const Sphere &s : grains) {
    EXPECT_GE(s.z, f.zlo);
    EXPECT_LE(s.z, f.zhi);
  }
  auto again = fill_grains(f, base);
  EXPECT_EQ(grains.back().x, again.back().x);
}

// The overlap grid's cells are one diameter wide only while they stay within kMaxCells: a box
// 10^9 d tall asked for 3.6e10 cell lists (std::bad_alloc: LAMMPS aborted, chute.in -var h 1e9).
// Coarser cells give the same answers, so a dense fill under a far obstacle has no overlap.
TEST(Fill, ATallOrWideRegionKeepsItsGridBoundedAndItsAnswers) {
  FillSpec f;
  f.plane = {0, 0, 6, 6};
  f.zlo = 0.5;
  f.zhi = 6;
  f.count = 90;  // volume fraction ~0.24 of the slab: many rejected tries
  const std::vector<Sphere> far{{3, 3, 2e7, 1}};  // the grid spans 2e7 d: cells ~170 d tall
  auto grains = fill_grains(f, far);
  ASSERT_EQ(static_cast<long>(grains.size()), f.count);
  EXPECT_EQ(count_overlaps_brute_force(grains, f.plane), 0);
  f.zhi = 1e9;  // the region itself 10^9 d tall
  EXPECT_EQ(static_cast<long>(fill_grains(f, {}).size()), f.count);
  f.plane = {0, 0, 1e5, 6};  // wide: x cells capped at 2048, ~49 d each
  f.zhi = 1.5;
  f.count = 20000;
  grains = fill_grains(f, {});
  ASSERT_EQ(static_cast<long>(grains.size()), f.count);
  // brute force over a strip (all pairs would be 2e8): the grains with x < 500
  std::vector<Sphere> strip;
  for (const Sphere &g : grains)
    if (g.x < 500) strip.push_back(g);
  EXPECT_GT(strip.size(), 50u);
  EXPECT_EQ(count_overlaps_brute_force(strip, {0, 0, 1e5, 6}), 0);
}

TEST(Fill, TooManyGrainsIsAnError) {
  FillSpec f;
  f.plane = {0, 0, 5, 5};
  f.zlo = 0;
  f.zhi = 2;
  f.count = 200;  // volume fraction 2.1 in the region
  f.max_attempts_per_grain = 200;
  try {
    fill_grains(f, {});
    FAIL() << "expected PackingError";
  } catch (const PackingError &e) {
    EXPECT_NE(std::string(e.what()).find("of 200 grains fit"), std::string::npos) << e.what();
  }
}
