#include "compute_chute_corr.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "comm.h"
#include "compute_chute_layer.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "modify.h"
#include "update.h"
#include "utils.h"

using namespace LAMMPS_NS;

ComputeChuteCorr::ComputeChuteCorr(LAMMPS *lmp, int narg, char **arg) : Compute(lmp, narg, arg) {
  if (narg < 4) error->all(FLERR, "Compute chute/corr: expected the ID of a compute chute/layer");
  layer_id_ = arg[3];
  int ilayer = modify->find_compute(layer_id_);
  if (ilayer < 0) error->all(FLERR, "Compute chute/corr: no compute with ID {}", layer_id_);
  layer_ = dynamic_cast<ComputeChuteLayer *>(modify->compute[ilayer]);
  if (!layer_)
    error->all(FLERR, "Compute chute/corr: compute {} is not of style chute/layer", layer_id_);

  spec_.plane = {domain->boxlo[0], domain->boxlo[1], domain->xprd, domain->yprd};
  std::string components = "all";
  double rmax = -1;
  int nr = -1;
  auto need = [&](int iarg, int n, const char *kw) {
    if (iarg + n >= narg)
      error->all(FLERR, "Compute chute/corr: keyword {} needs {} value(s)", kw, n);
  };
  for (int iarg = 4; iarg < narg;) {
    const char *kw = arg[iarg];
    if (strcmp(kw, "components") == 0) {
      need(iarg, 1, kw);
      components = arg[iarg + 1];
      iarg += 2;
    } else if (strcmp(kw, "dr") == 0) {
      need(iarg, 1, kw);
      spec_.dr = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(spec_.dr > 0) || !std::isfinite(spec_.dr))
        error->all(FLERR, "Compute chute/corr: dr must be positive, got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(kw, "nr") == 0) {
      need(iarg, 1, kw);
      nr = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nr < 1) error->all(FLERR, "Compute chute/corr: nr must be at least 1");
      iarg += 2;
    } else if (strcmp(kw, "rmax") == 0) {
      need(iarg, 1, kw);
      rmax = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(rmax >= 0) || !std::isfinite(rmax))
        error->all(FLERR, "Compute chute/corr: rmax must not be negative, got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(kw, "width") == 0) {
      need(iarg, 1, kw);
      spec_.width = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(spec_.width > 0) || !std::isfinite(spec_.width))
        error->all(FLERR, "Compute chute/corr: width must be positive, got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(kw, "tol") == 0) {
      need(iarg, 1, kw);
      spec_.tolerance = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(spec_.tolerance > 0 && spec_.tolerance < 1e-3))
        error->all(FLERR, "Compute chute/corr: tol must be in (0, 1e-3)");
      iarg += 2;
    } else if (strcmp(kw, "fftol") == 0) {
      need(iarg, 1, kw);
      spec_.fft_tolerance = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(spec_.fft_tolerance > 0 && spec_.fft_tolerance < 1e-3))
        error->all(FLERR, "Compute chute/corr: fftol must be in (0, 1e-3)");
      iarg += 2;
    } else if (strcmp(kw, "method") == 0) {
      need(iarg, 1, kw);
      if (strcmp(arg[iarg + 1], "auto") == 0)
        method_ = Method::automatic;
      else if (strcmp(arg[iarg + 1], "direct") == 0)
        method_ = Method::direct;
      else if (strcmp(arg[iarg + 1], "fft") == 0)
        method_ = Method::fft;
      else
        error->all(FLERR, "Compute chute/corr: method must be auto, direct or fft, got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(kw, "mean") == 0) {
      need(iarg, 1, kw);
      if (strcmp(arg[iarg + 1], "instant") == 0)
        mean_ = Mean::instant;
      else if (strcmp(arg[iarg + 1], "none") == 0)
        mean_ = Mean::none;
      else
        error->all(FLERR, "Compute chute/corr: mean must be instant or none, got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "Compute chute/corr: unknown keyword {}", kw);
    }
  }
  try {
    spec_.components = chutecorr::parse_components(components);
  } catch (const std::invalid_argument &e) {
    error->all(FLERR, "Compute chute/corr: components: {}", e.what());
  }
  double half = 0.5 * std::min(domain->xprd, domain->yprd);
  if (rmax >= 0 && nr > 0) error->all(FLERR, "Compute chute/corr: use either nr or rmax, not both");
  if (rmax > half * (1 + 1e-12))
    error->all(FLERR, "Compute chute/corr: rmax {} exceeds half the box ({})", rmax, half);
  if (rmax < 0 && nr < 0) rmax = half;
  if (nr < 0) {
    // bounded as a double before the cast: a tiny dr would overflow the int
    const double points = std::floor(rmax / spec_.dr + 1e-9) + 1;
    if (!(points <= chutecorr::kMaxCorrelationPoints))
      error->all(FLERR,
                 "Compute chute/corr: dr {} gives {:.3g} r points up to rmax {}, more than {:.0f}",
                 spec_.dr, points, rmax, chutecorr::kMaxCorrelationPoints);
    nr = static_cast<int>(points);
  }
  spec_.nr = nr;
  try {
    spec_.validate();
    if (method_ == Method::fft) chutecorr::check_fft_grid(spec_);
  } catch (const std::invalid_argument &e) {
    error->all(FLERR, "Compute chute/corr: {}", e.what());
  }

  auto used = spec_.alphas_used();
  per_lag_ = static_cast<int>(spec_.components.size()) + used[0] + used[1];
  const int nlags = layer_->nlags();
  sums_.resize(nlags);
  for (auto &s : sums_) s.reset(spec_);
  array_flag = 1;
  size_array_rows = spec_.nr;
  size_array_cols = 1 + nlags * per_lag_;
  extarray = 0;
  memory->create(array_storage_, size_array_rows, size_array_cols, "chute/corr:array");
  array = array_storage_;
  for (int k = 0; k < spec_.nr; ++k)
    for (int c = 0; c < size_array_cols; ++c) array[k][c] = c == 0 ? k * spec_.dr : 0.0;
}

