// Tells from a window of samples of the mean downslope velocity and the kinetic energy per grain
// whether a chute flow is steady, accelerating, decelerating or stopped.
#pragma once
#include <deque>

namespace chutecorr {

enum class FlowState {
  undetermined = 0,
  steady = 1,
  accelerating = 2,
  decelerating = 3,
  stopped = 4
};

struct FlowSample {
  double vx_mean = 0;       // mean downslope velocity of the flowing grains
  double ke_per_grain = 0;  // translational kinetic energy per flowing grain
};

class SteadyStateMonitor {
 public:
  // `window` samples are compared half against half; |relative drift| below `tolerance` is
  // steady; a mean velocity below `stop_speed` is stopped.
  SteadyStateMonitor(int window, double tolerance, double stop_speed);
  void add(const FlowSample &s);
  void clear() { samples_.clear(); }
  int size() const { return static_cast<int>(samples_.size()); }
  // Relative change between the newer and the older half of the window: (new - old) / mean.
  double drift_vx() const;
  double drift_ke() const;
  FlowState state() const;

 private:
  template <class Get>
  double drift(Get get) const;
  int window_;
  double tolerance_, stop_speed_;
  std::deque<FlowSample> samples_;
};

// fix chute/base's "steady Nevery Nwindow tol": the flow-state monitor's sampling and window.
struct SteadyStateOptions {
  int every = 1000, window = 50;
  double tolerance = 0.02;
  bool parse_keyword(class KeywordArgs &a);
};

}  // namespace chutecorr
