#include "compute_chute_layer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <unordered_map>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_chute_history.h"
#include "group.h"
#include "keyword_args.h"
#include "memory.h"
#include "modify.h"
#include "mpi_gather.h"
#include "update.h"
#include "utils.h"

using namespace LAMMPS_NS;

namespace {
constexpr int kColumns = 8;
// Bounds on the size-like arguments, checked before anything is allocated: the history fix keeps
// 3 + 3 sum_l (K_l + 1) doubles per grain (K_l <= snapshots).
constexpr int kMaxLags = FixChuteHistory::kMaxLags;
constexpr int kMaxSnapshots = FixChuteHistory::kMaxSnapshots;
constexpr bigint kMaxSteps = 1000000000000LL;  // lags: 10^12 steps
}  // namespace

ComputeChuteLayer::ComputeChuteLayer(LAMMPS *lmp, int narg, char **arg) : Compute(lmp, narg, arg) {
  try {
    chutecorr::KeywordArgs a(narg, arg, 3);
    while (a.next()) {
      if (layer_.parse_keyword(a)) continue;
      if (a.is("every", 1)) {
        const long long every = a.integer(1);
        if (every <= 0) a.fail("every must be positive");
        // every_ is an int (LAMMPS's compute frequency): the smaller bound is INT_MAX
        if (every > std::numeric_limits<int>::max())
          a.fail("every " + std::string(a.text(1)) + " is out of range (at most " +
                 std::to_string(std::numeric_limits<int>::max()) + " steps)");
        every_ = static_cast<int>(every);
      } else if (a.is("lags", 1)) {
        // the lags are the values that follow, up to the next keyword
        int n = 0;
        while (a.has(n + 1) && std::isdigit(static_cast<unsigned char>(a.text(n + 1)[0]))) {
          const long long lag = a.integer(++n);
          if (lag <= 0 || lag > kMaxSteps)
            a.fail("lags: each lag must be in 1.." + std::to_string(kMaxSteps) + " steps, got " +
                   a.text(n));
          if (static_cast<int>(lags_.size()) == kMaxLags)
            a.fail("lags: at most " + std::to_string(kMaxLags) + " lags");
          lags_.push_back(lag);
        }
        if (n == 0) a.fail("keyword lags needs at least one lag");
        a.take(n);
      } else if (a.is("zbase", 1)) {
        zbase_ = a.number(1);
      } else if (a.is("snapshots", 1)) {
        const long long n = a.integer(1);
        if (n < 1 || n > kMaxSnapshots)
          a.fail("snapshots must be in 1.." + std::to_string(kMaxSnapshots) + ", got " + a.text(1));
        snapshots_ = static_cast<int>(n);
      } else if (a.is("mean", 1)) {
        subtract_mean_ = a.choice(1, {"instant", "none"}) == 0;
      } else if (a.is("peratom", 1)) {
        peratom_ = a.yes_no(1);
      } else {
        a.unknown();
      }
    }
  } catch (const chutecorr::ArgumentError &e) {
    error->all(FLERR, "Compute chute/layer: {}", e.what());
  }
  if (lags_.empty()) error->all(FLERR, "Compute chute/layer: keyword lags is required");
  for (bigint lag : lags_)
    if (lag <= 0 || lag % every_)
      error->all(FLERR, "Compute chute/layer: lag {} must be a positive multiple of every ({})",
                 lag, every_);
  {
    // the history fix's memory per grain, before it exists
    const double doubles = FixChuteHistory::values_per_grain(lags_, every_, snapshots_);
    if (doubles > FixChuteHistory::kMaxValuesPerGrain)
      error->all(FLERR,
                 "Compute chute/layer: {} lags with snapshots {} need {:.0f} values per grain "
                 "({:.1f} MB for 1000 grains), more than {:.0f}: fewer lags or snapshots",
                 nlags(), snapshots_, doubles, doubles * 8e-3, FixChuteHistory::kMaxValuesPerGrain);
  }
  if (domain->triclinic) error->all(FLERR, "Compute chute/layer does not support triclinic boxes");
  if (domain->zperiodic)
    error->all(FLERR, "Compute chute/layer requires a non-periodic z boundary");

  array_flag = 1;
  size_array_rows = nlags();
  size_array_cols = kColumns;
  extarray = 0;
  if (peratom_) {
    peratom_flag = 1;
    size_peratom_cols = 3;
  }
  valid_.assign(nlags(), false);
  frames_.resize(nlags());
  tags_.resize(nlags());
  velocities_.resize(nlags());
  memory->create(array_storage_, nlags(), kColumns, "chute/layer:array");
  array = array_storage_;
  for (int l = 0; l < nlags(); ++l)
    for (int c = 0; c < kColumns; ++c) array[l][c] = 0.0;

  // The history fix is made here (like compute msd's store) with an ID derived from ours, so a
  // restart file brings its arrays back.
  history_id_ = std::string(id) + "_CHUTE_HISTORY";
  std::string cmd =
      fmt::format("{} {} chute/history {}", history_id_, group->names[igroup], every_);
  for (bigint lag : lags_) cmd += " " + std::to_string(lag);
  cmd += " snapshots " + std::to_string(snapshots_);
  history_ = dynamic_cast<FixChuteHistory *>(modify->add_fix(cmd));
}

