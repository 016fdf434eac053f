#include "compute_chute_corr.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "comm.h"
#include "compute_chute_layer.h"
#include "domain.h"
#include "error.h"
#include "keyword_args.h"
#include "memory.h"
#include "modify.h"
#include "update.h"
#include "utils.h"

using namespace LAMMPS_NS;

namespace {
constexpr double kMaxMapValues = 1.0e7;  // the 2-D map: 80 MB per block at the most
}  // namespace

ComputeChuteCorr::ComputeChuteCorr(LAMMPS *lmp, int narg, char **arg) : Compute(lmp, narg, arg) {
  if (narg < 4) error->all(FLERR, "Compute chute/corr: expected the ID of a compute chute/layer");
  layer_id_ = arg[3];
  int ilayer = modify->find_compute(layer_id_);
  if (ilayer < 0) error->all(FLERR, "Compute chute/corr: no compute with ID {}", layer_id_);
  layer_ = dynamic_cast<ComputeChuteLayer *>(modify->compute[ilayer]);
  if (!layer_)
    error->all(FLERR, "Compute chute/corr: compute {} is not of style chute/layer", layer_id_);

  try {
    chutecorr::KeywordArgs a(narg, arg, 4);
    chutecorr::CorrelationRequest request;
    while (a.next()) {
      if (request.parse_keyword(a)) continue;
      if (a.is("method", 1)) {
        method_ = static_cast<Method>(a.choice(1, {"auto", "direct", "fft"}));
      } else if (a.is("mean", 1)) {
        mean_ = std::array<Mean, 3>{Mean::instant, Mean::none,
                                    Mean::time}[a.choice(1, {"instant", "none", "time"})];
      } else {
        a.unknown();
      }
    }
    // dr 0.25 and width 0.4 are in grain diameters
    a.require_unless_lj(update->unit_style, {{"dr"}, {"width"}});
    // mean time: u as for instant, plus the mixed sums that let fitcorr subtract the
    // time-averaged mean instead, exactly (Block::time_mean_correlation)
    request.spec.mixed_sums = mean_ == Mean::time;
    spec_ = request.finish({domain->boxlo[0], domain->boxlo[1], domain->xprd, domain->yprd});
    if (spec_.map_half > 0) {
      // the map comes from the fft kernel's spectrum
      if (method_ == Method::direct)
        chutecorr::KeywordArgs::fail("map needs method fft or auto (the map is the fft kernel's)");
      method_ = Method::fft;
      // bounded before anything is allocated: four arrays of the window per lag in every block
      const double doubles = 4.0 * chutecorr::map_grid(spec_).cells() * layer_->nlags();
      if (doubles > kMaxMapValues)
        chutecorr::KeywordArgs::fail(
            "map " + chutecorr::KeywordArgs::show(spec_.map_half) + " needs " +
            chutecorr::KeywordArgs::show(doubles) + " values per sample for " +
            std::to_string(layer_->nlags()) + " lags, more than " +
            chutecorr::KeywordArgs::show(kMaxMapValues) + ": a smaller map or fewer lags");
    }
    if (method_ == Method::fft) chutecorr::check_fft_grid(spec_);
  } catch (const std::invalid_argument &e) {  // ArgumentError, and the fft grid's bound
    error->all(FLERR, "Compute chute/corr: {}", e.what());
  }

  columns_ = chutecorr::CorrelationColumns(spec_.components);
  const int nlags = layer_->nlags();
  sums_.resize(nlags);
  for (auto &s : sums_) s.reset(spec_);
  array_flag = 1;
  size_array_rows = spec_.nr;
  size_array_cols = columns_.count(nlags);
  extarray = 0;
  memory->create(array_storage_, size_array_rows, size_array_cols, "chute/corr:array");
  array = array_storage_;
  for (int k = 0; k < spec_.nr; ++k)
    for (int c = 0; c < size_array_cols; ++c) array[k][c] = c == 0 ? k * spec_.dr : 0.0;
}

ComputeChuteCorr::~ComputeChuteCorr() {
  memory->destroy(array_storage_);
}

