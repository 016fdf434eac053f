// One block of a run: sums over the samples taken in it, so that blocks can be combined (and
// resampled for error bars) without the raw frames. The block owns its shape, the layout of
// every array (the run file's datasets are these arrays, one entry per block: docs/run-file.md),
// the accumulation of a sample and the binning of the velocity histogram; writer, reader,
// importer, analysis and tests use its accessors instead of index arithmetic.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "correlation.h"
#include "layer.h"
#include "profile.h"

namespace chutecorr {

// Sizes of everything a block holds.
struct BlockShape {
  int nlags = 1;  // lags
  int ncomp = 1;  // correlation components
  int nr = 1;     // r grid points
  int nhist = 0;  // velocity-histogram bins (0: none)
  int nz = 0;     // depth-profile bins (0: none)
  // the sums for the time-averaged mean (compute chute/corr mean time): corr/mixed and the three
  // below it
  bool time_mean = false;
  // the 2-D map's window (compute chute/corr map): map_nx x map_ny points (0: no map)
  int map_nx = 0, map_ny = 0;
  bool operator==(const BlockShape &o) const {
    return nlags == o.nlags && ncomp == o.ncomp && nr == o.nr && nhist == o.nhist && nz == o.nz &&
           time_mean == o.time_mean && map_nx == o.map_nx && map_ny == o.map_ny;
  }
};

// The bin of u / sigma in a histogram of `nbins` equal bins over [-range, range), or -1 outside
// it (and for NaN): the bin is found in floating point before any cast, so no value overflows.
int histogram_bin(double u_over_sigma, double range, int nbins);

// fix chute/h5's velocity histogram: `bins` bins of u_a / sigma_a over [-range, range).
struct HistogramSpec {
  static constexpr int kMaxBins = 100000;
  int bins = 60;  // 0: none
  double range = 6.0;
  // "hist Nbins range": true if the current keyword was it (then read and checked)
  bool parse_keyword(class KeywordArgs &a);
};

struct Block;

// One array of a block: its dataset name in the run file, its dimensions and its member.
struct BlockArray {
  const char *name;
  std::vector<std::size_t> dims;
  std::vector<double> Block::*member;
  bool optional = false;  // older files may lack it: read as zeros
  // counts, volumes and sums of squares: a negative value is a damaged file (the reader refuses)
  bool non_negative = false;
  std::size_t size() const;
};

struct Block {
  std::int64_t step_first = 0, step_last = 0;
  double samples = 0;  // samples taken in the block
  // correlation sums over the block's frames
  std::vector<double> corr_numerator;    // numerator(lag, comp, k)
  std::vector<double> corr_denominator;  // denominator(lag, alpha, k), alpha = x, y
  std::vector<double> corr_frames;       // [lag] frames with a valid layer
  // For the time-averaged mean (shape.time_mean), per lag, component c = (alpha, beta) and r,
  // summed over frames t: M_t = CorrelationSums::mixed, vbar_t = the layer's mean velocity
  // (beta component) and D_t = the denominator (alpha): sum M_t, sum vbar_t M_t,
  // sum vbar_t D_t, sum vbar_t^2 D_t (time_mean_correlation).
  std::vector<double> corr_mixed, corr_mixed_vbar, corr_den_vbar, corr_den_vbar2;
  // The 2-D map (shape.map_nx > 0): map_numerator(lag, b, i, j) for velocity component b and
  // map_denominator(lag, i, j), at dx = (i - (nx-1)/2) hx, dy = (j - (ny-1)/2) hy (run-file
  // attributes map_dx, map_dy); CorrelationSums::map_* summed over frames.
  std::vector<double> corr_map_numerator, corr_map_denominator;
  // layer statistics, summed over the valid samples
  std::vector<double> layer_samples;  // [lag] valid samples
  std::vector<double> layer_count;    // [lag] sum of N_layer
  std::vector<double> layer_vbar;     // vbar(lag, a): sum of the layer's mean velocity
  std::vector<double> layer_u2;       // u2(lag, a): sum of <u_a^2>
  std::vector<double> hist;           // hist(lag, a, bin): counts of u_a / sigma_a in bins
  // instantaneous velocity fluctuations of the layer (grain velocities, not displacements):
  // sums of <u_x^2>, <u_y^2>, <u_z^2> and the number of samples with a non-empty layer. Files
  // written before it existed read as zeros (RunFile::has_u2_inst false).
  std::vector<double> layer_u2_inst;  // [4]
  // depth profiles, summed over samples
  std::vector<double> profile_volume;  // [z] grain volume inside each bin
  std::vector<double> profile_count;   // [z] grain centres in each bin
  std::vector<double> profile_vx;      // [z] sum of v_x of those grains
  std::vector<double> profile_v2;      // profile_temperature(z, a): sum of (v_a - <v_a>)^2

