// Finds a periodic oscillation in a time series of the flow height: the "breathing mode" of tall
// piles near the angle of repose (Baran et al. 2006, Sec. I; Silbert 2005), a coherent dilation
// normal to the base that adds a common z velocity to every grain of a layer.
#pragma once
#include <cmath>
#include <vector>

namespace chutecorr {

struct Oscillation {
  bool found = false;
  double period = NAN;      // in the units of the sample interval
  double amplitude = NAN;   // of the height, from the windowed spectrum's peak
  double significance = 0;  // peak power over the median power of the neighbouring band
};

// Periodogram (Hann window, linear trend removed) of samples taken every `interval`. The peak is
// sought among periods of at most N/max(min_cycles, 4) samples and at least 4 samples; it counts
// as found when its power exceeds `threshold` times the larger of the median powers just below
// ([k/2, k-3]) and just above ([k+3, max(2k, k+8)]) it. White noise, a settling trend and red
// noise have no such isolated peak (tests/unit/test_breathing.cpp measures the false alarms).
// An oscillation below min_amplitude (e.g. round-off on a pile at rest) is never found.
Oscillation find_oscillation(const std::vector<double> &samples, double interval,
                             double threshold = 20.0, int min_cycles = 3,
                             double min_amplitude = 0.0);

// fix chute/base's "breathing Nwindow threshold" (Nwindow 0: off).
struct BreathingOptions {
  int window = 256;
  double threshold = 20.0;
  bool parse_keyword(class KeywordArgs &a);
};

}  // namespace chutecorr
