// Synthetic run files with known answers, written with the core's own writer.
#pragma once
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "analysis.h"
#include "random.h"
#include "run_description.h"
#include "runfile.h"

struct SyntheticRun {
  std::vector<double> lags_tau{0.1, 0.3, 1.0, 3.0};
  double dt = 1e-4;
  std::vector<std::string> comps{"xx", "xy", "xz", "yx", "yy", "yz"};
  double dr = 0.25;
  int nr = 21;
  int blocks = 20;
  double samples_per_block = 50;
  // lambda of component c at lag l: lambda0[c] + slope * ln(lag_tau)
  std::vector<double> lambda0{0.9, 1.0, 1.1, 1.2, 1.3, 1.4};
  double lambda_slope = 0.1;
  double c0 = 0.2;
  double layer_grains = 420;  // N_layer per sample
  double noise = 0;           // relative noise of C per block and r point
  // the layer's <v_x> per block: 7 (1 + x_b), x_b an AR(1) series of coefficient vx_ar1 and
  // stationary standard deviation vx_sigma (correlated blocks, the mean of the process is 7)
  double vx_ar1 = 0, vx_sigma = 0;
  std::uint64_t seed = 1;
  // profiles: phi constant, v_x Bagnold v = A (h^1.5 - (h - z)^1.5)
  double phi = 0.58, bagnold_a = 0.3, h = 20, bin = 0.9, theta = 25, z_layer = 11.5;
  int nz = 25;
  bool surface = false;  // a surface layer of 400 grains (fix chute/h5 writes its zcenter as 0)
  double area = 400;
  double diameter = NAN;  // the run file's diameter attribute (NaN: none, as imported files)
  bool frames = false;    // raw frames: one of two grains at each block's last step
  std::string contact_law = "gran/hertz/history 0123456789abcdef";  // as fix chute/h5 names it
  std::string lammps_version;  // the writer's LAMMPS (empty: none written)

  double lambda(int c, int l) const { return lambda0[c] + lambda_slope * std::log(lags_tau[l]); }
  double vx(double z) const {
    return bagnold_a * (std::pow(h, 1.5) - std::pow(std::max(0.0, h - z), 1.5));
  }
  double gammadot(double z) const { return 1.5 * bagnold_a * std::sqrt(h - z); }

  // the shape of its blocks (what a writer appending to its file must give)
  chutecorr::BlockShape shape() const {
    return {static_cast<int>(lags_tau.size()), static_cast<int>(comps.size()), nr, 0, nz};
  }

  void write(const std::string &path) const {
    using namespace chutecorr;
    const BlockShape shape = this->shape();
    RunDescription d;
    for (size_t c = 0; c < comps.size(); ++c) d.components += (c ? "," : "") + comps[c];
    d.dr = dr;
    d.samples_per_block = samples_per_block;
    d.area = area;
    d.profile_bin = bin;
    d.profile_zlo = 0;
    d.theta = theta;
    d.g = 1;
    d.diameter = diameter;
    d.frames = frames ? 1 : 0;
    d.contact_law = contact_law;
    d.lammps_version = lammps_version;
    d.user["h"] = h;
    d.layer_zcenter = surface ? 0 : z_layer;
    d.layer_is_surface = surface ? 1 : 0;
    d.layer_surface_count = surface ? 400 : 0;
    d.lags_tau = lags_tau;
    for (double t : lags_tau) d.lags_steps.push_back(t / dt);
    RunFileWriter w(path, RunFileWriter::Mode::overwrite, shape, d.to_metadata());
    Random rng(seed);
    auto gauss = [&] {  // Box-Muller from the portable uniform stream
      double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
      return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
    };
    double x = vx_sigma > 0 ? vx_sigma * gauss() : 0;  // no draws otherwise: same C noise
    for (int b = 0; b < blocks; ++b) {
      if (b > 0 && vx_sigma > 0)
        x = vx_ar1 * x + std::sqrt(1 - vx_ar1 * vx_ar1) * vx_sigma * gauss();
      Block blk;
      blk.resize(shape);
      blk.step_first = b * 1000;
      blk.step_last = b * 1000 + 999;
      blk.samples = samples_per_block;
      for (size_t l = 0; l < lags_tau.size(); ++l) {
        blk.corr_frames[l] = samples_per_block;
        blk.layer_samples[l] = samples_per_block;
        blk.layer_count[l] = layer_grains * samples_per_block;
        blk.vbar(l, 0) = 7.0 * (1 + x) * samples_per_block;
        for (int a = 0; a < 3; ++a) blk.u2(l, a) = (0.1 + 0.01 * a) * samples_per_block;
        for (int a = 0; a < 3; ++a) blk.layer_u2_inst[a] = (0.2 + 0.01 * a) * samples_per_block;
        blk.layer_u2_inst[3] = samples_per_block;
        for (size_t c = 0; c < comps.size(); ++c) {
          int alpha = comps[c][0] - 'x';
          for (int k = 0; k < nr; ++k) {
            double den = 30.0 * samples_per_block;
            double cr = c0 * std::exp(-k * dr / lambda(static_cast<int>(c), static_cast<int>(l)));
            if (noise > 0) cr *= 1 + noise * gauss();
            blk.numerator(l, c, k) = cr * den;
            blk.denominator(l, alpha, k) = den;
          }
        }
      }
      for (int i = 0; i < nz; ++i) {
        double zc = (i + 0.5) * bin;
        double inside = zc < h ? 1.0 : 0.0;
        blk.profile_volume[i] = inside * phi * area * bin * samples_per_block;
        blk.profile_count[i] = inside * 100 * samples_per_block;
        blk.profile_vx[i] = blk.profile_count[i] * vx(zc);
      }
      if (frames)
        w.append_frame(
            {blk.step_last, 0, {1, 2}, {0.5, 1.5}, {2, 3}, {double(b), double(b)}, {0, 0}, {0, 0}});
      w.append(blk);
    }
  }
};

// Writes the synthetic run to a temporary file, analyses it, removes the file.
inline chutecorr::RunAnalysis analyse_synthetic(const SyntheticRun &s,
                                                const chutecorr::AnalysisOptions &opt = {}) {
  std::string path = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") +
                     "/chutecorr-" + std::to_string(getpid()) + "-synthetic.h5";
  s.write(path);
  chutecorr::RunAnalysis a = chutecorr::analyse(chutecorr::read_run_file(path), opt);
  std::remove(path.c_str());
  return a;
}
