// Two-point velocity correlations in a layer (Baran et al. 2006, Sec. II.B, Eq. (8)):
//
//   C_ab(r) = sum_t sum_ij u_b^i u_b^j D(dx_ij + [a=x] r) D(dy_ij + [a=y] r)
//             / sum_t sum_ij D(dx_ij + [a=x] r) D(dy_ij + [a=y] r),
//
// D(s) = exp(-s^2 / 2w^2) / sqrt(2 pi w^2), a in {x, y}, b in {x, y, z}, i = j included,
// separations in the periodic x-y plane taken as the minimum image of the whole argument.
// Numerator and denominator are summed over frames separately; the ratio is taken at the end.
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "geometry.h"
#include "layer.h"

namespace chutecorr {

struct Component {
  int alpha = 0;             // separation direction: 0 = x, 1 = y
  int beta = 0;              // velocity component: 0 = x, 1 = y, 2 = z
  std::string name() const;  // "xx", "xy", ... as C_{alpha beta}
};

// Parses "xx,yy,..." or "all" (the paper's six: xx xy xz yx yy yz). Throws std::invalid_argument.
std::vector<Component> parse_components(const std::string &list);

enum class Kernel { direct, fft, brute_force };

struct CorrelationSpec {
  PeriodicPlane plane;
  double dr = 0.25;  // r grid: r_k = k dr, k = 0 .. nr-1
  int nr = 41;
  double width = 0.4;  // w of the Gaussian D
  std::vector<Component> components;
  // Relative accuracy asked of the kernels: the direct kernel drops pair-bin terms smaller than
  // tolerance x their peak; the fft grid is chosen so that its aliasing error is below
  // fft_tolerance (far below the statistical error of any run; 1e-13 costs 2.8x the time).
  double tolerance = 1e-13;
  double fft_tolerance = 1e-8;
  // Also the mixed sums (CorrelationSums::mixed): what subtracting the time-averaged layer mean
  // instead of the instantaneous one needs afterwards (compute chute/corr mean time).
  bool mixed_sums = false;
  // The 2-D map of the numerator and denominator of Eq. (8) with a separation vector
  // (dx, dy) on the fft grid within |dx|, |dy| <= map_half (0: no map; the fft kernel only).
  double map_half = 0;
  double rmax() const { return dr * (nr - 1); }
  // Separation directions used by the components (denominators are needed only for those).
  std::array<bool, 2> alphas_used() const;
  void validate() const;  // throws std::invalid_argument naming the bad parameter
};

// What compute chute/corr's keywords ask of the correlation: components, dr, nr or rmax, width,
// tol, fftol, map. The r grid is settled once the box is known (finish).
struct CorrelationRequest {
  CorrelationSpec spec;
  std::string components = "all";
  double rmax = -1;   // -1: not given (default: half the box)
  long long nr = -1;  // -1: not given
  // true if the current keyword was one of the above (then read and checked)
  bool parse_keyword(class KeywordArgs &a);
  // Components parsed, nr from rmax and dr (bounded before any allocation), the spec validated
  // for `plane`. Throws ArgumentError naming the keyword.
  CorrelationSpec finish(const PeriodicPlane &plane) const;
};

// The column layout of compute chute/corr's global array, which fix ave/time prints and
// `fitcorr import` reads back: column 0 is r; then, for each lag, the numerators of the
// components in their order, then the denominators of the separation directions the components
// use (x before y). The one place that knows it.
class CorrelationColumns {
 public:
  explicit CorrelationColumns(const std::vector<Component> &components);
  int per_lag() const { return per_lag_; }
  int count(int nlags) const { return 1 + nlags * per_lag_; }
  int numerator(int lag, int comp) const { return 1 + lag * per_lag_ + comp; }
  // -1 if no component separates along alpha
  int denominator(int lag, int alpha) const {
    return used_[alpha] ? 1 + lag * per_lag_ + ncomp_ + (alpha == 1 && used_[0]) : -1;
  }

