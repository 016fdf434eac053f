#include "analysis.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "blocking.h"
#include "fit.h"
#include "keyword_args.h"
#include "random.h"
#include "run_description.h"

namespace chutecorr {

namespace {

// The fit on every stride-th r point (the fit's own r spacing).
ExponentialFit fit_curve(const std::vector<double> &r, const std::vector<double> &c,
                         const AnalysisOptions &o) {
  int stride = fit_stride(o, r.size() > 1 ? r[1] - r[0] : 1.0);
  if (stride <= 1) return fit_exponential(r, c, o.fit_points, o.fit_rmin, o.fit_rmax);
  std::vector<double> rs, cs;
  for (size_t k = 0; k < r.size(); k += stride) {
    rs.push_back(r[k]);
    cs.push_back(c[k]);
  }
  return fit_exponential(rs, cs, o.fit_points, o.fit_rmin, o.fit_rmax);
}

// Everything that is a function of one (summed) block: used for the estimate and, on resampled
// sums, for the bootstrap.
struct Point {
  double phi_bulk = NAN, vx = NAN, gammadot = NAN, inertial = NAN, inertial_bulk = NAN,
         lambda_eps = NAN;
  double u2[3] = {NAN, NAN, NAN}, u2_inst[3] = {NAN, NAN, NAN};
  std::vector<std::vector<double>> lambda, length;  // [lag][component]
  bool extrapolated = false;
  bool beyond = false;  // the strain asked for lies beyond what extrapolation may reach
};

struct Context {
  const RunFile &run;
  const AnalysisOptions &opt;
  std::vector<double> r, lags_tau, lags_steps;
  std::vector<std::string> names;
  double area, bin, zlo, g, theta, z_layer;
  int yy = -1;                 // index of the yy component, -1 if absent
  std::vector<char> phi_bins;  // the bins averaged into phi_bulk: in the window, in the pile
};

// C(r_k) of component c at lag l, with the instantaneous or the time-averaged mean subtracted
double curve_point(const Context &ctx, const Block &b, int l, int c, int k) {
  const int alpha = ctx.names[c][0] - 'x', beta = ctx.names[c][1] - 'x';
  return ctx.opt.time_mean ? b.time_mean_correlation(l, c, alpha, beta, k)
                           : b.correlation(l, c, alpha, k);
}

ProfileResult profiles(const Context &ctx, const Block &b) {
  ProfileResult p;
  const int nz = ctx.run.shape.nz;
  double samples = b.samples;
  for (int i = 0; i < nz; ++i) {
    p.z.push_back(ctx.zlo + (i + 0.5) * ctx.bin);
    double phi = samples > 0 ? b.profile_volume[i] / (samples * ctx.area * ctx.bin) : NAN;
    p.phi.push_back(phi);
    double n = b.profile_count[i];
    p.vx.push_back(n > 0 ? b.profile_vx[i] / n : NAN);
    double t = 0;
    for (int a = 0; a < 3; ++a) t += b.profile_temperature(i, a);
    p.temperature.push_back(n > 0 ? t / (3 * n) : NAN);
  }
  return p;
}

// gdot at z0 from the local quadratic fit of the v_x profile. Only the bins near z0 are handed to
// the fit (the profile's z ascend): a file may have up to 10^6 bins, and the profile's I(z) asks
// for gdot at every one of them.
double shear_rate(const Context &ctx, const ProfileResult &p, double z0) {
  const double reach = ctx.opt.gdot_window + ctx.bin;  // local_fit keeps |z - z0| <= window
  const auto first = std::lower_bound(p.z.begin(), p.z.end(), z0 - reach) - p.z.begin();
  const auto last = std::upper_bound(p.z.begin(), p.z.end(), z0 + reach) - p.z.begin();
  std::vector<double> z, v;
  for (auto i = first; i < last; ++i)
    if (std::isfinite(p.vx[i])) {
      z.push_back(p.z[i]);
      v.push_back(p.vx[i]);
    }
  LocalSlope s = local_fit(z, v, z0, ctx.opt.gdot_window);
  return s.ok ? s.slope : NAN;
}

// Weight of the grains above a height per unit area over rho_g g cos(theta): the integral of phi
// above it. Summed once from the top down, so that it is known above every bin in one pass (the
// profile's I(z) asks for it at each of up to 10^6 bins; a sum per bin took hours).
class Overburden {
 public:
  Overburden(const ProfileResult &p, double bin, double zlo)
      : phi_(p.phi), bin_(bin), zlo_(zlo), above_(p.phi.size() + 1, 0.0) {
    for (size_t i = p.phi.size(); i-- > 0;)
      above_[i] = above_[i + 1] + (std::isfinite(p.phi[i]) ? p.phi[i] * bin : 0.0);
  }
  double at(double z0) const {
    const size_t n = phi_.size();
    if (n == 0 || !(z0 > zlo_)) return above_[0];
    const double from_bottom = (z0 - zlo_) / bin_;
    if (from_bottom >= static_cast<double>(n)) return 0.0;
    const size_t i = static_cast<size_t>(from_bottom);
    const double top = zlo_ + (i + 1) * bin_;  // the part of z0's own bin above it, then the rest
    return (std::isfinite(phi_[i]) ? phi_[i] * (top - z0) : 0.0) + above_[i + 1];
  }

