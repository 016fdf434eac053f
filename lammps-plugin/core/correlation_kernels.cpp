// The kernels behind Correlator: brute force (the formula, O(N^2 nr), for tests) and direct
// (pairs inside the Gaussian's cut-off, found through strips of a 1-d cell list); the fft kernel
// is correlation_fft.cpp. make_correlator picks one.
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "correlation.h"
#include "correlation_kernel_parts.h"

namespace chutecorr {

void check_frame(const LayerFrame &f) {
  if (f.x.size() != f.y.size() || f.x.size() != f.u.size())
    throw std::invalid_argument("layer frame arrays differ in length");
}

namespace {

class BruteForce : public Correlator {
 public:
  explicit BruteForce(const CorrelationSpec &spec) : spec_(spec) {}
  Kernel kernel() const override { return Kernel::brute_force; }
  void accumulate(const LayerFrame &f, CorrelationSums &sums) override {
    check_frame(f);
    const double w2 = spec_.width * spec_.width, norm = 1.0 / (kTwoPi * w2);
    const PeriodicPlane &p = spec_.plane;
    const size_t n = f.x.size();
    for (int k = 0; k < spec_.nr; ++k) {
      double r = k * spec_.dr;
      for (int a = 0; a < 2; ++a) {
        if (!spec_.alphas_used()[a]) continue;
        for (size_t i = 0; i < n; ++i)
          for (size_t j = 0; j < n; ++j) {
            double sx = PeriodicPlane::minimum_image(f.x[i] - f.x[j] + (a == 0 ? r : 0), p.lx);
            double sy = PeriodicPlane::minimum_image(f.y[i] - f.y[j] + (a == 1 ? r : 0), p.ly);
            double g = norm * std::exp(-(sx * sx + sy * sy) / (2 * w2));
            sums.denominator[a * spec_.nr + k] += g;
            for (size_t c = 0; c < spec_.components.size(); ++c)
              if (spec_.components[c].alpha == a) {
                int b = spec_.components[c].beta;
                sums.numerator[c * spec_.nr + k] += g * f.u[i][b] * f.u[j][b];
                if (spec_.mixed_sums) sums.mixed[c * spec_.nr + k] += g * (f.u[i][b] + f.u[j][b]);
              }
          }
      }
    }
    ++sums.frames;
  }

 private:
  CorrelationSpec spec_;
};

class Direct : public Correlator {
 public:
  explicit Direct(const CorrelationSpec &spec) : spec_(spec) {
    cut_ = gaussian_cutoff(spec.tolerance) * spec.width;
  }
  Kernel kernel() const override { return Kernel::direct; }

  void accumulate(const LayerFrame &f, CorrelationSums &sums) override {
    check_frame(f);
    for (int a = 0; a < 2; ++a)
      if (spec_.alphas_used()[a]) pass(f, a, sums);
    ++sums.frames;
  }

