// The fft kernel behind Correlator (Gaussian deposition on a periodic grid, FFTW, power
// spectrum, Gaussian filter; docs/compute_chute_corr.md) and its grid.
#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "correlation.h"
#include "correlation_kernel_parts.h"
#include "keyword_args.h"

namespace chutecorr {

namespace {

// FFT-friendly size >= n (factors 2, 3, 5).
#ifndef CHUTECORR_FFT_SHARE_BYTES
#define CHUTECORR_FFT_SHARE_BYTES (32u << 20)
#endif

int fft_size(int n) {
  for (int m = std::max(n, 8);; ++m) {
    int r = m;
    for (int p : {2, 3, 5})
      while (r % p == 0) r /= p;
    if (r == 1) return m;
  }
}

// The fields of one or more frames on the same grains are deposited together, interleaved
// ([ix][iy][field]), and transformed by one FFTW plan over all of them: the grid weights of each
// grain are computed once, and the density field (the denominators) is shared by all lags.
class Fft : public Correlator {
 public:
  static constexpr size_t kShareBytes = CHUTECORR_FFT_SHARE_BYTES;
  static constexpr int kLanes = 4;  // doubles per SIMD vector (AVX2; two per AVX-512 vector)
  explicit Fft(const CorrelationSpec &spec) : spec_(spec) {
    map_ = map_grid(spec);
    mx_ = map_.mx;
    my_ = map_.my;
    hx_ = map_.hx;
    hy_ = map_.hy;
    // Deposit width w/sqrt(2): the autocorrelation of the deposited field then carries exactly
    // the Gaussian D(x)D(y) of width w. (Narrower deposits with a Fourier-space filter were tried:
    // measured aliasing errors were up to 50x the tolerance at sigma = w/2; at w/sqrt(2) the
    // error of the sums stays at or below the tolerance.)
    sigma_ = spec.width / std::sqrt(2.0);
    support_ = gaussian_cutoff(spec.fft_tolerance) * sigma_;
    myc_ = my_ / 2 + 1;
    for (const Component &c : spec.components) beta_used_[c.beta] = true;
    nbeta_ = 0;
    for (int b = 0; b < 3; ++b)
      if (beta_used_[b]) slot_of_beta_[b] = nbeta_++;
    // Hermitian weight of each stored mode (the r2c output holds half the qy axis).
    weight_.resize(static_cast<size_t>(mx_) * myc_);
    for (int i = 0; i < mx_; ++i)
      for (int j = 0; j < myc_; ++j)
        weight_[i * myc_ + j] = (j == 0 || (my_ % 2 == 0 && j == my_ / 2)) ? 1.0 : 2.0;
    build_cos_tables();
  }
  ~Fft() override = default;
  Kernel kernel() const override { return Kernel::fft; }

  void accumulate(const LayerFrame &f, CorrelationSums &sums) override {
    check_frame(f);
    accumulate_many(f.x, f.y, {&f.u}, {&sums});
  }