ComputeChuteCorr::~ComputeChuteCorr() {
  memory->destroy(array_storage_);
}

void ComputeChuteCorr::init() {
  int ilayer = modify->find_compute(layer_id_);
  if (ilayer < 0) error->all(FLERR, "Compute chute/corr: compute {} no longer exists", layer_id_);
  layer_ = dynamic_cast<ComputeChuteLayer *>(modify->compute[ilayer]);
  if (!layer_)
    error->all(FLERR, "Compute chute/corr: compute {} is not of style chute/layer", layer_id_);
  if (std::fabs(domain->xprd - spec_.plane.lx) > 1e-12 * spec_.plane.lx ||
      std::fabs(domain->yprd - spec_.plane.ly) > 1e-12 * spec_.plane.ly)
    error->all(FLERR,
               "Compute chute/corr: the box changed in x or y since the compute was defined");
}

int ComputeChuteCorr::column_of_denominator(int lag, int a) const {
  auto used = spec_.alphas_used();
  int c = static_cast<int>(spec_.components.size());
  if (a == 1 && used[0]) ++c;
  return 1 + lag * per_lag_ + c;
}

std::string ComputeChuteCorr::method_name() const {
  switch (method_) {
    case Method::direct:
      return "direct";
    case Method::fft:
      return "fft";
    default:
      return "auto";
  }
}

chutecorr::Correlator &ComputeChuteCorr::correlator(int, long n) {
  chutecorr::Kernel k = method_ == Method::direct ? chutecorr::Kernel::direct
                        : method_ == Method::fft  ? chutecorr::Kernel::fft
                                                  : chutecorr::choose_kernel(spec_, n);
  auto &slot = k == chutecorr::Kernel::direct ? direct_ : fft_;
  if (!slot) slot = chutecorr::make_correlator(spec_, k);
  return *slot;
}

// Lags are dealt out from the last rank down: rank 0 also bins the histograms and writes the run
// file (fix chute/h5), so it gets the smaller share when the lags do not divide evenly.
int ComputeChuteCorr::owner(int lag) const { return comm->nprocs - 1 - lag % comm->nprocs; }

