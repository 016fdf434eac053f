#include <gtest/gtest.h>

#include "layer.h"
#include "random.h"

using namespace chutecorr;

TEST(Layer, BulkSelectsCentresWithinHalfWidth) {
  std::vector<double> z{10.9, 11.0, 11.5, 12.0, 12.01, 13};
  LayerSpec s;
  s.zcenter = 11.5;
  s.half = 0.5;
  EXPECT_EQ(select_layer(z, s), (std::vector<int>{1, 2, 3}));
}

TEST(Layer, SurfaceSelectsTheHighestAgainstASortedReference) {
  Random rng(3);
  std::vector<double> z(1000);
  for (auto &v : z) v = rng.uniform(0, 20);
  LayerSpec s;
  s.kind = LayerSpec::Kind::surface;
  s.surface_count = 400;
  auto idx = select_layer(z, s);
  ASSERT_EQ(idx.size(), 400u);
  std::vector<double> sorted = z;
  std::sort(sorted.begin(), sorted.end());
  double threshold = sorted[600];
  for (int i : idx) EXPECT_GE(z[i], threshold);
  s.surface_count = 5000;  // more than there are: all
  EXPECT_EQ(select_layer(z, s).size(), 1000u);
}

TEST(Displacement, RigidTranslationGivesZeroFluctuationsAndTheVelocity) {
  std::vector<Vec3> then, now;
  Random rng(1);
  const Vec3 v{3.5, -0.25, 0.125};
  const double dt = 0.7;
  for (int i = 0; i < 50; ++i) {
    Vec3 r{rng.uniform(0, 20), rng.uniform(0, 20), rng.uniform(0, 20)};
    then.push_back(r);
    now.push_back({r[0] + v[0] * dt, r[1] + v[1] * dt, r[2] + v[2] * dt});
  }
  auto out = displacement_velocities(now, then, dt);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(out.mean[a], v[a], 1e-12);
    EXPECT_NEAR(out.mean_square[a], 0.0, 1e-24);
  }
  for (const auto &u : out.u)
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(u[a], 0.0, 1e-12);
}

TEST(Displacement, LinearShearGivesTheKnownMeanAndVariance) {
  // v_x = gdot z for z uniform on a lattice: mean gdot <z>, variance gdot^2 var(z).
  const double gdot = 0.5, dt = 2.0;
  std::vector<Vec3> then, now;
  std::vector<double> zs;
  for (int i = 0; i < 11; ++i) zs.push_back(10.5 + 0.1 * i);
  for (double z : zs) {
    then.push_back({1.0, 2.0, z});
    now.push_back({1.0 + gdot * z * dt, 2.0, z});
  }
  double mean_z = 11.0, var_z = 0;
  for (double z : zs) var_z += (z - mean_z) * (z - mean_z) / zs.size();
  auto out = displacement_velocities(now, then, dt);
  EXPECT_NEAR(out.mean[0], gdot * mean_z, 1e-12);
  EXPECT_NEAR(out.mean_square[0], gdot * gdot * var_z, 1e-12);
  auto raw = displacement_velocities(now, then, dt, false);
  EXPECT_NEAR(raw.mean_square[0], gdot * gdot * (var_z + mean_z * mean_z), 1e-10);
}

TEST(Displacement, EmptyLayerHasZeroCountAndNoNaN) {
  auto out = displacement_velocities({}, {}, 1.0);
  EXPECT_EQ(out.count, 0);
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(out.mean[a], 0.0);
    EXPECT_EQ(out.mean_square[a], 0.0);
  }
}