  void accumulate_many(const std::vector<double> &x, const std::vector<double> &y,
                       const std::vector<const std::vector<Vec3> *> &us,
                       const std::vector<CorrelationSums *> &sums) override {
    const int nsets = static_cast<int>(us.size());
    for (const auto *u : us)
      if (u->size() != x.size() || y.size() != x.size())
        throw std::invalid_argument("layer frame arrays differ in length");
    // Sharing the deposition pays while the interleaved grids stay cache-sized; beyond that the
    // transforms of one huge interleaved grid cost more than the shared weights save (measured:
    // 5 lags shared at L = 160 d took 1.5x five separate frames; the break-even lies between the
    // 20 MB of L = 80 d and the 46 MB of L = 120 d, 6 components). Larger requests go one by one.
    // (One set at a time then: every call keeps the same FFTW plan.)
    const size_t grid_bytes =
        static_cast<size_t>(mx_) * my_ * padded(1 + nsets * nbeta_) * sizeof(double);
    if (nsets > 1 && grid_bytes > kShareBytes) {
      for (int k = 0; k < nsets; ++k) accumulate_many(x, y, {us[k]}, {sums[k]});
      return;
    }
    prepare(1 + nsets * nbeta_);
    deposit(x, y, us);
    fftw_execute(t_->plan);
    const fftw_complex *spectrum = t_->spectrum;
    const int nfields = t_->fields;
    // power spectrum of every field, with the Hermitian weights
    const size_t modes = static_cast<size_t>(mx_) * myc_;
    power_.resize(modes * nfields);
    for (size_t m = 0; m < modes; ++m) {
      const fftw_complex *c = &spectrum[m * nfields];
      double *p = &power_[m * nfields];
      for (int f = 0; f < nfields; ++f) p[f] = weight_[m] * (c[f][0] * c[f][0] + c[f][1] * c[f][1]);
    }
    if (spec_.mixed_sums) {
      // sum_ij (u_i + u_j) W_ij: the cross spectrum of each velocity field with the density
      // field (field 0), 2 Re(F_u conj(F_1)), which is even in q like the power
      cross_.assign(modes * nfields, 0.0);
      for (size_t m = 0; m < modes; ++m) {
        const fftw_complex *c = &spectrum[m * nfields];
        double *p = &cross_[m * nfields];
        for (int f = 1; f < nfields; ++f)
          p[f] = 2 * weight_[m] * (c[f][0] * c[0][0] + c[f][1] * c[0][1]);
      }
    }
    const double scale = (hx_ * hy_) * (hx_ * hy_) / spec_.plane.area();
    const int nr = spec_.nr;
    for (int a = 0; a < 2; ++a) {
      if (!spec_.alphas_used()[a]) continue;
      along(power_, a, along_power_);
      if (spec_.mixed_sums) along(cross_, a, along_cross_);
      // the density's sums, scaled once and shared by every set
      den_.resize(nr);
      for (int k = 0; k < nr; ++k) den_[k] = scale * along_power_[k * nfields];
      for (int s = 0; s < nsets; ++s) {
        for (int k = 0; k < nr; ++k) sums[s]->denominator[a * nr + k] += den_[k];
        for (size_t c = 0; c < spec_.components.size(); ++c)
          if (spec_.components[c].alpha == a) {
            const int field = 1 + s * nbeta_ + slot_of_beta_[spec_.components[c].beta];
            for (int k = 0; k < nr; ++k) {
              sums[s]->numerator[c * nr + k] += scale * along_power_[k * nfields + field];
              if (spec_.mixed_sums)
                sums[s]->mixed[c * nr + k] += scale * along_cross_[k * nfields + field];
            }
          }
      }
    }
    if (spec_.map_half > 0) add_map(nsets, sums);
    for (auto *s : sums) ++s->frames;
  }

 private:
  // The 2-D map: the inverse transform of each field's power |F(q)|^2 is sum_ij a_i a_j
  // D(dx - x_ij) D(dy - y_ij) on the grid points (the deposit's autocorrelation, as in
  // add_along); the window |i| <= kx, |j| <= ky is added to the sums.
  void add_map(int nsets, const std::vector<CorrelationSums *> &sums) {
    const size_t modes = static_cast<size_t>(mx_) * myc_;
    Transform &t = *t_;
    const int nfields = t.fields;
    if (!t.map_plan) {
      t.map_in = fftw_alloc_complex(modes * nfields);
      t.map_out = fftw_alloc_real(static_cast<size_t>(mx_) * my_ * nfields);
      int n[2] = {mx_, my_};
      t.map_plan = fftw_plan_many_dft_c2r(2, n, nfields, t.map_in, nullptr, nfields, 1, t.map_out,
                                          nullptr, nfields, 1, FFTW_ESTIMATE);
    }
    for (size_t m = 0; m < modes * nfields; ++m) {
      const fftw_complex &c = t.spectrum[m];
      t.map_in[m][0] = c[0] * c[0] + c[1] * c[1];
      t.map_in[m][1] = 0;
    }
    fftw_execute(t.map_plan);
    const double scale = (hx_ * hy_) * (hx_ * hy_) / spec_.plane.area();
    const int kx = map_.kx, ky = map_.ky, ny = map_.ny(), cells = map_.cells();
    for (int i = -kx; i <= kx; ++i)
      for (int j = -ky; j <= ky; ++j) {
        const size_t grid =
            (static_cast<size_t>((i + mx_) % mx_) * my_ + (j + my_) % my_) * nfields;
        const int cell = (i + kx) * ny + (j + ky);
        for (int s = 0; s < nsets; ++s) {
          sums[s]->map_denominator[cell] += scale * t.map_out[grid];
          for (int b = 0; b < 3; ++b)
            if (beta_used_[b])
              sums[s]->map_numerator[static_cast<size_t>(b) * cells + cell] +=
                  scale * t.map_out[grid + 1 + s * nbeta_ + slot_of_beta_[b]];
        }
      }
  }