void ComputeChuteCorr::ensure_current() {
  if (invoked_array != update->ntimestep) compute_array();
}

void ComputeChuteCorr::compute_array() {
  invoked_array = update->ntimestep;
  layer_->ensure_current();
  const int nlags = layer_->nlags();
  // Lags are shared out over the ranks; every rank holds the whole layer (gathered by the layer
  // compute), and the sums are combined below.
  std::vector<double> local(static_cast<size_t>(nlags) * spec_.nr * per_lag_, 0.0);
  std::vector<double> global(local.size());
  for (int l = 0; l < nlags; ++l) sums_[l].reset(spec_);
  // this rank's valid lags, converted to the requested mean subtraction
  std::vector<int> mine;
  std::vector<std::vector<chutecorr::Vec3>> u(nlags);
  for (int l = 0; l < nlags; ++l) {
    if (!layer_->valid(l) || owner(l) != comm->me) continue;
    mine.push_back(l);
    u[l] = layer_->frame(l).u;
    const auto &mean = layer_->velocities(l).mean;
    bool layer_subtracted = layer_->subtracts_instant_mean();
    double sign = (mean_ == Mean::none && layer_subtracted)       ? 1.0
                  : (mean_ == Mean::instant && !layer_subtracted) ? -1.0
                                                                  : 0.0;
    if (sign != 0.0)
      for (auto &v : u[l])
        for (int a = 0; a < 3; ++a) v[a] += sign * mean[a];
  }
  // lags whose layers hold the same grains share one call (the fft kernel then deposits the
  // positions once); normally that is all of them
  while (!mine.empty()) {
    int first = mine.front();
    std::vector<int> group, rest;
    for (int l : mine) (layer_->tags(l) == layer_->tags(first) ? group : rest).push_back(l);
    std::vector<const std::vector<chutecorr::Vec3> *> us;
    std::vector<chutecorr::CorrelationSums *> sums;
    for (int l : group) {
      us.push_back(&u[l]);
      sums.push_back(&sums_[l]);
    }
    const auto &f = layer_->frame(first);
    correlator(first, static_cast<long>(f.x.size())).accumulate_many(f.x, f.y, us, sums);
    mine.swap(rest);
  }
  for (int l = 0; l < nlags; ++l) {
    if (!layer_->valid(l) || owner(l) != comm->me) continue;
    double *out = &local[static_cast<size_t>(l) * spec_.nr * per_lag_];
    int nc = static_cast<int>(spec_.components.size());
    for (int k = 0; k < spec_.nr; ++k) {
      for (int c = 0; c < nc; ++c) out[k * per_lag_ + c] = sums_[l].numerator[c * spec_.nr + k];
      int col = nc;
      for (int a = 0; a < 2; ++a)
        if (spec_.alphas_used()[a])
          out[k * per_lag_ + col++] = sums_[l].denominator[a * spec_.nr + k];
    }
  }
  MPI_Allreduce(local.data(), global.data(), static_cast<int>(local.size()), MPI_DOUBLE, MPI_SUM,
                world);
  int nc = static_cast<int>(spec_.components.size());
  for (int l = 0; l < nlags; ++l) {
    const double *in = &global[static_cast<size_t>(l) * spec_.nr * per_lag_];
    sums_[l].frames = layer_->valid(l) ? 1 : 0;
    for (int k = 0; k < spec_.nr; ++k) {
      for (int c = 0; c < nc; ++c) {
        array[k][column_of_numerator(l, c)] = in[k * per_lag_ + c];
        sums_[l].numerator[c * spec_.nr + k] = in[k * per_lag_ + c];
      }
      for (int a = 0; a < 2; ++a)
        if (spec_.alphas_used()[a]) {
          double v = in[k * per_lag_ + (column_of_denominator(l, a) - 1 - l * per_lag_)];
          array[k][column_of_denominator(l, a)] = v;
          sums_[l].denominator[a * spec_.nr + k] = v;
        }
    }
  }
}