 private:
  // One separation direction a: pairs whose transverse separation is inside the cut-off.
  void pass(const LayerFrame &f, int a, CorrelationSums &sums) {
    const std::vector<double> &along = a == 0 ? f.x : f.y, &across = a == 0 ? f.y : f.x;
    const double l_along = a == 0 ? spec_.plane.lx : spec_.plane.ly;
    const double l_across = a == 0 ? spec_.plane.ly : spec_.plane.lx;
    const double lo_across = a == 0 ? spec_.plane.ylo : spec_.plane.xlo;
    const int n = static_cast<int>(along.size());
    const double inv2w2 = 1.0 / (2 * spec_.width * spec_.width);
    const double norm = 1.0 / (kTwoPi * spec_.width * spec_.width);
    const int nr = spec_.nr;
    // components of this direction, and their velocity index
    comps_.clear();
    for (size_t c = 0; c < spec_.components.size(); ++c)
      if (spec_.components[c].alpha == a)
        comps_.push_back({static_cast<int>(c), spec_.components[c].beta});

    // 1-d cell list across: strips at least one cut-off wide; neighbours are the strip and the
    // two beside it (all strips when there are fewer than three).
    int nstrip = std::max(1, static_cast<int>(std::floor(l_across / cut_)));
    strips_.assign(nstrip, {});
    for (int i = 0; i < n; ++i) {
      double c = PeriodicPlane::wrap(across[i], lo_across, l_across) - lo_across;
      strips_[std::min(nstrip - 1, static_cast<int>(c / l_across * nstrip))].push_back(i);
    }
    double *den = &sums.denominator[a * nr];
    for (int s = 0; s < nstrip; ++s) {
      int reach = nstrip >= 3 ? 1 : 0;
      for (int i : strips_[s]) {
        for (int ds = -reach; ds <= reach; ++ds) {
          const std::vector<int> &other =
              nstrip >= 3 ? strips_[(s + ds + nstrip) % nstrip] : all(n);
          for (int j : other) {
            double dt = PeriodicPlane::minimum_image(across[i] - across[j], l_across);
            if (std::fabs(dt) >= cut_) continue;
            double gt = norm * std::exp(-dt * dt * inv2w2);
            double dp = PeriodicPlane::minimum_image(along[i] - along[j], l_along);
            // bins with |dp + r_k - m l| < cut for m = 0, 1 (dp + r_k lies in [-l/2, l])
            for (int m = 0; m <= 1; ++m) {
              double shift = dp - m * l_along;
              int k0 = std::max(0, static_cast<int>(std::ceil((-cut_ - shift) / spec_.dr)));
              int k1 = std::min(nr - 1, static_cast<int>(std::floor((cut_ - shift) / spec_.dr)));
              // keep each bin once: its minimum image decides whether m = 0 or m = 1 owns it
              if (m == 0)
                k1 = std::min(k1, static_cast<int>(std::floor((0.5 * l_along - shift) / spec_.dr)));
              else
                k0 = std::max(
                    k0,
                    static_cast<int>(std::floor((0.5 * l_along - shift - l_along) / spec_.dr)) + 1);
              if (k0 > k1) continue;
              // exp(-(s0 + k dr)^2 / 2w^2) by recurrence: g_{k+1} = g_k a_k, a_{k+1} = a_k b
              double s0 = shift + k0 * spec_.dr;
              double g = gt * std::exp(-s0 * s0 * inv2w2);
              double ratio = std::exp(-(2 * s0 * spec_.dr + spec_.dr * spec_.dr) * inv2w2);
              const double step = std::exp(-2 * spec_.dr * spec_.dr * inv2w2);
              for (int c = 0; c < static_cast<int>(comps_.size()); ++c) {
                prod_[c] = f.u[i][comps_[c].second] * f.u[j][comps_[c].second];
                pair_sum_[c] = f.u[i][comps_[c].second] + f.u[j][comps_[c].second];
              }
              for (int k = k0; k <= k1; ++k) {
                den[k] += g;
                for (int c = 0; c < static_cast<int>(comps_.size()); ++c)
                  sums.numerator[comps_[c].first * nr + k] += g * prod_[c];
                if (spec_.mixed_sums)
                  for (int c = 0; c < static_cast<int>(comps_.size()); ++c)
                    sums.mixed[comps_[c].first * nr + k] += g * pair_sum_[c];
                g *= ratio;
                ratio *= step;
              }
            }
          }
        }
      }
    }
  }

  const std::vector<int> &all(int n) {
    if (static_cast<int>(all_.size()) != n) {
      all_.resize(n);
      for (int i = 0; i < n; ++i) all_[i] = i;
    }
    return all_;
  }

  CorrelationSpec spec_;
  double cut_;
  std::vector<std::pair<int, int>> comps_;
  double prod_[3], pair_sum_[3];
  std::vector<std::vector<int>> strips_;
  std::vector<int> all_;
};

}  // namespace

std::unique_ptr<Correlator> make_correlator(const CorrelationSpec &spec, Kernel kernel) {
  if (spec.map_half > 0 && kernel != Kernel::fft)
    throw std::invalid_argument("the 2-D map needs the fft kernel (method fft or auto)");
  spec.validate();
  switch (kernel) {
    case Kernel::brute_force:
      return std::make_unique<BruteForce>(spec);
    case Kernel::direct:
      return std::make_unique<Direct>(spec);
    case Kernel::fft:
      check_fft_grid(spec);
      return make_fft_correlator(spec);
  }
  throw std::invalid_argument("unknown kernel");
}

}  // namespace chutecorr
