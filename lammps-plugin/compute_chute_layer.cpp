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
#include "fix_chute_base.h"
#include "fix_chute_history.h"
#include "group.h"
#include "keyword_args.h"
#include "lammps_compat.h"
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
          // fitcorr interpolates lambda_yy to a strain between neighbouring lags (Table I, Sec. III
          // C): a repeated or a smaller lag divided by a zero or chose the wrong pair
          if (!lags_.empty() && lag <= lags_.back())
            a.fail("lags must increase, each given once: " + std::string(a.text(n)) + " after " +
                   std::to_string(lags_.back()));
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
    // the default layer, bulk 0 0.5, is in grain diameters
    a.require_unless_lj(update->unit_style, {{"bulk", "surface"}});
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
  check_box();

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

// Checked when the compute is defined and at every run: a change_box between runs can make the
// box triclinic (the history's minimum image is per axis) or z periodic (a grain leaving through
// the top would come back at the base).
void ComputeChuteLayer::check_box() const {
  if (domain->triclinic)
    error->all(FLERR,
               "Compute chute/layer does not support triclinic boxes (change_box all triclinic?)");
  if (domain->zperiodic)
    error->all(FLERR, "Compute chute/layer requires a non-periodic z boundary");
}

void ComputeChuteLayer::init() {
  check_box();
  int i = modify->find_fix(history_id_);
  if (i < 0) error->all(FLERR, "Compute chute/layer: its history fix {} was deleted", history_id_);
  history_ = dynamic_cast<FixChuteHistory *>(modify->fix[i]);
  if (!history_)
    error->all(FLERR, "Compute chute/layer: fix {} is no longer its history fix", history_id_);
  // a "surface layer" of at least every grain of the group is the whole pile, not its surface
  if (layer_.kind == chutecorr::LayerSpec::Kind::surface) {
    const bigint grains = group->count(igroup);
    if (layer_.surface_count >= static_cast<double>(grains))
      error->all(FLERR,
                 "Compute chute/layer: surface {} asks for at least all {} grains of group "
                 "{}: that layer is the whole pile, not its surface",
                 layer_.surface_count, grains, group->names[igroup]);
  }
  check_no_base_grains();
}