 private:
  const std::vector<double> &phi_;
  double bin_, zlo_;
  std::vector<double> above_;  // above_[i]: the integral over bins i, i + 1, ...
};

Point evaluate(const Context &ctx, const Block &b) {
  Point pt;
  const BlockShape &s = ctx.run.shape;
  if (s.nz > 0 && b.samples > 0) {
    ProfileResult prof = profiles(ctx, b);
    double sum = 0;
    int n = 0;
    for (size_t i = 0; i < prof.z.size(); ++i)
      if (ctx.phi_bins[i] && std::isfinite(prof.phi[i])) {
        sum += prof.phi[i];
        ++n;
      }
    pt.phi_bulk = n ? sum / n : NAN;
    pt.gammadot = shear_rate(ctx, prof, ctx.z_layer);
    double pressure = ctx.g * std::cos(ctx.theta * M_PI / 180) *
                      Overburden(prof, ctx.bin, ctx.zlo).at(ctx.z_layer);
    pt.inertial = pressure > 0 ? pt.gammadot * ctx.opt.diameter / std::sqrt(pressure) : NAN;
    pt.inertial_bulk = pt.inertial * std::sqrt(pt.phi_bulk);
  }
  if (b.layer_samples[0] > 0) {
    pt.vx = b.vbar(0, 0) / b.layer_samples[0];
    for (int a = 0; a < 3; ++a) pt.u2[a] = b.u2(0, a) / b.layer_samples[0];
  }
  if (b.layer_u2_inst.size() == 4 && b.layer_u2_inst[3] > 0)
    for (int a = 0; a < 3; ++a) pt.u2_inst[a] = b.layer_u2_inst[a] / b.layer_u2_inst[3];
  pt.lambda.assign(s.nlags, std::vector<double>(s.ncomp, NAN));
  pt.length = pt.lambda;
  std::vector<double> eps, lyy;
  for (int l = 0; l < s.nlags; ++l) {
    for (int c = 0; c < s.ncomp; ++c) {
      std::vector<double> curve(s.nr);
      for (int k = 0; k < s.nr; ++k) curve[k] = curve_point(ctx, b, l, c, k);
      ExponentialFit f = fit_curve(ctx.r, curve, ctx.opt);
      pt.lambda[l][c] = f.ok ? f.lambda : NAN;
      pt.length[l][c] = decay_length(ctx.r, curve, ctx.opt.decay_fraction);
    }
    if (ctx.yy >= 0 && std::isfinite(pt.gammadot) && std::isfinite(pt.lambda[l][ctx.yy])) {
      eps.push_back(pt.gammadot * ctx.lags_tau[l]);
      lyy.push_back(pt.lambda[l][ctx.yy]);
    }
  }
  if (!eps.empty()) pt.lambda_eps = interpolate_log(eps, lyy, ctx.opt.epsilon, &pt.extrapolated);
  if (pt.extrapolated) {
    // at most one lag spacing (in ln eps) beyond the lags' strains (a factor 3, the paper's
    // spacing, with one lag): further out the straight line in ln eps is no measurement, and
    // reached negative lengths (--epsilon 1e-300 gave lambda_yy = -70, exit 0)
    const size_t n = eps.size();
    const double lo = n > 1 ? eps[0] * eps[0] / eps[1] : eps[0] / 3,
                 hi = n > 1 ? eps[n - 1] * eps[n - 1] / eps[n - 2] : eps[0] * 3;
    if (!(ctx.opt.epsilon >= lo && ctx.opt.epsilon <= hi) || !(pt.lambda_eps > 0)) {
      pt.lambda_eps = NAN;
      pt.beyond = true;
    }
  }
  return pt;
}

double stddev(const std::vector<double> &v) {
  std::vector<double> f;
  for (double x : v)
    if (std::isfinite(x)) f.push_back(x);
  if (f.size() < 2) return NAN;
  double m = std::accumulate(f.begin(), f.end(), 0.0) / f.size(), s = 0;
  for (double x : f) s += (x - m) * (x - m);
  return std::sqrt(s / (f.size() - 1));
}

}  // namespace

double top_layer_height(const std::vector<double> &grains_per_bin, double zlo, double bin,
                        double n) {
  double taken = 0, moment = 0;
  for (size_t i = grains_per_bin.size(); i-- > 0 && taken < n;) {
    double take = std::min(grains_per_bin[i], n - taken);
    taken += take;
    moment += take * (zlo + (i + 0.5) * bin);
  }
  return taken >= n * (1 - 1e-12) && n > 0 ? moment / taken : NAN;
}

double bootstrap_bytes(const BlockShape &shape, double resamples) {
  // a Point, and per lag two vectors (header and heap block, ~16 bytes of allocator overhead) of
  // ncomp doubles
  const double per_lag = 2.0 * (sizeof(std::vector<double>) + 16 + 8.0 * shape.ncomp);
  return resamples * (sizeof(Point) + shape.nlags * per_lag);
}

int fit_stride(const AnalysisOptions &opt, double dr) {
  if (!(opt.fit_spacing > 0)) return 1;
  const double ratio = opt.fit_spacing / dr;  // bounded before it is rounded to an int
  const int stride = ratio < 1e9 ? static_cast<int>(std::lround(ratio)) : 0;
  if (stride < 1 || std::fabs(stride * dr - opt.fit_spacing) > 1e-9 * opt.fit_spacing)
    throw RunFileError("fit spacing " + KeywordArgs::show(opt.fit_spacing) +
                       " is not a multiple of the run file's dr " + KeywordArgs::show(dr));
  return stride;
}

namespace {

struct BlockingChoice {
  int group = 1;
  bool resolved = true;
};

// The resampled-block length: the longest blocking plateau among the quantities of Table I that
// every single block gives a finite value for (a fit of one block's C(r) may fail).
BlockingChoice choose_group(const Context &ctx, const std::vector<Block> &blocks) {
  std::vector<Point> per_block;
  per_block.reserve(blocks.size());
  for (const Block &b : blocks) per_block.push_back(evaluate(ctx, b));
  const std::vector<double Point::*> scalars{&Point::vx, &Point::gammadot, &Point::phi_bulk,
                                             &Point::lambda_eps};
  BlockingChoice choice;
  auto consider = [&](auto get) {
    std::vector<double> series;
    for (const Point &p : per_block) {
      double v = get(p);
      if (!std::isfinite(v)) return;
      series.push_back(v);
    }
    BlockingResult r = blocking_analysis(series);
    choice.group = std::max(choice.group, r.group);
    if (!r.plateau) choice.resolved = false;
  };
  for (auto member : scalars) consider([member](const Point &p) { return p.*member; });
  consider([](const Point &p) { return p.u2_inst[1]; });
  return choice;
}

}  // namespace

RunAnalysis analyse(const RunFile &run, const AnalysisOptions &opt) {
  if (run.blocks.empty()) throw RunFileError("the run file holds no finished block yet");
  Context ctx{run, opt, {}, {}, {}, {}, 0, 0, 0, 1, 0, 0, -1, {}};
  const RunMetadata &m = run.meta;
  check_description(m, run.shape);  // as read_run_file does: a run built in memory too
  const RunDescription d = RunDescription::from_metadata(m);
  // what the analysis reads, said by name where a file lacks it (a file without lags_steps
  // was a segmentation fault; one without profile_zlo had every I, gdot and lambda_yy null)
  auto lacks = [](const char *name, const char *what) {
    throw RunFileError(std::string("the run file lacks attribute ") + name + " (" + what + ")");
  };
  if (!std::isfinite(d.dr) || d.lags_tau.empty() || d.components.empty())
    throw RunFileError("the run file lacks dr, lags_tau or components");
  auto has = [&m](const char *name) { return m.numbers.count(name) > 0; };
  if (d.lags_steps.empty()) lacks("lags_steps", "the lags in steps");
  if (run.shape.nz > 0) {
    if (!has("profile_bin")) lacks("profile_bin", "the depth profiles' bin");
    if (!has("profile_zlo")) lacks("profile_zlo", "the depth profiles' bottom");
    if (!has("area")) lacks("area", "the base area, for phi");
    if (d.layer_is_surface == 0 && !has("layer_zcenter"))
      lacks("layer_zcenter", "the layer's height, for its phi, gdot and strain");
  }
  for (int k = 0; k < run.shape.nr; ++k) ctx.r.push_back(k * d.dr);
  ctx.lags_tau = d.lags_tau;
  ctx.lags_steps = d.lags_steps;
  const std::string &comps = d.components;
  for (size_t p = 0; p < comps.size(); p += 3) ctx.names.push_back(comps.substr(p, 2));
  if (opt.time_mean && !run.shape.time_mean)
    throw RunFileError(
        "--mean time needs a run file written with compute chute/corr mean time "
        "(it holds the sums that subtract the time-averaged mean)");
  for (int c = 0; c < run.shape.ncomp; ++c)
    if (ctx.names[c] == "yy") ctx.yy = c;
  ctx.area = d.area;
  ctx.bin = d.profile_bin;
  ctx.zlo = d.profile_zlo;
  ctx.g = std::isfinite(d.g) ? d.g : 1.0;
  // fitcorr's windows, fit spacing and I (gamma-dot d / sqrt(P / rho)) take the grain diameter as
  // the unit of length, the paper's d = 1 of units lj: grains of another diameter (a run in units
  // si, say) would get I and sigma^2 off by that factor, and windows in the wrong unit
  if (std::isfinite(d.diameter) && std::fabs(d.diameter - opt.diameter) > 1e-9 * opt.diameter)
    throw RunFileError(
        "the run's grains have diameter " + KeywordArgs::show(d.diameter) +
        ": fitcorr measures lengths in grain diameters (d = " + KeywordArgs::show(opt.diameter) +
        ", the paper's units lj); its windows, fit spacing and I would be in the "
        "wrong unit");
  ctx.theta = d.theta;
  ctx.z_layer = d.layer_zcenter;

  Block total = run.total();
  // blocks of no samples hold no sums (read_run_file): nothing to fit, said as such (a file of
  // 10^5 empty blocks ended, after a minute of bootstrap, in "no correlation function could be
  // fitted" for every component)
  if (!(total.samples > 0))
    throw RunFileError("the run file's " + std::to_string(run.blocks.size()) +
                       " blocks hold no samples");
  // A surface layer has no fixed centre: read its shear rate and strain at its mean height, which
  // only the profiles tell (without them its height is unknown; the file's layer_zcenter, 0 for a
  // surface layer, was printed as "z_layer 0.00").
  if (d.layer_is_surface != 0) ctx.z_layer = NAN;
  if (d.layer_is_surface != 0 && run.shape.nz > 0 && total.samples > 0) {
    std::vector<double> per_sample(run.shape.nz);
    for (int i = 0; i < run.shape.nz; ++i) per_sample[i] = total.profile_count[i] / total.samples;
    ctx.z_layer = top_layer_height(per_sample, ctx.zlo, ctx.bin, d.layer_surface_count);
  }

  // phi_bulk averages the bins within --phi-window of the layer that the pile ever reached: a
  // window beyond the pile's surface averaged its empty bins in (--phi-window 1e300: 0.241 for
  // 0.585, exit 0; a surface layer's default window reaches above the pile too)
  std::vector<std::string> notes;
  ctx.phi_bins.assign(run.shape.nz, 0);
  int empty = 0, in_window = 0;
  double empty_from = INFINITY;
  for (int i = 0; i < run.shape.nz; ++i) {
    const double z = ctx.zlo + (i + 0.5) * ctx.bin;
    if (!(std::fabs(z - ctx.z_layer) <= opt.phi_window)) continue;
    ++in_window;
    if (total.profile_volume[i] > 0) {
      ctx.phi_bins[i] = 1;
    } else {
      ++empty;
      empty_from = std::min(empty_from, z);
    }
  }
  if (empty > 0)
    notes.push_back("the phi window (" + KeywordArgs::show(ctx.z_layer) + " +- " +
                    KeywordArgs::show(opt.phi_window) + ") reaches " + std::to_string(empty) +
                    " bins from z = " + KeywordArgs::show(empty_from) +
                    " that no grain reached: phi_bulk leaves them out");
  // a window narrower than the profile's bins left phi_bulk null without a word
  // (--phi-window 1e-300: exit 0)
  if (run.shape.nz > 0 && in_window == 0)
    notes.push_back("the phi window (" + KeywordArgs::show(ctx.z_layer) + " +- " +
                    KeywordArgs::show(opt.phi_window) +
                    ") holds no bin centre of the profile (bins " + KeywordArgs::show(ctx.bin) +
                    " wide): no phi_bulk (--phi-window)");

  RunAnalysis out;
  out.time_mean = opt.time_mean;
  out.warnings.insert(out.warnings.end(), notes.begin(), notes.end());
  out.theta = ctx.theta;
  out.z_layer = ctx.z_layer;
  out.h_nominal = d.user_number("h");
  out.epsilon = opt.epsilon;
  out.decay_fraction = opt.decay_fraction;
  out.blocks = static_cast<long>(run.blocks.size());
  out.r = ctx.r;
  out.samples = total.samples;
  if (total.layer_u2_inst.size() == 4) out.samples_with_grains = total.layer_u2_inst[3];
  if (run.shape.nz == 0) out.warnings.push_back("no depth profiles in the file: no phi, gdot, I");
  if (d.grains_below_base_max > 0)
    out.warnings.push_back(
        "up to " + std::to_string(static_cast<long>(d.grains_below_base_max)) +
        " grains were below the base during the run: the base leaked (contacts too soft for its "
        "gaps?), so this is not the chute flow it describes");
  if (d.grains_above_profiles_max > 0)
    out.warnings.push_back(
        "up to " + std::to_string(static_cast<long>(d.grains_above_profiles_max)) +
        " grains were above the profiles' top during the run, in no profile bin: phi, v_x(z) and "
        "the pressure miss them (a flow that throws grains so high is not a dense chute flow)");
  Point est = evaluate(ctx, total);

  // Moving-block bootstrap: resample runs of `group` consecutive file blocks with replacement,
  // as many as make up the file, so that correlations shorter than a run survive resampling.
  std::vector<Point> reps;
  const size_t nblocks = run.blocks.size();
  if (opt.bootstrap > 0 && nblocks >= 2) {
    int group = opt.bootstrap_block;
    if (group <= 0) {
      BlockingChoice choice = choose_group(ctx, run.blocks);
      group = choice.group;
      out.bootstrap_block_resolved = choice.resolved;
      if (!choice.resolved && nblocks < 16)
        out.warnings.push_back("only " + std::to_string(nblocks) +
                               " blocks, too few to test their correlation: error bars assume "
                               "independent blocks and may be too small");
      else if (!choice.resolved)
        out.warnings.push_back(
            "blocking analysis: the standard error still grows at runs of " +
            std::to_string(group) +
            " blocks (the longest that the file holds 8 of): consecutive blocks are correlated "
            "beyond that, error bars are lower bounds; a longer run gives honest ones");
    }
    if (static_cast<size_t>(group) > nblocks / 2) {
      group = static_cast<int>(std::max<size_t>(1, nblocks / 2));
      out.warnings.push_back("bootstrap block longer than half the file: shortened to " +
                             std::to_string(group) + " blocks");
    }
    out.bootstrap_block = group;
    const size_t starts = nblocks - static_cast<size_t>(group) + 1;
    const size_t runs = (nblocks + group - 1) / static_cast<size_t>(group);
    Random rng(opt.seed);
    for (int rep = 0; rep < opt.bootstrap; ++rep) {
      Block b;
      b.resize(run.shape);
      for (size_t k = 0; k < runs; ++k) {
        size_t first = static_cast<size_t>(rng.uniform() * starts);
        for (int j = 0; j < group; ++j) b.add(run.blocks[first + j]);
      }
      reps.push_back(evaluate(ctx, b));
    }
  } else if (opt.bootstrap > 0) {
    out.warnings.push_back("fewer than two blocks: no error bars");
  }
  auto err = [&](auto get) {
    std::vector<double> v;
    for (const Point &p : reps) v.push_back(get(p));
    return reps.empty() ? NAN : stddev(v);
  };

  out.phi_bulk = est.phi_bulk;
  out.phi_bulk_err = err([](const Point &p) { return p.phi_bulk; });
  out.vx = est.vx;
  out.vx_err = err([](const Point &p) { return p.vx; });
  out.gammadot = est.gammadot;
  out.gammadot_err = err([](const Point &p) { return p.gammadot; });
  out.inertial = est.inertial;
  out.inertial_err = err([](const Point &p) { return p.inertial; });
  out.inertial_bulk = est.inertial_bulk;
  out.inertial_bulk_err = err([](const Point &p) { return p.inertial_bulk; });
  for (int a = 0; a < 3; ++a) {
    out.u2[a] = est.u2[a];
    out.u2_err[a] = err([a](const Point &p) { return p.u2[a]; });
    out.u2_inst[a] = est.u2_inst[a];
    out.u2_inst_err[a] = err([a](const Point &p) { return p.u2_inst[a]; });
  }
  if (!std::isfinite(est.u2_inst[0]))
    out.warnings.push_back(
        "no instantaneous velocity fluctuations in the file (written before chutecorr 0.2 or an "
        "empty layer): <(u^inst)^2> is reported from the smallest lag's displacements");
  out.lambda_yy_eps = est.lambda_eps;
  out.lambda_yy_eps_err = err([](const Point &p) { return p.lambda_eps; });
  out.lambda_yy_extrapolated = est.extrapolated;
  if (ctx.yy < 0)
    out.warnings.push_back("no yy component: no lambda_yy");
  else if (est.beyond)
    out.warnings.push_back(
        "the requested strain (--epsilon " + KeywordArgs::show(opt.epsilon) +
        ") lies more than one lag spacing beyond the lags' strains: no lambda_yy there");
  else if (est.extrapolated)
    out.warnings.push_back("lambda_yy at the requested strain is extrapolated beyond the lags");

  if (run.shape.nz > 0) {
    out.profile = profiles(ctx, total);
    // a window narrower than the profile's bins left the shear rate and I null without a word
    // (--gdot-window 1e-300: exit 0)
    int gdot_bins = 0;
    for (size_t i = 0; i < out.profile.z.size(); ++i)
      gdot_bins += std::fabs(out.profile.z[i] - ctx.z_layer) <= opt.gdot_window &&
                   std::isfinite(out.profile.vx[i]);
    if (gdot_bins < 2)
      out.warnings.push_back("the shear-rate window (" + KeywordArgs::show(ctx.z_layer) + " +- " +
                             KeywordArgs::show(opt.gdot_window) + ") holds " +
                             std::to_string(gdot_bins) +
                             " profile bins with grains, its fit needs 2: no gdot or I "
                             "(--gdot-window)");
    const Overburden weight(out.profile, ctx.bin, ctx.zlo);
    for (size_t i = 0; i < out.profile.z.size(); ++i) {
      double gd = shear_rate(ctx, out.profile, out.profile.z[i]);
      double p = ctx.g * std::cos(ctx.theta * M_PI / 180) * weight.at(out.profile.z[i]);
      out.profile.inertial.push_back(p > 0 ? gd * opt.diameter / std::sqrt(p) : NAN);
    }
    double column = weight.at(-1e300);
    out.h_effective = std::isfinite(out.phi_bulk) && out.phi_bulk > 0 ? column / out.phi_bulk : NAN;
  }

  bool hist_misses_beyond_3 = false, hist_misses_kurtosis = false;
  for (int l = 0; l < run.shape.nlags; ++l) {
    LagResult lr;
    lr.lag_steps = ctx.lags_steps[l];
    lr.lag_tau = ctx.lags_tau[l];
    lr.strain = est.gammadot * lr.lag_tau;
    lr.samples = total.layer_samples[l];
    lr.n_layer = lr.samples > 0 ? total.layer_count[l] / lr.samples : 0;
    for (int a = 0; a < 3; ++a) {
      lr.vbar[a] = lr.samples > 0 ? total.vbar(l, a) / lr.samples : NAN;
      lr.u2[a] = lr.samples > 0 ? total.u2(l, a) / lr.samples : NAN;
      lr.sigma2[a] = lr.u2[a] / std::pow(est.gammadot * opt.diameter, 2);
    }
    for (int c = 0; c < run.shape.ncomp; ++c) {
      ComponentCurve cc;
      cc.name = ctx.names[c];
      for (int k = 0; k < run.shape.nr; ++k) cc.c.push_back(curve_point(ctx, total, l, c, k));
      ExponentialFit f = fit_curve(ctx.r, cc.c, opt);
      cc.lambda = est.lambda[l][c];
      cc.length_L = est.length[l][c];
      cc.c0_fit = f.c0_fit;
      cc.residual = f.residual;
      cc.points = f.points;
      cc.lambda_err = err([l, c](const Point &p) { return p.lambda[l][c]; });
      cc.length_L_err = err([l, c](const Point &p) { return p.length[l][c]; });
      lr.comps.push_back(cc);
    }
    if (run.shape.nhist > 0) {
      double range = d.hist_range;
      double width = 2 * range / run.shape.nhist;
      for (int i = 0; i < run.shape.nhist; ++i)
        lr.hist_centres.push_back(-range + (i + 0.5) * width);
      for (int a = 0; a < 3; ++a) {
        double n = 0;
        std::vector<double> counts(run.shape.nhist);
        for (int i = 0; i < run.shape.nhist; ++i) n += counts[i] = total.hist_count(l, a, i);
        for (int i = 0; i < run.shape.nhist; ++i)
          lr.hist[a].push_back(n > 0 ? counts[i] / (n * width) : 0);
        lr.pdf[a] = pdf_shape(lr.hist_centres, counts, width);
        if (lr.pdf[a].count > 0 && !lr.pdf[a].resolves_beyond_3) hist_misses_beyond_3 = true;
        if (lr.pdf[a].count > 0 && !lr.pdf[a].resolves_kurtosis) hist_misses_kurtosis = true;
      }
    }
    if (run.shape.map_nx > 0) {
      const int nx = run.shape.map_nx, ny = run.shape.map_ny;
      for (int i = 0; i < nx; ++i) lr.map_x.push_back((i - (nx - 1) / 2) * d.map_dx);
      for (int j = 0; j < ny; ++j) lr.map_y.push_back((j - (ny - 1) / 2) * d.map_dy);
      for (const std::string &name : ctx.names) {
        const int b = name[1] - 'x';
        if (!lr.map[b].empty()) continue;
        const double den0 = total.map_denominator(l, (nx - 1) / 2, (ny - 1) / 2);
        const double c0 =
            den0 > 0 ? total.map_numerator(l, b, (nx - 1) / 2, (ny - 1) / 2) / den0 : NAN;
        for (int i = 0; i < nx; ++i)
          for (int j = 0; j < ny; ++j) {
            const double den = total.map_denominator(l, i, j);
            lr.map[b].push_back(den > 0 ? total.map_numerator(l, b, i, j) / den / c0 : NAN);
          }
      }
    }
    out.lags.push_back(lr);
  }
  if (hist_misses_beyond_3 || hist_misses_kurtosis) {
    const std::string hist = "the velocity histogram (" + std::to_string(run.shape.nhist) +
                             " bins over +-" + KeywordArgs::show(d.hist_range) + " sigma)";
    if (hist_misses_beyond_3)
      out.warnings.push_back(hist +
                             " has no bin edge at +-3 sigma inside it: no fraction beyond "
                             "3 sigma (null)");
    if (hist_misses_kurtosis)
      out.warnings.push_back(hist +
                             " has bins wider than sigma or ends before 4 sigma: no "
                             "kurtosis (null)");
  }
  return out;
}

}  // namespace chutecorr