  // The deposit's stride: the field count rounded up to whole SIMD vectors, so that the
  // innermost loop of deposit() is whole vector operations (the padding fields stay zero and are
  // not transformed; each field's numbers are those of an unpadded grid, bit for bit).
  static int padded(int fields) { return (fields + kLanes - 1) / kLanes * kLanes; }

  // The grids and FFTW plans for one field count. A few are kept: the valid lags of a sample,
  // and so the field count, change from sample to sample (a lag's snapshots come every stride
  // steps: at lags 200 ... 20000 every 100, lag 6000 is ready every 2nd sample, 20000 every 5th),
  // and planning anew with fresh, page-faulting grids at every change cost more than the
  // transforms themselves (issue #12: 2 ms instead of 1 per sample on the rank holding them).
  struct Transform {
    int fields = 0, stride = 0;
    double *real = nullptr;            // [ix][iy][stride]
    fftw_complex *spectrum = nullptr;  // [qx][qy][fields]
    fftw_plan plan = nullptr;
    fftw_complex *map_in = nullptr;  // the 2-D map's inverse transform, made when asked for
    double *map_out = nullptr;
    fftw_plan map_plan = nullptr;
    long last_used = 0;
    Transform() = default;
    Transform(const Transform &) = delete;
    Transform &operator=(const Transform &) = delete;
    ~Transform() {
      if (plan) fftw_destroy_plan(plan);
      if (map_plan) fftw_destroy_plan(map_plan);
      fftw_free(real);
      fftw_free(spectrum);
      fftw_free(map_in);
      fftw_free(map_out);
    }
  };
  void prepare(int fields) {
    ++uses_;
    for (auto &t : transforms_)
      if (t->fields == fields) {
        t_ = t.get();
        t_->last_used = uses_;
        return;
      }
    if (transforms_.size() >= kKeptTransforms) {
      // the least recently used goes (the memory stays bounded: grids up to kShareBytes each)
      auto oldest = std::min_element(
          transforms_.begin(), transforms_.end(),
          [](const auto &a, const auto &b) { return a->last_used < b->last_used; });
      transforms_.erase(oldest);
    }
    auto t = std::make_unique<Transform>();
    t->fields = fields;
    t->stride = padded(fields);
    t->real = fftw_alloc_real(static_cast<size_t>(mx_) * my_ * t->stride);
    t->spectrum = fftw_alloc_complex(static_cast<size_t>(mx_) * myc_ * fields);
    int n[2] = {mx_, my_};
    t->plan = fftw_plan_many_dft_r2c(2, n, fields, t->real, nullptr, t->stride, 1, t->spectrum,
                                     nullptr, fields, 1, FFTW_ESTIMATE);
    t->last_used = uses_;
    t_ = t.get();
    transforms_.push_back(std::move(t));
  }

  void deposit(const std::vector<double> &xs, const std::vector<double> &ys,
               const std::vector<const std::vector<Vec3> *> &us) {
    const int nf = t_->stride;
    const GrainAdder add_grain = grain_adder(nf);
    double *const real = t_->real;
    std::fill(real, real + static_cast<size_t>(mx_) * my_ * nf, 0.0);
    const int sx = static_cast<int>(std::ceil(support_ / hx_)),
              sy = static_cast<int>(std::ceil(support_ / hy_));
    wx_.resize(2 * sx + 1);
    ix_.resize(2 * sx + 1);
    wy_.resize(2 * sy + 1);
    iy_.resize(2 * sy + 1);
    values_.assign(nf, 0.0);
    const double inv2s2 = 1.0 / (2 * sigma_ * sigma_);
    const double norm = 1.0 / (kTwoPi * sigma_ * sigma_);
    for (size_t p = 0; p < xs.size(); ++p) {
      double x = PeriodicPlane::wrap(xs[p], spec_.plane.xlo, spec_.plane.lx) - spec_.plane.xlo;
      double y = PeriodicPlane::wrap(ys[p], spec_.plane.ylo, spec_.plane.ly) - spec_.plane.ylo;
      int cx = static_cast<int>(std::floor(x / hx_)), cy = static_cast<int>(std::floor(y / hy_));
      for (int o = -sx; o <= sx; ++o) {
        double d = (cx + o) * hx_ - x;
        wx_[o + sx] = std::exp(-d * d * inv2s2);
      }
      for (int o = -sy; o <= sy; ++o) {
        double d = (cy + o) * hy_ - y;
        wy_[o + sy] = norm * std::exp(-d * d * inv2s2);
        iy_[o + sy] = ((cy + o) % my_ + my_) % my_;
      }
      values_[0] = 1.0;
      for (size_t s = 0; s < us.size(); ++s)
        for (int b = 0; b < 3; ++b)
          if (beta_used_[b]) values_[1 + s * nbeta_ + slot_of_beta_[b]] = (*us[s])[p][b];
      for (int o = -sx; o <= sx; ++o) ix_[o + sx] = ((cx + o) % mx_ + mx_) % mx_;
      add_grain(real, static_cast<size_t>(my_) * nf, {ix_.data(), wx_.data(), 2 * sx + 1},
                {iy_.data(), wy_.data(), 2 * sy + 1}, values_.data(), nf);
    }
  }

