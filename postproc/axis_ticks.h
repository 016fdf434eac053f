// Tick positions of fitcorr's plot axes (svg.cpp's line plots, heatmap.cpp's maps). Each
// generator counts its ticks with an integer and stops at kMaxTicks: a loop `v += step` never
// ended where the step lies below v's rounding (an axis from 1e17 to 1e17 + 16), and an axis of
// 2e300 whole units asked for 1e300 ticks (a run file's map spacing of 1e300: fitcorr plot hung,
// its memory growing).
#pragma once

#include <vector>

namespace fitcorr {

inline constexpr int kMaxTicks = 50;

// "Nice" positions covering [lo, hi]: steps of 1, 2 or 5 times a power of ten, about five.
std::vector<double> nice_ticks(double lo, double hi);
// A log axis, as log10 positions in [lo, hi] (log10 units): 1-2-5 in each decade when the axis
// spans up to three decades, 1-3 up to six, decades beyond; nice_ticks within a decade.
std::vector<double> log_ticks(double lo, double hi);
// Whole numbers of the axis units (every 1, or every 2 beyond 12 of them); nice_ticks where
// that would be more than kMaxTicks.
std::vector<double> whole_ticks(double lo, double hi);

}  // namespace fitcorr
