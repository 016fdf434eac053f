// From a run file to the paper's numbers: normalised C_ab(r) and correlation lengths per lag,
// strain eps = gdot dt, lambda_yy at a fixed strain, phi_bulk, <v_x>, gdot, I, <u^2>, with
// block-bootstrap error bars. Definitions in docs/fitcorr.md.
#pragma once
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "pdf_shape.h"
#include "runfile.h"

namespace chutecorr {

struct AnalysisOptions {
  int fit_points = 4;  // points of the log-linear fit, from the smallest r in the window
  // r spacing of the fit's points: a multiple of the file's dr (0: the file's dr). 0.5 d matches
  // the paper's lambda_yy (docs/validation.md); the recorded grid may be finer.
  double fit_spacing = 0.5;
  double fit_rmin = 0, fit_rmax = 1e300;
  double decay_fraction = 0.07;  // Pouliquen's L: C(L) = 0.07 C(0)
  double epsilon = 0.1;          // strain at which lambda_yy is reported
  double gdot_window = 2.5;      // half-width (d) of the local quadratic fit of v_x(z)
  double phi_window = 2.5;       // half-width (d) of the bins averaged into phi_bulk
  int bootstrap = 200;           // block-bootstrap resamples (0: no error bars)
  // file blocks per resampled block (moving-block bootstrap); 0: chosen by a blocking analysis
  // of the per-block <v_x>, gdot, phi_bulk, lambda_yy(eps) and <(u_y^inst)^2> (blocking.h)
  int bootstrap_block = 0;
  std::uint64_t seed = 1;
  double diameter = 1.0;
  long first_blocks =
      0;  // analyse only the first N blocks of the file (0: all); fitcorr applies it
  // u relative to the time-averaged layer mean instead of the instantaneous one (the paper's
  // Fig. surfgl): needs a run file written with compute chute/corr mean time
  bool time_mean = false;
};

struct ComponentCurve {
  std::string name;
  std::vector<double> c;              // C(r) (not normalised)
  double lambda = 0, lambda_err = 0;  // NaN if the fit failed
  double length_L = 0, length_L_err = 0;
  double c0_fit = 0, residual = 0;
  int points = 0;
};

struct LagResult {
  double lag_steps = 0, lag_tau = 0, strain = 0;
  double samples = 0, n_layer = 0;
  double vbar[3] = {0, 0, 0};
  double u2[3] = {0, 0, 0}, u2_err[3] = {0, 0, 0};
  double sigma2[3] = {0, 0, 0};  // <u^2> / (gdot d)^2
  std::vector<ComponentCurve> comps;
  std::vector<double> hist_centres;
  std::vector<double> hist[3];  // probability density of u / sqrt(<u^2>)
  PdfShape pdf[3];              // its kurtosis and tail (Appendix A), NaN without histograms
  // The 2-D map (files written with compute chute/corr map): C_b(dx, dy) / C_b(0, 0) for the
  // velocity components b that the file's components use (empty otherwise), map[b][i * ny + j]
  // at (map_x[i], map_y[j]).
  std::vector<double> map_x, map_y;
  std::vector<double> map[3];
};

struct ProfileResult {
  std::vector<double> z, phi, vx, temperature, inertial;
};

struct RunAnalysis {
  bool time_mean = false;  // C(r) with the time-averaged layer mean subtracted (--mean time)
  double theta = 0, z_layer = 0, h_nominal = 0, h_effective = 0;
  double phi_bulk = 0, phi_bulk_err = 0;
  double vx = 0, vx_err = 0;  // <v_x> of the layer (smallest lag)
  double gammadot = 0, gammadot_err = 0;
  double inertial = 0, inertial_err = 0;            // P / rho_g in the denominator
  double inertial_bulk = 0, inertial_bulk_err = 0;  // P / (phi_bulk rho_g): the paper's Table I
  double u2[3] = {0, 0, 0}, u2_err[3] = {0, 0, 0};  // smallest lag
  // <(u^inst)^2> of Table I: grain velocities minus the layer's instantaneous mean (NaN if the
  // file does not hold them)
  double u2_inst[3] = {NAN, NAN, NAN}, u2_inst_err[3] = {NAN, NAN, NAN};
  double lambda_yy_eps = 0, lambda_yy_eps_err = 0;
  bool lambda_yy_extrapolated = false;
  double epsilon = 0.1;
  double decay_fraction = 0.07;  // C(L) / C(0) of the decay length L (Pouliquen's 0.07)
  long blocks = 0;
  int bootstrap_block = 0;               // file blocks per resampled block
  bool bootstrap_block_resolved = true;  // false: the blocking analysis found no plateau
  double samples = 0;
  // samples whose layer held a grain (its instantaneous statistics need no lag; 0 if the file
  // does not hold them): a layer that held grains but reached no lag ran shorter than every lag
  double samples_with_grains = 0;
  std::vector<double> r;
  std::vector<LagResult> lags;
  ProfileResult profile;
  std::vector<std::string> warnings;
};

// Mean height of the top n grains from a time-averaged profile: grains per sample in bins
// [zlo + i bin, zlo + (i+1) bin), taken from the top bin down, a partial bin counted at its centre.
// This is where a surface layer (the top N grains of compute chute/layer) lives on average, the
// height at which its shear rate and strain are read. NaN if the profile holds fewer than n grains.
double top_layer_height(const std::vector<double> &grains_per_bin, double zlo, double bin,
                        double n);

// Every how many recorded r points the fit takes one (fit_spacing / dr); throws RunFileError if
// the spacing is not a multiple of dr.
int fit_stride(const AnalysisOptions &opt, double dr);

// The memory the bootstrap keeps for `resamples` resamples of a file of this shape (each keeps its
// lambda and decay length per lag and component): --bootstrap is bounded by it before anything is
// allocated (1e6 resamples of a file of 64 lags and 6 components would keep 11 GB).
double bootstrap_bytes(const BlockShape &shape, double resamples);
constexpr double kMaxBootstrapBytes = 2.0 * 1024 * 1024 * 1024;

// Throws RunFileError if the file lacks what the analysis needs (no blocks, no profiles, ...).
RunAnalysis analyse(const RunFile &run, const AnalysisOptions &opt);

}  // namespace chutecorr