  // A grain's cells along one axis: their grid indices and Gaussian weights.
  struct Footprint {
    const int *index;
    const double *weight;
    int count;
  };
  using GrainAdder = void (*)(double *, size_t, Footprint, Footprint, const double *, int);

  // One grain's deposit: cell (ix[o], iy[q]) gets w_x[o] w_y[q] times each of the grain's values.
  // The stride is a template constant for the common field counts: the field loop is then a
  // few whole vector operations, without the run-time alias checks and remainder loops of a
  // loop over a variable count (that overhead was a third of the deposit, issue #12). The same
  // multiply-adds in the same order as the generic loop: the same bits.
  typedef double Lanes __attribute__((vector_size(kLanes * sizeof(double))));
  template <int Stride>
  static void add_grain_fixed(double *real, size_t row_stride, Footprint x, Footprint y,
                              const double *values, int) {
    constexpr int kVectors = Stride / kLanes;
    Lanes v[kVectors];
    std::memcpy(v, values, sizeof v);
    for (int o = 0; o < x.count; ++o) {
      double *row = real + x.index[o] * row_stride;
      for (int q = 0; q < y.count; ++q) {
        double *cell = row + static_cast<size_t>(y.index[q]) * Stride;
        const double w = x.weight[o] * y.weight[q];
        for (int k = 0; k < kVectors; ++k) {
          Lanes c;
          std::memcpy(&c, cell + kLanes * k, sizeof c);
          c += w * v[k];
          std::memcpy(cell + kLanes * k, &c, sizeof c);
        }
      }
    }
  }
  static void add_grain_any(double *real, size_t row_stride, Footprint x, Footprint y,
                            const double *values, int stride) {
    for (int o = 0; o < x.count; ++o) {
      double *row = real + x.index[o] * row_stride;
      for (int q = 0; q < y.count; ++q) {
        double *__restrict cell = row + static_cast<size_t>(y.index[q]) * stride;
        const double w = x.weight[o] * y.weight[q];
        for (int f = 0; f < stride; f += kLanes)  // whole vectors (the stride is padded)
          for (int g = 0; g < kLanes; ++g) cell[f + g] += w * values[f + g];
      }
    }
  }
  static GrainAdder grain_adder(int stride) {
    static constexpr GrainAdder kFixed[] = {add_grain_fixed<4>,  add_grain_fixed<8>,
                                            add_grain_fixed<12>, add_grain_fixed<16>,
                                            add_grain_fixed<20>, add_grain_fixed<24>};
    const int k = stride / kLanes - 1;  // strides are whole vectors
    return k >= 0 && k < 6 ? kFixed[k] : add_grain_any;
  }

