// Time of the correlation kernels per frame against layer size, and their accuracy against
// brute force (where brute force is affordable). Usage: kernel_bench [L ...]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "correlation.h"
#include "random.h"

using namespace chutecorr;

static LayerFrame layer(double l, int n, std::uint64_t seed) {
  Random rng(seed);
  LayerFrame f;
  for (int i = 0; i < n; ++i) {
    f.x.push_back(rng.uniform(0, l));
    f.y.push_back(rng.uniform(0, l));
    f.u.push_back({rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)});
  }
  return f;
}

static double seconds_per_frame(const CorrelationSpec &s, Kernel k, const LayerFrame &f,
                                CorrelationSums &out) {
  auto c = make_correlator(s, k);
  out.reset(s);
  int reps = 0;
  auto t0 = std::chrono::steady_clock::now();
  double el = 0;
  do {
    c->accumulate(f, out);
    ++reps;
    el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  } while (el < 0.5 && reps < 1000);
  return el / reps;
}

// One sample of 5 lags on the same grains: the fft kernel shares the deposition.
static double seconds_per_sample_5_lags(const CorrelationSpec &s, const LayerFrame &f) {
  auto c = make_correlator(s, Kernel::fft);
  std::vector<std::vector<Vec3>> us(5, f.u);
  std::vector<CorrelationSums> sums(5);
  std::vector<const std::vector<Vec3> *> up;
  std::vector<CorrelationSums *> sp;
  for (int l = 0; l < 5; ++l) {
    sums[l].reset(s);
    up.push_back(&us[l]);
    sp.push_back(&sums[l]);
  }
  int reps = 0;
  auto t0 = std::chrono::steady_clock::now();
  double el = 0;
  do {
    c->accumulate_many(f.x, f.y, up, sp);
    ++reps;
    el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  } while (el < 0.5 && reps < 1000);
  return el / reps;
}

int main(int argc, char **argv) {
  std::vector<double> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(std::atof(argv[i]));
  if (sizes.empty()) sizes = {20, 40, 80, 160};
  const bool tsv = std::getenv("TSV") != nullptr;
  const double dr = std::getenv("DR") ? std::atof(std::getenv("DR")) : 0.25;
  const char *comps = std::getenv("COMPS") ? std::getenv("COMPS") : "all";
  if (!tsv) {
    std::printf(
        "| L (d) | N | direct ms | fft ms | fft, 5 lags shared, ms | brute ms | direct err | fft "
        "err | auto |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
  }
  for (double l : sizes) {
    int n = static_cast<int>(std::lround(1.05 * l * l));  // ~420 grains in a 20 x 20 layer
    CorrelationSpec s;
    s.plane = {0, 0, l, l};
    s.dr = dr;
    s.nr = static_cast<int>(std::floor(std::min(10.0, l / 2) / dr + 1e-9)) + 1;  // rmax 10 d or L/2
    s.components = parse_components(comps);
    if (const char *tol = std::getenv("FFTOL")) s.fft_tolerance = std::atof(tol);
    LayerFrame f = layer(l, n, 1);
    CorrelationSums d, ff, b;
    double td = seconds_per_frame(s, Kernel::direct, f, d);
    double tf = seconds_per_frame(s, Kernel::fft, f, ff);
    double tb = NAN, ed = NAN, ef = NAN;
    if (n <= 1000) {
      tb = seconds_per_frame(s, Kernel::brute_force, f, b);
      double scale = 0;
      for (double v : b.denominator) scale = std::max(scale, std::fabs(v) / b.frames);
      ed = ef = 0;
      for (size_t i = 0; i < b.numerator.size(); ++i) {
        ed = std::max(ed, std::fabs(d.numerator[i] / d.frames - b.numerator[i] / b.frames) / scale);
        ef = std::max(ef,
                      std::fabs(ff.numerator[i] / ff.frames - b.numerator[i] / b.frames) / scale);
      }
    }
    double t5 = seconds_per_sample_5_lags(s, f);
    const char *pick = choose_kernel(s, n) == Kernel::direct ? "direct" : "fft";
    if (tsv)
      std::printf("%g\t%d\t%g\t%s\t%g\t%.4g\t%.4g\t%.4g\t%.4g\t%.2e\t%.2e\t%s\n", l, n, dr, comps,
                  s.fft_tolerance, td * 1e3, tf * 1e3, t5 * 1e3, tb * 1e3, ed, ef, pick);
    else
      std::printf("| %g | %d | %.3f | %.3f | %.3f | %.3f | %.1e | %.1e | %s |\n", l, n, td * 1e3,
                  tf * 1e3, t5 * 1e3, tb * 1e3, ed, ef, pick);
  }
}
