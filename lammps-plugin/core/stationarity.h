// The stationarity verdict of a chute pile (issue #12; the criterion pre-registered in
// docs/validation.md, item 7): over a window of the latest samples of a pile quantity (its height,
// <v_x>, kinetic energy per grain), the drift of a least-squares line through 10 block means,
// relative to the window's mean, with its standard error from the residuals. Stationary: every
// |drift| below the limit (1 %); relaxing: one at or above it and beyond two standard errors;
// unknown: otherwise, or while the window is not yet full.
#pragma once
#include <cstdint>
#include <vector>

namespace chutecorr {

enum class Stationarity { unknown = 0, stationary = 1, relaxing = 2 };

struct Drift {
  double drift = 0;     // (line at the window's end - line at its start) / mean
  double drift_se = 0;  // its standard error
  double mean = 0;
  bool ok = false;  // false: fewer than 2 samples per block
};

// The drift of `values` sampled at `steps` (increasing), all of them forming the window.
Drift window_drift(const std::vector<double> &steps, const std::vector<double> &values,
                   int blocks = 10);

class StationarityMonitor {
 public:
  // `window_steps`: the window's length in steps; `quantities`: how many series are watched.
  StationarityMonitor(double window_steps, int quantities, double limit = 0.01);
  // A step not after the newest sample's (the timestep was reset) starts the window afresh:
  // samples of two time lines would make the drift per step meaningless.
  void add(std::int64_t step, const std::vector<double> &values);
  void clear();
  bool empty() const { return steps_.empty(); }
  double last_step() const { return steps_.empty() ? -1.0 : steps_.back(); }
  // Samples older than the window are dropped; the window is full once the samples span it.
  bool full() const;
  Drift drift(int q) const;
  Stationarity verdict() const;
  double window_steps() const { return window_; }
  // A new window length: the samples are kept (those older than a shorter window dropped at the
  // next add), so a window that follows a settling pile's height needs no restart.
  void set_window(double window_steps) { window_ = window_steps; }
  // For restart files: the samples as one flat array (step, values...) and back.
  std::vector<double> pack() const;
  void unpack(const std::vector<double> &flat);

 private:
  double window_, limit_;
  int nq_;
  std::vector<double> steps_;
  std::vector<std::vector<double>> values_;
};

// The window of a pile of height h: 2e6 steps of 1e-4 tau0 (200 tau0) at h = 20, scaled as h^2
// (the relaxation time of a chute pile grows as h^2), in steps of dt.
double stationarity_window_steps(double height, double dt);

// The samples a window keeps (window / sampling interval) are bounded: 4 doubles each, 320 MB at
// the bound (a window of 1e12 steps sampled every 1000 would be 32 GB).
constexpr double kMaxStationaritySamples = 1e7;
// ... and the verdict needs at least this many in its window (10 block means of 2): a window
// shorter than 19 sampling intervals is never full, its verdict "unknown" forever
constexpr int kMinStationaritySamples = 20;

// fix chute/base's "stationary W limit": the verdict's window in steps (0: from h) and the
// relative drift per window below which it says stationary.
struct StationarityOptions {
  double window = 0, limit = 0.01;
  bool parse_keyword(class KeywordArgs &a);
};

}  // namespace chutecorr