  // out[k][f]: the sum over modes of spectrum(field f) * cos(q_a r_k), r along direction a, for
  // every field at once (spectrum: the power of each field, or its cross spectrum with the
  // density). The marginal over the other axis, then the cosine sums, each field's additions in
  // the order of a loop over that field alone, but every loop runs across the fields in whole
  // vectors (one field at a time, these strided sums were a sixth of the kernel, issue #12).
  void along(const std::vector<double> &spectrum, int a, std::vector<double> &out) {
    const int count = a == 0 ? mx_ : myc_, nfields = t_->fields;
    marginal_.assign(static_cast<size_t>(count) * nfields, 0.0);
    for (int i = 0; i < mx_; ++i)
      for (int j = 0; j < myc_; ++j) {
        const double *v = &spectrum[(static_cast<size_t>(i) * myc_ + j) * nfields];
        double *m = &marginal_[static_cast<size_t>(a == 0 ? i : j) * nfields];
        for (int f = 0; f < nfields; ++f)
          m[f] += v[f];  // j <= my/2 only: the weight holds the mirror
      }
    const double *table = cos_[a].data();
    out.assign(static_cast<size_t>(spec_.nr) * nfields, 0.0);
    for (int k = 0; k < spec_.nr; ++k) {
      double *total = &out[static_cast<size_t>(k) * nfields];
      for (int i = 0; i < count; ++i) {
        const double *m = &marginal_[static_cast<size_t>(i) * nfields];
        const double c = table[k * count + i];
        for (int f = 0; f < nfields; ++f) total[f] += m[f] * c;
      }
    }
  }

  // cos(q_a r_k) for every stored mode along a, computed once
  void build_cos_tables() {
    for (int a = 0; a < 2; ++a) {
      const int count = a == 0 ? mx_ : myc_;
      const double l = a == 0 ? spec_.plane.lx : spec_.plane.ly;
      cos_[a].resize(static_cast<size_t>(spec_.nr) * count);
      for (int k = 0; k < spec_.nr; ++k)
        for (int i = 0; i < count; ++i) {
          int mode = (a == 0 && i > mx_ / 2) ? i - mx_ : i;
          cos_[a][k * count + i] = std::cos(kTwoPi * mode * (k * spec_.dr) / l);
        }
    }
  }

  CorrelationSpec spec_;
  static constexpr size_t kKeptTransforms = 4;
  int mx_, my_, myc_, nbeta_ = 0;
  double hx_, hy_, sigma_, support_;
  std::array<bool, 3> beta_used_{false, false, false};
  std::array<int, 3> slot_of_beta_{-1, -1, -1};
  std::vector<std::unique_ptr<Transform>> transforms_;
  Transform *t_ = nullptr;  // the one in use
  long uses_ = 0;
  MapGrid map_;
  std::vector<double> power_, cross_, along_power_, along_cross_, den_, weight_, marginal_, wx_,
      wy_, values_, cos_[2];
  std::vector<int> ix_, iy_;
};

}  // namespace

MapGrid map_grid(const CorrelationSpec &spec) {
  MapGrid g;
  const double h = fft_grid_spacing(spec);
  g.mx = fft_size(static_cast<int>(std::ceil(spec.plane.lx / h)));
  g.my = fft_size(static_cast<int>(std::ceil(spec.plane.ly / h)));
  g.hx = spec.plane.lx / g.mx;
  g.hy = spec.plane.ly / g.my;
  if (spec.map_half > 0) {
    g.kx = std::min(static_cast<int>(std::floor(spec.map_half / g.hx + 1e-9)), (g.mx - 1) / 2);
    g.ky = std::min(static_cast<int>(std::floor(spec.map_half / g.hy + 1e-9)), (g.my - 1) / 2);
  }
  return g;
}

double fft_grid_spacing(const CorrelationSpec &spec) {
  return spec.width * 3.141592653589793 / gaussian_cutoff(spec.fft_tolerance);
}

double fft_grid_cells(const CorrelationSpec &spec) {
  const double h = fft_grid_spacing(spec);
  return std::ceil(spec.plane.lx / h) * std::ceil(spec.plane.ly / h);
}

void check_fft_grid(const CorrelationSpec &spec) {
  const double cells = fft_grid_cells(spec);
  if (!(cells <= kMaxFftCells))
    throw std::invalid_argument(
        "width " + KeywordArgs::show(spec.width) + " needs an fft grid of " +
        std::to_string(static_cast<long long>(std::min(cells, 1e18))) + " cells, more than " +
        std::to_string(static_cast<long>(kMaxFftCells)) +
        " (raise width or fftol, or use method direct)");
}

std::unique_ptr<Correlator> make_fft_correlator(const CorrelationSpec &spec) {
  return std::make_unique<Fft>(spec);
}

}  // namespace chutecorr