ComputeChuteLayer::~ComputeChuteLayer() {
  if (modify->nfix && modify->find_fix(history_id_) >= 0) modify->delete_fix(history_id_);
  memory->destroy(array_storage_);
  memory->destroy(peratom_u_);
}

void ComputeChuteLayer::init() {
  int i = modify->find_fix(history_id_);
  if (i < 0) error->all(FLERR, "Compute chute/layer: its history fix {} was deleted", history_id_);
  history_ = dynamic_cast<FixChuteHistory *>(modify->fix[i]);
  if (!history_)
    error->all(FLERR, "Compute chute/layer: fix {} is no longer its history fix", history_id_);
}

void ComputeChuteLayer::ensure_current() {
  if (invoked_array != update->ntimestep) compute_array();
}

double ComputeChuteLayer::surface_threshold(int count) {
  // z of the count-th highest grain of the group, over all ranks
  std::vector<double> mine;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & groupbit) mine.push_back(history_->unwrapped(i)[2]);
  std::vector<double> all = chutecorr::allgather(mine, world);
  if (all.empty()) return INFINITY;
  int k = std::min<int>(count, static_cast<int>(all.size())) - 1;
  std::nth_element(all.begin(), all.begin() + k, all.end(), std::greater<double>());
  return all[k];
}

// Rows of `per` numbers from every rank, the first being the atom ID, ordered by atom ID: every
// rank, and every decomposition, then sums in the same order.
std::vector<const double *> ComputeChuteLayer::gather_by_tag(const std::vector<double> &mine,
                                                             int per,
                                                             std::vector<double> &storage) {
  storage = chutecorr::allgather(mine, world);
  std::vector<const double *> rows(storage.size() / per);
  for (size_t k = 0; k < rows.size(); ++k) rows[k] = &storage[k * per];
  std::sort(rows.begin(), rows.end(), [](const double *a, const double *b) { return a[0] < b[0]; });
  return rows;
}

void ComputeChuteLayer::gather_layer(int l, bigint now) {
  // Local grains of the layer at `now` with a snapshot lag(l) earlier: tag, x, y, r(now), r(then)
  const int *mask = atom->mask;
  const bool surface = layer_.kind == chutecorr::LayerSpec::Kind::surface;
  double threshold = surface ? surface_threshold(static_cast<int>(layer_.surface_count)) : 0.0;
  std::vector<double> mine;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double *now_r = history_->unwrapped(i);
    double z = atom->x[i][2] - zbase_;
    bool in = surface ? now_r[2] >= threshold : std::fabs(z - layer_.zcenter) <= layer_.half;
    if (!in) continue;
    const double *then_r = history_->snapshot_before(i, l, now);
    if (!then_r) continue;  // not in the run lag(l) ago
    mine.insert(mine.end(), {static_cast<double>(atom->tag[i]), atom->x[i][0], atom->x[i][1],
                             now_r[0], now_r[1], now_r[2], then_r[0], then_r[1], then_r[2]});
  }
  std::vector<double> all;
  std::vector<const double *> rows = gather_by_tag(mine, 9, all);
  const int count = static_cast<int>(rows.size());
  std::vector<chutecorr::Vec3> now_r(count), then_r(count);
  chutecorr::LayerFrame &f = frames_[l];
  f.x.resize(count);
  f.y.resize(count);
  tags_[l].resize(count);
  for (int k = 0; k < count; ++k) {
    const double *p = rows[k];
    tags_[l][k] = static_cast<tagint>(p[0]);
    f.x[k] = p[1];
    f.y[k] = p[2];
    now_r[k] = {p[3], p[4], p[5]};
    then_r[k] = {p[6], p[7], p[8]};
  }
  double dt = static_cast<double>(lags_[l]) * update->dt;
  velocities_[l] = chutecorr::displacement_velocities(now_r, then_r, dt, subtract_mean_);
  f.u = velocities_[l].u;
}