void ComputeChuteCorr::find_layer() {
  int ilayer = modify->find_compute(layer_id_);
  if (ilayer < 0) error->all(FLERR, "Compute chute/corr: compute {} no longer exists", layer_id_);
  layer_ = dynamic_cast<ComputeChuteLayer *>(modify->compute[ilayer]);
  if (!layer_)
    error->all(FLERR, "Compute chute/corr: compute {} is not of style chute/layer", layer_id_);
  // the array's columns and the sums were made for the lag count of the layer this compute was
  // defined on: another count would index them past their end
  if (layer_->nlags() != static_cast<int>(sums_.size()))
    error->all(FLERR,
               "Compute chute/corr: compute {} now has {} lags, not the {} it had when this "
               "compute was defined (its array's columns): define compute chute/corr anew after "
               "its layer",
               layer_id_, layer_->nlags(), sums_.size());
}

void ComputeChuteCorr::init() {
  find_layer();
  // C(r) is taken over the layer as a periodic plane: minimum-image pairs, the fft kernel's
  // periodic grid; with a wall in x or y both would pair grains across it
  if (!domain->xperiodic || !domain->yperiodic)
    error->all(FLERR,
               "Compute chute/corr requires periodic x and y boundaries (C(r) is taken "
               "over the layer as a periodic plane)");
  check_plane();
}

// The plane (its lengths: the minimum image, the fft grid) is the box's when the compute was
// defined; a change_box between runs, or a fix deform during one, would leave C(r) wrapped on
// the old lengths without a word: checked at init and at every invocation.
void ComputeChuteCorr::check_plane() const {
  if (std::fabs(domain->xprd - spec_.plane.lx) > 1e-12 * spec_.plane.lx ||
      std::fabs(domain->yprd - spec_.plane.ly) > 1e-12 * spec_.plane.ly)
    error->all(FLERR,
               "Compute chute/corr: the box changed in x or y since the compute was defined "
               "(change_box, fix deform): C(r) needs the plane it was set up on");
}

