#include "block.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "keyword_args.h"
#include "runfile.h"

namespace chutecorr {

bool HistogramSpec::parse_keyword(KeywordArgs &a) {
  if (!a.is("hist", 2)) return false;
  const std::string message = "hist needs 0.." + std::to_string(kMaxBins) +
                              " bins and a positive finite range, got " + a.text(1) + " " +
                              a.text(2);
  const long long n = a.integer_or(1, message);
  const double r = a.number_or(2, message);
  if (n < 0 || n > kMaxBins || !(r > 0)) a.fail(message);
  bins = static_cast<int>(n);
  range = r;
  return true;
}

int histogram_bin(double u_over_sigma, double range, int nbins) {
  const double b = std::floor((u_over_sigma + range) / (2 * range) * nbins);
  // NaN fails both comparisons
  if (!(b >= 0 && b < nbins)) return -1;
  return static_cast<int>(b);
}

std::size_t BlockArray::size() const {
  std::size_t p = 1;
  for (std::size_t d : dims) p *= d;
  return p;
}

std::vector<BlockArray> Block::arrays(const BlockShape &s) {
  auto n = [](int v) { return static_cast<std::size_t>(v); };
  constexpr bool kOptional = true, kRequired = false, kNonNegative = true;
  std::vector<BlockArray> f = {
      {"corr/numerator", {n(s.nlags), n(s.ncomp), n(s.nr)}, &Block::corr_numerator},
      {"corr/denominator", {n(s.nlags), 2, n(s.nr)}, &Block::corr_denominator},
      {"corr/frames", {n(s.nlags)}, &Block::corr_frames, kRequired, kNonNegative},
      {"layer/samples", {n(s.nlags)}, &Block::layer_samples, kRequired, kNonNegative},
      {"layer/count", {n(s.nlags)}, &Block::layer_count, kRequired, kNonNegative},
      {"layer/vbar", {n(s.nlags), 3}, &Block::layer_vbar},
      {"layer/u2", {n(s.nlags), 3}, &Block::layer_u2, kRequired, kNonNegative},
      {"layer/u2_inst", {4}, &Block::layer_u2_inst, kOptional, kNonNegative},
  };
  if (s.time_mean)
    for (auto [name, member] : {std::pair{"corr/mixed", &Block::corr_mixed},
                                {"corr/mixed_vbar", &Block::corr_mixed_vbar},
                                {"corr/den_vbar", &Block::corr_den_vbar},
                                {"corr/den_vbar2", &Block::corr_den_vbar2}})
      f.push_back({name, {n(s.nlags), n(s.ncomp), n(s.nr)}, member});
  if (s.map_nx > 0) {
    f.push_back({"corr/map_numerator",
                 {n(s.nlags), 3, n(s.map_nx), n(s.map_ny)},
                 &Block::corr_map_numerator});
    f.push_back({"corr/map_denominator",
                 {n(s.nlags), n(s.map_nx), n(s.map_ny)},
                 &Block::corr_map_denominator});
  }
  if (s.nhist > 0)
    f.push_back({"hist/u", {n(s.nlags), 3, n(s.nhist)}, &Block::hist, kRequired, kNonNegative});
  if (s.nz > 0) {
    f.push_back({"profile/volume", {n(s.nz)}, &Block::profile_volume, kRequired, kNonNegative});
    f.push_back({"profile/count", {n(s.nz)}, &Block::profile_count, kRequired, kNonNegative});
    f.push_back({"profile/vx", {n(s.nz)}, &Block::profile_vx});
    f.push_back({"profile/v2", {n(s.nz), 3}, &Block::profile_v2});
  }
  return f;
}

void Block::resize(const BlockShape &s) {
  shape_ = s;
  for (const BlockArray &f : arrays(s)) (this->*f.member).assign(f.size(), 0.0);
}

void Block::add(const Block &o) {
  if (!(shape_ == o.shape_)) throw RunFileError("blocks of different shapes");
  if (samples == 0) step_first = o.step_first;
  step_last = std::max(step_last, o.step_last);
  samples += o.samples;
  for (const BlockArray &f : arrays(shape_)) {
    std::vector<double> &a = this->*f.member;
    const std::vector<double> &b = o.*f.member;
    for (std::size_t i = 0; i < a.size(); ++i) a[i] += b[i];
  }
}

double Block::correlation(int lag, int comp, int alpha, int k) const {
  const double den = denominator(lag, alpha, k);
  return den > 0 ? numerator(lag, comp, k) / den : NAN;
}

double Block::time_mean_correlation(int lag, int comp, int alpha, int beta, int k) const {
  if (!shape_.time_mean)
    throw std::logic_error("the time-averaged mean needs a run file written with mean time");
  const double den = denominator(lag, alpha, k), frames = layer_samples[lag];
  if (!(den > 0) || !(frames > 0)) return NAN;
  const double v = vbar(lag, beta) / frames;  // Vbar over the frames of these blocks
  const std::size_t i = at(lag, shape_.ncomp, comp, k);
  const double num = corr_numerator[i] + corr_mixed_vbar[i] - v * corr_mixed[i] +
                     corr_den_vbar2[i] - 2 * v * corr_den_vbar[i] + v * v * den;
  return num / den;
}

void Block::begin_sample(std::int64_t step) {
  if (samples == 0) step_first = step;
  step_last = step;
  samples += 1;
}

void Block::add_instant(const LayerVelocities &inst) {
  if (inst.count <= 0) return;
  for (int a = 0; a < 3; ++a) layer_u2_inst[a] += inst.mean_square[a];
  layer_u2_inst[3] += 1;
}

void Block::add_frame(int lag, const CorrelationSums &sums, const LayerVelocities &v) {
  const std::size_t nn = static_cast<std::size_t>(shape_.ncomp) * shape_.nr;
  const std::size_t nd = 2 * static_cast<std::size_t>(shape_.nr);
  if (sums.numerator.size() != nn || sums.denominator.size() != nd)
    throw std::invalid_argument("correlation sums of another shape than the block's");
  for (std::size_t i = 0; i < nn; ++i) corr_numerator[lag * nn + i] += sums.numerator[i];
  for (std::size_t i = 0; i < nd; ++i) corr_denominator[lag * nd + i] += sums.denominator[i];
  if (shape_.map_nx > 0) {
    const std::size_t cells = static_cast<std::size_t>(shape_.map_nx) * shape_.map_ny;
    if (sums.map_denominator.size() != cells || sums.map_numerator.size() != 3 * cells)
      throw std::invalid_argument("a correlation map of another window than the block's");
    for (std::size_t i = 0; i < 3 * cells; ++i)
      corr_map_numerator[lag * 3 * cells + i] += sums.map_numerator[i];
    for (std::size_t i = 0; i < cells; ++i)
      corr_map_denominator[lag * cells + i] += sums.map_denominator[i];
  }
  corr_frames[lag] += 1;
  layer_samples[lag] += 1;
  layer_count[lag] += static_cast<double>(v.count);
  for (int a = 0; a < 3; ++a) {
    vbar(lag, a) += v.mean[a];
    u2(lag, a) += v.mean_square[a];
  }
}

void Block::add_time_mean_terms(int lag, const CorrelationSums &sums, const LayerVelocities &v,
                                const std::vector<Component> &components) {
  if (!shape_.time_mean) return;
  const std::size_t nn = static_cast<std::size_t>(shape_.ncomp) * shape_.nr;
  if (sums.mixed.size() != nn || components.size() != static_cast<std::size_t>(shape_.ncomp))
    throw std::invalid_argument("mixed sums of another shape than the block's (mean time)");
  for (int c = 0; c < shape_.ncomp; ++c) {
    const double vb = v.mean[components[c].beta];
    for (int k = 0; k < shape_.nr; ++k) {
      const std::size_t i = at(lag, shape_.ncomp, c, k);
      const double m = sums.mixed[static_cast<std::size_t>(c) * shape_.nr + k];
      const double d =
          sums.denominator[static_cast<std::size_t>(components[c].alpha) * shape_.nr + k];
      corr_mixed[i] += m;
      corr_mixed_vbar[i] += vb * m;
      corr_den_vbar[i] += vb * d;
      corr_den_vbar2[i] += vb * vb * d;
    }
  }
}

void Block::add_velocity_histogram(int lag, const std::vector<Vec3> &u, const Vec3 &mean_square,
                                   double range) {
  if (shape_.nhist <= 0) return;
  for (int a = 0; a < 3; ++a) {
    const double sigma = std::sqrt(mean_square[a]);
    if (!(sigma > 0)) continue;
    for (const Vec3 &ui : u) {
      const int b = histogram_bin(ui[a] / sigma, range, shape_.nhist);
      if (b >= 0) hist_count(lag, a, b) += 1;
    }
  }
}

void Block::add_profile(const ProfileSample &p) {
  p.finish(profile_volume, profile_count, profile_vx, profile_v2);
}

}  // namespace chutecorr