  // The arrays a block of this shape holds (the histogram and profiles only if asked for).
  static std::vector<BlockArray> arrays(const BlockShape &s);
  void resize(const BlockShape &s);  // zero-filled
  const BlockShape &shape() const { return shape_; }
  void add(const Block &o);  // sums; steps span both; throws RunFileError on another shape

  double &numerator(int lag, int comp, int k) {
    return corr_numerator[at(lag, shape_.ncomp, comp, k)];
  }
  double numerator(int lag, int comp, int k) const {
    return corr_numerator[at(lag, shape_.ncomp, comp, k)];
  }
  double &denominator(int lag, int alpha, int k) { return corr_denominator[at(lag, 2, alpha, k)]; }
  double denominator(int lag, int alpha, int k) const {
    return corr_denominator[at(lag, 2, alpha, k)];
  }
  // C(r_k) of component `comp` (separation direction `alpha`): numerator / denominator, NaN where
  // no pair weight reached r_k.
  double correlation(int lag, int comp, int alpha, int k) const;
  // The same with u relative to the time-averaged mean Vbar of the block's frames instead of
  // the instantaneous mean (the variant of the paper's Fig. surfgl, Sec. III.A): each frame's u
  // is shifted by delta_t = vbar_t - Vbar, so the numerator becomes
  //   sum N_t + sum vbar_t M_t - Vbar sum M_t + sum vbar_t^2 D_t - 2 Vbar sum vbar_t D_t
  //   + Vbar^2 sum D_t,
  // exact for any set of blocks added together (Vbar is taken over that set). Needs
  // shape.time_mean; throws std::logic_error otherwise.
  double time_mean_correlation(int lag, int comp, int alpha, int beta, int k) const;
  double map_numerator(int lag, int b, int i, int j) const {
    return corr_map_numerator[((static_cast<std::size_t>(lag) * 3 + b) * shape_.map_nx + i) *
                                  shape_.map_ny +
                              j];
  }
  double map_denominator(int lag, int i, int j) const {
    return corr_map_denominator[(static_cast<std::size_t>(lag) * shape_.map_nx + i) *
                                    shape_.map_ny +
                                j];
  }
  double &vbar(int lag, int a) { return layer_vbar[3 * static_cast<std::size_t>(lag) + a]; }
  double vbar(int lag, int a) const { return layer_vbar[3 * static_cast<std::size_t>(lag) + a]; }
  double &u2(int lag, int a) { return layer_u2[3 * static_cast<std::size_t>(lag) + a]; }
  double u2(int lag, int a) const { return layer_u2[3 * static_cast<std::size_t>(lag) + a]; }
  double &hist_count(int lag, int a, int bin) { return hist[hist_at(lag, a, bin)]; }
  double hist_count(int lag, int a, int bin) const { return hist[hist_at(lag, a, bin)]; }
  double &profile_temperature(int z, int a) {
    return profile_v2[3 * static_cast<std::size_t>(z) + a];
  }
  double profile_temperature(int z, int a) const {
    return profile_v2[3 * static_cast<std::size_t>(z) + a];
  }

  // Accumulation of one sample, in this order: begin_sample, then what the sample has.
  void begin_sample(std::int64_t step);
  // The layer's instantaneous <u_a^2> (counted only for a non-empty layer).
  void add_instant(const LayerVelocities &inst);
  // One valid frame of lag `lag`: its correlation sums (throws std::invalid_argument if their
  // shape is not this block's) and the layer's statistics.
  void add_frame(int lag, const CorrelationSums &sums, const LayerVelocities &v);
  // With shape.time_mean: the frame's terms of time_mean_correlation (sums.mixed needed;
  // `components` as the sums were made for).
  void add_time_mean_terms(int lag, const CorrelationSums &sums, const LayerVelocities &v,
                           const std::vector<Component> &components);
  // Histogram of u_a / sigma_a over [-range, range), sigma_a = sqrt(mean_square[a]) the frame's
  // rms (a component whose rms is 0 adds nothing; values outside the range are not counted).
  void add_velocity_histogram(int lag, const std::vector<Vec3> &u, const Vec3 &mean_square,
                              double range);
  // One sample's depth profile (already summed over ranks).
  void add_profile(const ProfileSample &p);

 private:
  std::size_t at(int lag, int rows, int row, int k) const {
    return (static_cast<std::size_t>(lag) * rows + row) * shape_.nr + k;
  }
  std::size_t hist_at(int lag, int a, int bin) const {
    return (static_cast<std::size_t>(lag) * 3 + a) * shape_.nhist + bin;
  }
  BlockShape shape_;
};

}  // namespace chutecorr