std::string ComputeChuteCorr::mean_name() const {
  switch (mean_) {
    case Mean::instant:
      return "instant";
    case Mean::none:
      return "none";
    case Mean::time:
      return "time";
    default:
      return layer_->subtracts_instant_mean() ? "instant" : "none";
  }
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

// This sample's valid lags are dealt out from the last rank down: rank 0 also bins the histograms
// and writes the run file (fix chute/h5), so it gets the smaller share when they do not divide
// evenly. Dealt per sample, not once: a lag is ready only every stride steps (a lag of 6000
// steps sampled every 100 with 50 snapshots every 2nd sample), so a fixed share leaves one rank
// with most of a sample's work (issue #12). Each lag's sums come from one rank, whichever it
// is, so they do not depend on the rank count.
void ComputeChuteCorr::deal_lags() {
  owner_.assign(layer_->nlags(), -1);
  int k = 0;
  for (int l = 0; l < layer_->nlags(); ++l)
    if (layer_->valid(l)) owner_[l] = comm->nprocs - 1 - k++ % comm->nprocs;
}

bool ComputeChuteCorr::owns(int lag) const {
  return owner_[lag] == comm->me;
}

void ComputeChuteCorr::ensure_current() {
  if (invoked_array != update->ntimestep) compute_array();
}

void ComputeChuteCorr::compute_array() {
  invoked_array = update->ntimestep;
  check_plane();
  layer_->ensure_current();
  const int nlags = layer_->nlags();
  // Lags are shared out over the ranks; every rank holds the whole layer (gathered by the layer
  // compute), and the sums are combined below, laid out as the array: row k, column of the sum.
  const int ncols = columns_.count(nlags), nc = static_cast<int>(spec_.components.size());
  std::vector<double> local(static_cast<size_t>(spec_.nr) * ncols, 0.0);
  std::vector<double> global(local.size());
  for (int l = 0; l < nlags; ++l) sums_[l].reset(spec_);
  deal_lags();
  // this rank's valid lags, converted to the requested mean subtraction
  std::vector<int> mine;
  std::vector<std::vector<chutecorr::Vec3>> u(nlags);
  for (int l = 0; l < nlags; ++l) {
    if (!owns(l)) continue;
    mine.push_back(l);
    u[l] = layer_->frame(l).u;
    const auto &mean = layer_->velocities(l).mean;
    bool layer_subtracted = layer_->subtracts_instant_mean();
    const bool instant = mean_ == Mean::instant || mean_ == Mean::time;
    double sign = (mean_ == Mean::none && layer_subtracted) ? 1.0
                  : (instant && !layer_subtracted)          ? -1.0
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
    if (!owns(l)) continue;
    for (int k = 0; k < spec_.nr; ++k) {
      double *row = &local[static_cast<size_t>(k) * ncols];
      for (int c = 0; c < nc; ++c)
        row[columns_.numerator(l, c)] = sums_[l].numerator[c * spec_.nr + k];
      for (int a = 0; a < 2; ++a)
        if (columns_.denominator(l, a) >= 0)
          row[columns_.denominator(l, a)] = sums_[l].denominator[a * spec_.nr + k];
    }
  }
  MPI_Allreduce(local.data(), global.data(), static_cast<int>(local.size()), MPI_DOUBLE, MPI_SUM,
                world);
  if (spec_.map_half > 0) {
    // the maps of every lag, from their owners
    const size_t per = sums_[0].map_numerator.size() + sums_[0].map_denominator.size();
    std::vector<double> mine_map(per * nlags, 0.0), all_map(per * nlags);
    for (int l = 0; l < nlags; ++l)
      if (owns(l)) {
        auto out = mine_map.begin() + l * per;
        out = std::copy(sums_[l].map_numerator.begin(), sums_[l].map_numerator.end(), out);
        std::copy(sums_[l].map_denominator.begin(), sums_[l].map_denominator.end(), out);
      }
    MPI_Allreduce(mine_map.data(), all_map.data(), static_cast<int>(all_map.size()), MPI_DOUBLE,
                  MPI_SUM, world);
    for (int l = 0; l < nlags; ++l) {
      auto in = all_map.begin() + l * per;
      const auto nn = static_cast<std::ptrdiff_t>(sums_[l].map_numerator.size());
      std::copy(in, in + nn, sums_[l].map_numerator.begin());
      std::copy(in + nn, in + static_cast<std::ptrdiff_t>(per), sums_[l].map_denominator.begin());
    }
  }
  if (spec_.mixed_sums) {
    // the mixed sums of every lag, from their owners ([lag][comp][r], as CorrelationSums::mixed)
    const size_t per = static_cast<size_t>(nc) * spec_.nr;
    std::vector<double> mine_mixed(per * nlags, 0.0), all_mixed(per * nlags);
    for (int l = 0; l < nlags; ++l)
      if (owns(l))
        std::copy(sums_[l].mixed.begin(), sums_[l].mixed.end(), mine_mixed.begin() + l * per);
    MPI_Allreduce(mine_mixed.data(), all_mixed.data(), static_cast<int>(all_mixed.size()),
                  MPI_DOUBLE, MPI_SUM, world);
    for (int l = 0; l < nlags; ++l)
      std::copy(all_mixed.begin() + l * per, all_mixed.begin() + (l + 1) * per,
                sums_[l].mixed.begin());
  }
  for (int l = 0; l < nlags; ++l) {
    sums_[l].frames = layer_->valid(l) ? 1 : 0;
    for (int k = 0; k < spec_.nr; ++k) {
      const double *row = &global[static_cast<size_t>(k) * ncols];
      for (int c = 0; c < nc; ++c) {
        array[k][columns_.numerator(l, c)] = row[columns_.numerator(l, c)];
        sums_[l].numerator[c * spec_.nr + k] = row[columns_.numerator(l, c)];
      }
      for (int a = 0; a < 2; ++a)
        if (columns_.denominator(l, a) >= 0) {
          array[k][columns_.denominator(l, a)] = row[columns_.denominator(l, a)];
          sums_[l].denominator[a * spec_.nr + k] = row[columns_.denominator(l, a)];
        }
    }
  }
}
