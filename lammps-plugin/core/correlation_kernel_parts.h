/* What the correlation kernels share (correlation_kernels.cpp: brute force, direct and
 * make_correlator; correlation_fft.cpp: fft). Internal to the core: no other file includes it. */
#pragma once

#include <memory>

#include "correlation.h"

namespace chutecorr {

constexpr double kTwoPi = 6.283185307179586476925;

// Frame sanity shared by all kernels: its arrays of one length.
void check_frame(const LayerFrame &f);

// The fft kernel, its grid checked by the caller (make_correlator).
std::unique_ptr<Correlator> make_fft_correlator(const CorrelationSpec &spec);

}  // namespace chutecorr
