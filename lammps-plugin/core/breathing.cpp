#include "breathing.h"

#include <fftw3.h>

#include <algorithm>
#include <complex>
#include <memory>

#include "keyword_args.h"

namespace chutecorr {

namespace {
struct FftwFree {
  void operator()(void *p) const { fftw_free(p); }
};
}  // namespace

Oscillation find_oscillation(const std::vector<double> &samples, double interval, double threshold,
                             int min_cycles, double min_amplitude) {
  Oscillation out;
  const int n = static_cast<int>(samples.size());
  if (n < 16 || !(interval > 0) || min_cycles < 1) return out;
  for (double s : samples)
    if (!std::isfinite(s)) return out;
  // remove the mean and the linear trend: a slowly settling pile is not an oscillation
  double mt = (n - 1) / 2.0, my = 0, stt = 0, sty = 0;
  for (double s : samples) my += s;
  my /= n;
  for (int i = 0; i < n; ++i) {
    stt += (i - mt) * (i - mt);
    sty += (i - mt) * (samples[i] - my);
  }
  const double slope = sty / stt;
  std::unique_ptr<double, FftwFree> in(fftw_alloc_real(n));
  std::unique_ptr<fftw_complex, FftwFree> spec(fftw_alloc_complex(n / 2 + 1));
  double wsum = 0;
  for (int i = 0; i < n; ++i) {
    double w = 0.5 * (1 - std::cos(2 * M_PI * i / (n - 1)));
    wsum += w;
    in.get()[i] = w * (samples[i] - my - slope * (i - mt));
  }
  fftw_plan plan = fftw_plan_dft_r2c_1d(n, in.get(), spec.get(), FFTW_ESTIMATE);
  fftw_execute(plan);
  fftw_destroy_plan(plan);
  std::vector<double> power(n / 2 + 1);
  for (int k = 0; k <= n / 2; ++k)
    power[k] = spec.get()[k][0] * spec.get()[k][0] + spec.get()[k][1] * spec.get()[k][1];
  // candidate bins: at least min_cycles periods in the window, at least 4 samples per period
  const int kmin = std::max(min_cycles, 4), kmax = std::min(n / 4, n / 2 - 1);
  if (kmin > kmax) return out;
  int k = kmin;
  for (int j = kmin; j <= kmax; ++j)
    if (power[j] > power[k]) k = j;
  // background on either side of the peak (the peak's own +-2 bins excluded); the larger of the
  // two medians, so that a falling (red-noise) spectrum whose largest bin is merely its lowest
  // allowed frequency does not count as a peak
  auto median_of = [&](int lo, int hi) -> double {
    std::vector<double> band;
    for (int j = std::max(lo, 1); j <= std::min(hi, n / 2); ++j) band.push_back(power[j]);
    if (band.empty()) return NAN;
    std::nth_element(band.begin(), band.begin() + band.size() / 2, band.end());
    return band[band.size() / 2];
  };
  const double low = median_of(k / 2, k - 3), high = median_of(k + 3, std::max(2 * k, k + 8));
  if (!std::isfinite(low) || !std::isfinite(high)) return out;
  const double background = std::max(low, high);
  out.significance = background > 0 ? power[k] / background : INFINITY;
  // the peak between bins: a parabola through log power at k-1, k, k+1
  double a = std::log(power[k - 1] + 1e-300), b = std::log(power[k] + 1e-300),
         c = std::log(power[k + 1] + 1e-300);
  double denom = a - 2 * b + c, shift = denom < 0 ? 0.5 * (a - c) / denom : 0.0;
  shift = std::clamp(shift, -0.5, 0.5);
  out.period = interval * n / (k + shift);
  // a sinusoid of amplitude A on a bin gives |X_k| = A sum(w) / 2
  out.amplitude = 2 * std::sqrt(power[k]) / wsum;
  out.found = out.significance > threshold && out.amplitude >= min_amplitude;
  return out;
}

bool BreathingOptions::parse_keyword(KeywordArgs &a) {
  if (!a.is("breathing", 2)) return false;
  const std::string message =
      std::string(
          "breathing needs Nwindow = 0 (off) or >= 32 samples (at most 65536) and a "
          "finite threshold > 1, got ") +
      a.text(1) + " " + a.text(2);
  const long long w = a.integer_or(1, message);
  const double t = a.number_or(2, message);
  if (w != 0 && (w < 32 || w > 65536 || !(t > 1.0))) a.fail(message);
  window = static_cast<int>(w);
  threshold = t;
  return true;
}

}  // namespace chutecorr