 private:
  int ncomp_ = 0, per_lag_ = 0;
  std::array<bool, 2> used_{false, false};
};

// Sums for one frame or many. numerator[c * nr + k] for component c; denominator[a * nr + k].
// With spec.mixed_sums, mixed[c * nr + k] = sum_t sum_ij (u_b^i + u_b^j) D D (the numerator's
// weights with one velocity replaced by 1, symmetrised): the frame's numerator for u + delta,
// delta a velocity common to the layer, is numerator + delta mixed + delta^2 denominator.
struct CorrelationSums {
  std::vector<double> numerator, denominator, mixed;
  // With spec.map_half > 0: map_numerator[b * cells + i * ny + j] for velocity component b
  // (x, y, z; zeros for one no component uses) at dx = (i - kx) hx, dy = (j - ky) hy, and
  // map_denominator[i * ny + j] (MapGrid below).
  std::vector<double> map_numerator, map_denominator;
  long frames = 0;
  void reset(const CorrelationSpec &spec);
  void add(const CorrelationSums &other);
  bool finite() const;  // every sum finite (an unstable integration makes them inf or NaN)
  // C_c(r_k) = numerator / denominator (NaN where the denominator is 0).
  double correlation(const CorrelationSpec &spec, int c, int k) const;
};

struct LayerFrame {
  std::vector<double> x, y;  // positions in the plane
  std::vector<Vec3> u;       // velocity fluctuations
};

// Adds one frame's sums to `sums` (which must have been reset for `spec`).
class Correlator {
 public:
  virtual ~Correlator() = default;
  virtual void accumulate(const LayerFrame &frame, CorrelationSums &sums) = 0;
  // Several velocity sets on the same grains (one per lag): adds set s to *sums[s]. Kernels may
  // share the work that depends only on positions (the fft kernel does).
  virtual void accumulate_many(const std::vector<double> &x, const std::vector<double> &y,
                               const std::vector<const std::vector<Vec3> *> &us,
                               const std::vector<CorrelationSums *> &sums);
  virtual Kernel kernel() const = 0;
};

std::unique_ptr<Correlator> make_correlator(const CorrelationSpec &spec, Kernel kernel);

// The cheaper kernel for a layer of `n` grains (operation-count model, documented in
// docs/compute_chute_corr.md).
Kernel choose_kernel(const CorrelationSpec &spec, long n);

// The fft kernel's grid (mx x my cells of hx x hy) and the window of the 2-D map on it:
// 2 kx + 1 by 2 ky + 1 points, kx = floor(map_half / hx) (capped below half the grid).
struct MapGrid {
  int mx = 0, my = 0, kx = 0, ky = 0;
  double hx = 0, hy = 0;
  int nx() const { return 2 * kx + 1; }
  int ny() const { return 2 * ky + 1; }
  int cells() const { return nx() * ny(); }
};
MapGrid map_grid(const CorrelationSpec &spec);

// Grid spacing of the fft kernel: modes beyond its Nyquist wavenumber carry less than the
// tolerance (exp(-w^2 q^2 / 2) < tolerance at q = pi / h).
double fft_grid_spacing(const CorrelationSpec &spec);

// Cells of the fft kernel's grid for `spec` (as a double: it is checked before anything is
// allocated) and the largest grid it accepts: 2^24 cells, ~1.6 GB of fields for six components.
double fft_grid_cells(const CorrelationSpec &spec);
constexpr double kMaxFftCells = 16777216.0;
// Throws std::invalid_argument naming the width if the fft grid would exceed kMaxFftCells.
void check_fft_grid(const CorrelationSpec &spec);

// The largest r grid any spec may ask for (nr), checked before it is allocated.
constexpr double kMaxCorrelationPoints = 1.0e6;

// Half-width of the Gaussian's support, in units of w, for a relative truncation `tolerance`.
double gaussian_cutoff(double tolerance);

}  // namespace chutecorr