const chutecorr::LayerVelocities &ComputeChuteLayer::instantaneous() {
  if (instantaneous_step_ != update->ntimestep) {
    gather_instantaneous();
    instantaneous_step_ = update->ntimestep;
  }
  return instantaneous_;
}

void ComputeChuteLayer::gather_instantaneous() {
  // The grains in the layer now and their velocities, ordered by atom ID (as gather_layer)
  const bool surface = layer_.kind == chutecorr::LayerSpec::Kind::surface;
  double threshold = surface ? surface_threshold(static_cast<int>(layer_.surface_count)) : 0.0;
  std::vector<double> mine;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    bool in = surface ? history_->unwrapped(i)[2] >= threshold
                      : std::fabs(atom->x[i][2] - zbase_ - layer_.zcenter) <= layer_.half;
    if (in)
      mine.insert(mine.end(),
                  {static_cast<double>(atom->tag[i]), atom->v[i][0], atom->v[i][1], atom->v[i][2]});
  }
  std::vector<double> all;
  std::vector<const double *> rows = gather_by_tag(mine, 4, all);
  std::vector<chutecorr::Vec3> v(rows.size());
  for (size_t k = 0; k < rows.size(); ++k) v[k] = {rows[k][1], rows[k][2], rows[k][3]};
  instantaneous_ = chutecorr::layer_fluctuations(std::move(v), subtract_mean_);
  instantaneous_.u.clear();  // only the moments are kept
}

void ComputeChuteLayer::compute_array() {
  invoked_array = update->ntimestep;
  const bigint now = update->ntimestep;
  if (now % every_)
    error->all(FLERR, "Compute chute/layer {} invoked at step {}, not a multiple of every {}", id,
               now, every_);
  for (int l = 0; l < nlags(); ++l) {
    valid_[l] = history_->lag_ready(l, now);
    double *row = array[l];
    std::fill(row, row + kColumns, 0.0);
    frames_[l] = chutecorr::LayerFrame{};
    tags_[l].clear();
    velocities_[l] = chutecorr::LayerVelocities{};
    if (!valid_[l]) continue;
    gather_layer(l, now);
    const auto &v = velocities_[l];
    row[0] = static_cast<double>(v.count);
    for (int a = 0; a < 3; ++a) {
      row[1 + a] = v.mean[a];
      row[4 + a] = v.mean_square[a];
    }
    row[7] = 1.0;
  }
}

void ComputeChuteLayer::compute_peratom() {
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax_) {
    memory->destroy(peratom_u_);
    nmax_ = atom->nmax;
    memory->create(peratom_u_, nmax_, 3, "chute/layer:u");
    array_atom = peratom_u_;
  }
  for (int i = 0; i < atom->nlocal; ++i)
    peratom_u_[i][0] = peratom_u_[i][1] = peratom_u_[i][2] = 0.0;
  ensure_current();
  if (!valid_[0]) return;
  // u of the first lag for the local grains of the layer, matched by atom ID
  std::unordered_map<tagint, int> where;
  for (size_t k = 0; k < tags_[0].size(); ++k) where[tags_[0][k]] = static_cast<int>(k);
  for (int i = 0; i < atom->nlocal; ++i) {
    auto it = where.find(atom->tag[i]);
    if (it == where.end()) continue;
    for (int a = 0; a < 3; ++a) peratom_u_[i][a] = frames_[0].u[it->second][a];
  }
}

double ComputeChuteLayer::memory_usage() {
  double bytes = 0;
  for (const auto &f : frames_) bytes += f.x.size() * 5 * sizeof(double);
  return bytes + (peratom_ ? nmax_ * 3 * sizeof(double) : 0);
}