// A group that holds fix chute/base's frozen base grains (`compute L all chute/layer`) and a bulk
// layer that reaches them: their zero velocities were taken into the layer's (`bulk 0 0.5` with
// group all: 17 grains, all of the base, v_x = 0, exit 0). The base does not move, so one look
// at each run's start finds them.
void ComputeChuteLayer::check_no_base_grains() const {
  if (layer_.kind != chutecorr::LayerSpec::Kind::bulk) return;
  const int ib = chutecorr::compat::first_fix_by_style(modify, "^chute/base");
  const auto *base = ib >= 0 ? dynamic_cast<FixChuteBase *>(modify->fix[ib]) : nullptr;
  if (!base) return;
  bigint mine = 0, all = 0;
  for (int i = 0; i < atom->nlocal; ++i)
    if ((atom->mask[i] & groupbit) && (atom->mask[i] & base->base_groupbit()) &&
        std::fabs(atom->x[i][2] - zbase_ - layer_.zcenter) <= layer_.half)
      ++mine;
  MPI_Allreduce(&mine, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all)
    error->all(FLERR,
               "Compute chute/layer: its layer (bulk {} {}) holds {} frozen base grains of group "
               "{}: their zero velocities would be measured with the flow's; use the flowing "
               "grains' group (e.g. group flow type 1)",
               layer_.zcenter, layer_.half, all, group->names[igroup]);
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

// The layer at `now`, for every valid lag at once: one gather of the layer's grains (tag, x, y,
// r(now), then r(then) of each valid lag, NaN where the grain has none, and v(now) when the
// instantaneous moments are wanted), ordered by atom ID; each lag's frame is then its rows with
// a snapshot, in that order. (One collective, and for a surface layer one threshold, per sample:
// a gather per lag cost five collectives and five sorts, issue #12.)
void ComputeChuteLayer::gather_layers(bigint now, bool with_velocities) {
  std::vector<int> lags;
  for (int l = 0; l < nlags(); ++l)
    if (valid_[l]) lags.push_back(l);
  const int nv = static_cast<int>(lags.size());
  const int per = 6 + 3 * nv + (with_velocities ? 3 : 0);
  const int *mask = atom->mask;
  const bool surface = layer_.kind == chutecorr::LayerSpec::Kind::surface;
  const double threshold =
      surface ? surface_threshold(static_cast<int>(layer_.surface_count)) : 0.0;
  std::vector<double> mine;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double *now_r = history_->unwrapped(i);
    const double z = atom->x[i][2] - zbase_;
    const bool in = surface ? now_r[2] >= threshold : std::fabs(z - layer_.zcenter) <= layer_.half;
    if (!in) continue;
    mine.insert(mine.end(), {static_cast<double>(atom->tag[i]), atom->x[i][0], atom->x[i][1],
                             now_r[0], now_r[1], now_r[2]});
    for (int l : lags) {
      const double *then_r = history_->snapshot_before(i, l, now);  // null: not in the run then
      if (then_r)
        mine.insert(mine.end(), {then_r[0], then_r[1], then_r[2]});
      else
        mine.insert(mine.end(), {NAN, NAN, NAN});
    }
    if (with_velocities) mine.insert(mine.end(), {atom->v[i][0], atom->v[i][1], atom->v[i][2]});
  }
  std::vector<double> all;
  const std::vector<const double *> rows = gather_by_tag(mine, per, all);
  for (int j = 0; j < nv; ++j) {
    const int l = lags[j];
    std::vector<chutecorr::Vec3> now_r, then_r;
    chutecorr::LayerFrame &f = frames_[l];
    for (const double *p : rows) {
      const double *then = p + 6 + 3 * j;
      if (std::isnan(then[0])) continue;
      tags_[l].push_back(static_cast<tagint>(p[0]));
      f.x.push_back(p[1]);
      f.y.push_back(p[2]);
      now_r.push_back({p[3], p[4], p[5]});
      then_r.push_back({then[0], then[1], then[2]});
    }
    const double dt = static_cast<double>(lags_[l]) * update->dt;
    velocities_[l] = chutecorr::displacement_velocities(now_r, then_r, dt, subtract_mean_);
    f.u = velocities_[l].u;
  }
  if (with_velocities) {
    std::vector<chutecorr::Vec3> v(rows.size());
    for (size_t k = 0; k < rows.size(); ++k) {
      const double *p = rows[k] + 6 + 3 * nv;
      v[k] = {p[0], p[1], p[2]};
    }
    set_instantaneous(std::move(v));
  }
}

const chutecorr::LayerVelocities &ComputeChuteLayer::instantaneous() {
  if (instantaneous_step_ != update->ntimestep) {
    if (!instantaneous_wanted_) {
      // from now on the layer's gather brings the velocities too
      instantaneous_wanted_ = true;
      invoked_array = -1;
    }
    ensure_current();
  }
  return instantaneous_;
}

void ComputeChuteLayer::set_instantaneous(std::vector<chutecorr::Vec3> v) {
  instantaneous_ = chutecorr::layer_fluctuations(std::move(v), subtract_mean_);
  instantaneous_.u.clear();  // only the moments are kept
  instantaneous_step_ = update->ntimestep;
}

void ComputeChuteLayer::compute_array() {
  invoked_array = update->ntimestep;
  const bigint now = update->ntimestep;
  if (now % every_)
    error->all(FLERR, "Compute chute/layer {} invoked at step {}, not a multiple of every {}", id,
               now, every_);
  bool any = false;
  for (int l = 0; l < nlags(); ++l) {
    valid_[l] = history_->lag_ready(l, now);
    any = any || valid_[l];
    frames_[l] = chutecorr::LayerFrame{};
    tags_[l].clear();
    velocities_[l] = chutecorr::LayerVelocities{};
  }
  if (any || instantaneous_wanted_) gather_layers(now, instantaneous_wanted_);
  for (int l = 0; l < nlags(); ++l) {
    double *row = array[l];
    std::fill(row, row + kColumns, 0.0);
    if (!valid_[l]) continue;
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
