#include <gtest/gtest.h>

#include "steady_state.h"

using namespace chutecorr;

TEST(SteadyState, UndeterminedUntilTheWindowIsFull) {
  SteadyStateMonitor m(10, 0.02, 0.01);
  for (int i = 0; i < 9; ++i) m.add({1.0, 1.0});
  EXPECT_EQ(m.state(), FlowState::undetermined);
  m.add({1.0, 1.0});
  EXPECT_EQ(m.state(), FlowState::steady);
}

TEST(SteadyState, LinearRampIsAcceleratingAndItsDriftIsExact) {
  // v = 1 + 0.01 i over 10 samples: older half mean 1.02, newer 1.07 -> drift 0.05/1.045.
  SteadyStateMonitor m(10, 0.02, 0.01);
  for (int i = 0; i < 10; ++i) m.add({1.0 + 0.01 * i, 0.5});
  EXPECT_NEAR(m.drift_vx(), 0.05 / 1.045, 1e-12);
  EXPECT_EQ(m.state(), FlowState::accelerating);
  SteadyStateMonitor d(10, 0.02, 0.01);
  for (int i = 0; i < 10; ++i) d.add({2.0 - 0.05 * i, 0.5});
  EXPECT_EQ(d.state(), FlowState::decelerating);
}

TEST(SteadyState, NoiseBelowToleranceIsSteadyAndRestIsStopped) {
  SteadyStateMonitor m(20, 0.02, 0.01);
  for (int i = 0; i < 40; ++i) m.add({5.0 + ((i % 2) ? 0.02 : -0.02), 3.0});
  EXPECT_EQ(m.state(), FlowState::steady);
  SteadyStateMonitor s(4, 0.02, 0.01);
  for (int i = 0; i < 4; ++i) s.add({0.001, 1e-6});
  EXPECT_EQ(s.state(), FlowState::stopped);
}
