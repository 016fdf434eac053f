#include "steady_state.h"

#include <cmath>

#include "keyword_args.h"

namespace chutecorr {

SteadyStateMonitor::SteadyStateMonitor(int window, double tolerance, double stop_speed)
    : window_(window < 2 ? 2 : window), tolerance_(tolerance), stop_speed_(stop_speed) {}

void SteadyStateMonitor::add(const FlowSample &s) {
  samples_.push_back(s);
  while (static_cast<int>(samples_.size()) > window_) samples_.pop_front();
}

template <class Get>
double SteadyStateMonitor::drift(Get get) const {
  int n = static_cast<int>(samples_.size());
  if (n < window_) return NAN;
  int half = n / 2;
  double older = 0, newer = 0;
  for (int i = 0; i < half; ++i) older += get(samples_[i]);
  for (int i = n - half; i < n; ++i) newer += get(samples_[i]);
  older /= half;
  newer /= half;
  double mean = 0.5 * (older + newer);
  if (mean == 0) return 0;
  return (newer - older) / std::fabs(mean);
}

double SteadyStateMonitor::drift_vx() const {
  return drift([](const FlowSample &s) { return s.vx_mean; });
}
double SteadyStateMonitor::drift_ke() const {
  return drift([](const FlowSample &s) { return s.ke_per_grain; });
}

FlowState SteadyStateMonitor::state() const {
  if (static_cast<int>(samples_.size()) < window_) return FlowState::undetermined;
  if (std::fabs(samples_.back().vx_mean) < stop_speed_) return FlowState::stopped;
  // The downslope velocity decides: kinetic energy follows it, and its noise is larger.
  double d = drift_vx();
  if (d > tolerance_) return FlowState::accelerating;
  if (d < -tolerance_) return FlowState::decelerating;
  return FlowState::steady;
}

bool SteadyStateOptions::parse_keyword(KeywordArgs &a) {
  if (!a.is("steady", 3)) return false;
  const std::string message = "steady needs Nevery > 0, 2 <= Nwindow <= 10^6, finite tol > 0";
  const long long n = a.integer_or(1, message), w = a.integer_or(2, message);
  const double tol = a.number_or(3, message);
  if (n <= 0 || n > 1000000000 || w < 2 || w > 1000000 || !(tol > 0.0)) a.fail(message);
  every = static_cast<int>(n);
  window = static_cast<int>(w);
  tolerance = tol;
  return true;
}

}  // namespace chutecorr
