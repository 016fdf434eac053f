#include "fix_chute_history.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "core/restart_record.h"
#include "domain.h"
#include "error.h"
#include "update.h"
#include "utils.h"

using namespace LAMMPS_NS;
using namespace FixConst;

FixChuteHistory::FixChuteHistory(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg) {
  // ID group chute/history every L1 .. Ln snapshots K  (written by compute chute/layer)
  if (narg < 7) error->all(FLERR, "Illegal fix chute/history command");
  every_ = utils::inumeric(FLERR, arg[3], false, lmp);
  int iarg = 4;
  while (iarg < narg && strcmp(arg[iarg], "snapshots") != 0)
    lags_.push_back(utils::bnumeric(FLERR, arg[iarg++], false, lmp));
  if (iarg + 1 >= narg) error->all(FLERR, "Illegal fix chute/history command");
  int kmax = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
  // normally written by compute chute/layer, which bounds these; a hand-written line is checked
  if (every_ <= 0 || lags_.empty() || static_cast<int>(lags_.size()) > kMaxLags || kmax < 1 ||
      kmax > kMaxSnapshots)
    error->all(FLERR,
               "Illegal fix chute/history command: every > 0, 1..{} lags, snapshots in 1..{}",
               kMaxLags, kMaxSnapshots);
  for (bigint lag : lags_)
    if (lag <= 0 || lag % every_)
      error->all(FLERR, "Fix chute/history: lag {} must be a positive multiple of every ({})", lag,
                 every_);
  const double doubles = values_per_grain(lags_, every_, kmax);
  if (doubles > kMaxValuesPerGrain)
    error->all(FLERR, "Fix chute/history: {:.0f} values per grain, more than {:.0f}", doubles,
               kMaxValuesPerGrain);
  // K_l: the largest divisor of lag/every not above kmax, so snapshots fall on sampled steps
  int total = 0;
  for (bigint lag : lags_) {
    bigint m = lag / every_;
    int k = static_cast<int>(std::min<bigint>(m, kmax));
    while (m % k) --k;
    slots_.push_back(k + 1);  // one more than K: the slot of t - lag is read before t is written
    stride_.push_back(lag / k);
    offset_.push_back(total);
    total += k + 1;
    stamp_.emplace_back(k + 1, -1);
  }
  ncols_ = 3 + 3 * total;
  arrays_.resize(1 + total);
  // pack_exchange sends ncols_ values per migrating grain: LAMMPS sizes the exchange buffer's
  // slack from this (as src/fix_store_atom.cpp does); without it a long history overruns it.
  maxexchange = ncols_;

  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  nevery = every_;
  FixChuteHistory::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; ++i) FixChuteHistory::set_arrays(i);  // no dispatch yet
  positions_step_ = update->ntimestep;
}

double FixChuteHistory::values_per_grain(const std::vector<bigint> &lags, bigint every,
                                         int snapshots) {
  double doubles = 3;
  for (bigint lag : lags) doubles += 3.0 * (std::min<bigint>(lag / every, snapshots) + 1);
  return doubles;
}

FixChuteHistory::~FixChuteHistory() {
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
}

int FixChuteHistory::setmask() {
  return END_OF_STEP;
}

void FixChuteHistory::set_arrays(int i) {
  row_[i] = take_row();  // a new atom (the row its index held, if any, is no one's now)
  start_row(i);
}

// Atom i's unwrapped position starts from its image-unwrapped one; no snapshots yet.
void FixChuteHistory::start_row(int i) {
  const size_t at = 3 * static_cast<size_t>(row_[i]);
  domain->unmap(atom->x[i], atom->image[i], &arrays_[0][at]);
  for (size_t k = 1; k < arrays_.size(); ++k)
    arrays_[k][at] = arrays_[k][at + 1] = arrays_[k][at + 2] = NAN;
}

// A free row of the arrays: from the free list, else from the rows no local atom holds (an atom
// that left or was deleted gives its row up implicitly: copy_arrays only moves row numbers),
// else from new rows.
int FixChuteHistory::take_row() {
  if (free_rows_.empty()) {
    std::vector<char> held(rows_, 0);
    for (int i = 0; i < atom->nlocal; ++i)
      if (row_[i] >= 0) held[row_[i]] = 1;
    for (size_t r = rows_; r-- > 0;)
      if (!held[r]) free_rows_.push_back(static_cast<int>(r));
  }
  if (free_rows_.empty()) {
    const size_t more = std::max<size_t>({2 * rows_, static_cast<size_t>(atom->nmax), 16});
    for (auto &a : arrays_) a.resize(3 * more, NAN);
    for (size_t r = more; r-- > rows_;) free_rows_.push_back(static_cast<int>(r));
    rows_ = more;
  }
  const int r = free_rows_.back();
  free_rows_.pop_back();
  return r;
}

void FixChuteHistory::setup(int) {
  // a run goes on from where the last one ended (or from a restart file's step, at most
  // every - 1 steps after its last snapshot); a setup elsewhere means the time line was reset
  // (reset_timestep). Checked once per run: rerun's frames each call setup, and may skip steps.
  const bigint now = update->ntimestep;
  const bool continuing = expected_from_ >= 0;
  if (continuing && (now < expected_from_ || now > expected_to_))
    forget_snapshots(
        fmt::format("step {} does not follow step {} of its history (the timestep "
                    "was reset)",
                    now, last_update_));
  // a lag spanning a change of timestep would not be lag x dt long
  if (dt_ > 0 && std::fabs(update->dt - dt_) > 1e-12 * dt_)
    forget_snapshots(fmt::format(
        "the timestep changed from {} to {} since its snapshots were taken", dt_, update->dt));
  dt_ = update->dt;
  expected_from_ = expected_to_ = -1;
  if (continuing) restart_moved_grains();
  follow_newcomers();
  // (a minimization's setup takes no snapshot: its steps are no time)
  if (now % every_ == 0 && update->whichflag != 2) advance(now, false);
}

// A grain that joined the group since the last run (`group` redefined) starts from its image
// flags, as every grain did at the start. The minimum-image step from where it was last followed
// could span box lengths: that stopped the run as "a grain moved more than a quarter box", or,
// near a whole number of box lengths, silently put box lengths into its lag displacement.
void FixChuteHistory::follow_newcomers() {
  for (int i = 0; i < atom->nlocal; ++i) {
    double *p = &arrays_[0][3 * static_cast<size_t>(row_[i])];
    if ((atom->mask[i] & groupbit) && std::isnan(p[0]))
      domain->unmap(atom->x[i], atom->image[i], p);
  }
}

// Between runs only the dynamics should have moved a grain, so each run's positions are brought
// to its last step (the next run's setup compares them with the grains'). A minimization moves
// grains without a time that a lag could span.
void FixChuteHistory::post_run() {
  const bigint now = update->ntimestep;
  if (update->whichflag == 2)
    forget_snapshots("a minimization moved the grains");
  else if (positions_step_ >= 0 && positions_step_ != now)
    stop_if_too_far(follow(now, false), now - positions_step_, false);  // (false: rerun, too)
  expected_from_ = expected_to_ = now;
}

// A grain whose position at this run's start is not where the last run (or the restart file) left
// it was moved by a command between runs (displace_atoms, set, read_dump, change_box … remap): a
// lag displacement spanning that move would hold it (`displace_atoms all move 0.3 0 0` gave
// <v_x> = 45.5 for 42.5 at a lag of 0.1, exit 0). Such a grain starts again from its image flags,
// without snapshots. The tolerance is far above the rounding of the unwrapping (a few ulp of the
// unwrapped coordinate; the remap into the box, one ulp of the box length) and far below a move.
void FixChuteHistory::restart_moved_grains() {
  const bigint now = update->ntimestep;
  if (positions_step_ != now) return;  // a restart file written between two samples: not known
  const double prd[3] = {domain->xprd, domain->yprd, domain->zprd};
  const int periodic[3] = {domain->xperiodic, domain->yperiodic, domain->zperiodic};
  bigint moved = 0;
  for (int i = 0; i < atom->nlocal; ++i) {
    const double *p = &arrays_[0][3 * static_cast<size_t>(row_[i])];
    if (!(atom->mask[i] & groupbit) || std::isnan(p[0])) continue;
    bool here = true;
    for (int a = 0; a < 3; ++a) {
      double d = atom->x[i][a] - p[a];
      if (periodic[a]) d -= prd[a] * std::nearbyint(d / prd[a]);
      here = here && std::fabs(d) <= 1e-9 * prd[a] + 1e-13 * std::fabs(p[a]);
    }
    if (here) continue;
    start_row(i);
    ++moved;
  }
  bigint total = 0;
  MPI_Allreduce(&moved, &total, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (total && comm->me == 0)
    error->warning(FLERR,
                   "Compute chute/layer: {} grains moved between runs, not by a run "
                   "(displace_atoms, set, read_dump?): their lag snapshots start afresh",
                   total);
}

// The snapshots are stamped with their steps. After a jump of the time line a stamp of the old one
// could match a step of the new one, and a lag velocity would span another interval than the lag
// (seen: 1.5x the true velocity after reset_timestep). The positions go on; the snapshots start
// afresh, so each lag is ready again one lag after the jump. LAMMPS 2021 cannot be told to refuse
// reset_timestep (time_depend also stops rerun there), so the history handles it.
void FixChuteHistory::forget_snapshots(const std::string &why) {
  const bool had = has_snapshots();  // none yet (minimize, reset_timestep 0, run): nothing to say
  for (auto &stamps : stamp_) std::fill(stamps.begin(), stamps.end(), bigint(-1));
  // the unwrapped positions start anew from the image flags too (a rerun may jump anywhere)
  for (int i = 0; i < atom->nlocal; ++i) start_row(i);
  positions_step_ = update->ntimestep;
  if (had && comm->me == 0)
    error->warning(FLERR, "Compute chute/layer: {}: the lag snapshots start afresh", why);
  last_update_ = -1;
}

void FixChuteHistory::end_of_step() {
  advance(update->ntimestep, true);
}

void FixChuteHistory::advance(bigint now, bool integrating) {
  if (now == last_update_) return;
  if (now < last_update_)  // a rerun stepping back
    forget_snapshots(fmt::format("step {} comes before step {} of its history", now, last_update_));
  if (dt_ > 0 && std::fabs(update->dt - dt_) > 1e-12 * dt_)
    error->all(FLERR,
               "Compute chute/layer: the timestep changed during a run, from {} to {} (fix "
               "dt/reset?); its lags are steps of one timestep",
               dt_, update->dt);
  // a run calls this every `every` steps; rerun only at its dump's frames: a lag whose earlier
  // snapshot fell between two frames has no velocities then (all zero counts, exit 0, before)
  const bigint gap = last_update_ >= 0 ? now - last_update_ : 0;
  if (gap > every_ && !gap_reported_ && comm->me == 0)
    error->warning(FLERR,
                   "Compute chute/layer samples every {} steps, but step {} follows step {} (a "
                   "rerun of a dump written every {} steps?): a lag whose earlier snapshot falls "
                   "between frames has no velocities, and lags of fewer than {} steps none at all",
                   every_, now, last_update_, gap, gap);
  gap_reported_ = gap_reported_ || gap > every_;
  // the snapshot columns written this step, one per lag whose stride divides it
  std::vector<int> due;
  for (int l = 0; l < nlags(); ++l) {
    if (now % stride_[l]) continue;
    const int slot = static_cast<int>((now / stride_[l]) % slots_[l]);
    due.push_back(slot_array(l, slot));
    stamp_[l][slot] = now;
  }
  // the positions, one streaming pass; then each due slot is a copy of them
  const bool too_far = follow(now, integrating);
  // (rows no atom holds are copied too: one streaming copy of the whole array)
  for (int k : due) std::memcpy(arrays_[k].data(), arrays_[0].data(), 3 * sizeof(double) * rows_);
  stop_if_too_far(too_far, gap > every_ ? gap : every_, gap > every_);
  last_update_ = now;
}

// The unwrapped positions advanced to `now` by minimum-image steps. A grain outside the group is
// not followed: its position is NaN, and so are its snapshots (setup starts it again if it joins
// the group). True if a grain (on this rank) moved too far to be followed.
bool FixChuteHistory::follow(bigint now, bool integrating) {
  double **x = atom->x;
  double **v = atom->v;
  const int *mask = atom->mask;
  const double prd[3] = {domain->xprd, domain->yprd, domain->zprd};
  const int periodic[3] = {domain->xperiodic, domain->yperiodic, domain->zperiodic};
  const int n = atom->nlocal;
  double *pos = arrays_[0].data();
  bool too_far = false;
  // A grain that moves (k + f) box lengths between samples looks, modulo the box, like one that
  // moved f: with |f| < 1/4 the check on d alone passed, and k box lengths went silently missing
  // from its lag displacement (free streaming at 4.25 d a sample in a 4 d box: v_x 2.5 for 42.5).
  // While integrating, its velocity times the time since the positions' step predicts the move to
  // far better than a quarter box (in a dense flow the velocity changes by O(1) in a time of
  // O(1)), so a d that disagrees with it by a quarter box is such a grain. (Not in setup: a rerun
  // comes through there, whose dump may hold no velocities.)
  const double span =
      integrating && positions_step_ >= 0 ? (now - positions_step_) * update->dt : 0.0;
  for (int i = 0; i < n; ++i) {
    double *p = pos + 3 * static_cast<size_t>(row_[i]);
    if (!(mask[i] & groupbit)) {
      p[0] = p[1] = p[2] = NAN;
      continue;
    }
    for (int a = 0; a < 3; ++a) {
      double d = x[i][a] - p[a];
      if (periodic[a]) d -= prd[a] * std::nearbyint(d / prd[a]);
      if (std::fabs(d) > 0.25 * prd[a]) too_far = true;
      if (periodic[a] && std::fabs(d - v[i][a] * span) > 0.25 * prd[a]) too_far = true;
      p[a] += d;
    }
  }
  positions_step_ = now;
  return too_far;
}

void FixChuteHistory::stop_if_too_far(bool too_far, bigint steps, bool rerun_hint) {
  int mine = too_far ? 1 : 0, any = 0;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, world);
  if (any)
    error->all(FLERR,
               "Compute chute/layer: a grain moved more than a quarter box length in {} "
               "steps; sample more often (keyword every{})",
               steps, rerun_hint ? ", or a dump written more often" : "");
}

bool FixChuteHistory::has_snapshots() const {
  for (const auto &stamps : stamp_)
    for (bigint s : stamps)
      if (s >= 0) return true;
  return false;
}

bool FixChuteHistory::lag_ready(int l, bigint now) const {
  if (now % stride_[l] || now < lags_[l]) return false;
  int slot = static_cast<int>(((now - lags_[l]) / stride_[l]) % slots_[l]);
  return stamp_[l][slot] == now - lags_[l];
}

const double *FixChuteHistory::snapshot_before(int i, int l, bigint now) const {
  int slot = static_cast<int>(((now - lags_[l]) / stride_[l]) % slots_[l]);
  const double *s = &arrays_[slot_array(l, slot)][3 * static_cast<size_t>(row_[i])];
  return std::isnan(s[0]) ? nullptr : s;
}

void FixChuteHistory::gather(int i, double *out) const {
  const size_t at = 3 * static_cast<size_t>(row_[i]);
  for (size_t k = 0; k < arrays_.size(); ++k)
    std::memcpy(out + 3 * k, &arrays_[k][at], 3 * sizeof(double));
}

void FixChuteHistory::scatter(int i, const double *in) {
  const size_t at = 3 * static_cast<size_t>(row_[i]);
  for (size_t k = 0; k < arrays_.size(); ++k)
    std::memcpy(&arrays_[k][at], in + 3 * k, 3 * sizeof(double));
}

void FixChuteHistory::grow_arrays(int nmax) {
  row_.resize(nmax, -1);  // the rows themselves grow as atoms take them (take_row)
}

// LAMMPS moves an atom from index i to j (atom sorting, every 1000 steps by default, and the
// holes left by departing atoms): the atom's row goes with it by number, not its ~100 slot
// entries one array each (that scattered copy cost more per run than all the snapshots, 0.56 %
// against 0.10 % of an h = 20 run's time). The row j held, if any, is no one's now.
void FixChuteHistory::copy_arrays(int i, int j, int) {
  row_[j] = row_[i];
}

int FixChuteHistory::pack_exchange(int i, double *buf) {
  gather(i, buf);
  return ncols_;
}

int FixChuteHistory::unpack_exchange(int nlocal, double *buf) {
  row_[nlocal] = take_row();
  scatter(nlocal, buf);
  return ncols_;
}

int FixChuteHistory::pack_restart(int i, double *buf) {
  buf[0] = ncols_ + 1;  // other fixes skip our values by this count
  gather(i, buf + 1);
  return ncols_ + 1;
}

// (called for atom `nlocal` = i, which already holds a row: the fix is defined after the atoms)
void FixChuteHistory::unpack_restart(int nlocal, int nth) {
  if (row_[nlocal] < 0) row_[nlocal] = take_row();
  // each fix's values start with their count (LAMMPS's layout of a grain's restart values);
  // counts are compared as doubles and the walk kept within the grain's stored values, so a
  // damaged count can neither overflow an int nor send the reads past them
  double **extra = atom->extra;
  const double stored = atom->nextra_store;
  double m = 0;
  for (int i = 0; i < nth && m < stored; ++i) {
    const double count = extra[nlocal][static_cast<int>(m)];
    m = count >= 1 && count <= stored ? m + std::floor(count) : stored;
  }
  if (!(m + ncols_ + 1 <= stored) || extra[nlocal][static_cast<int>(m)] != ncols_ + 1) {
    // restart written with other lags or snapshots (or a damaged count): keep positions, drop
    // snapshots (in the row this grain already holds)
    start_row(nlocal);
    return;
  }
  scatter(nlocal, &extra[nlocal][static_cast<int>(m) + 1]);
}

int FixChuteHistory::size_restart(int) {
  return ncols_ + 1;
}
int FixChuteHistory::maxsize_restart() {
  return ncols_ + 1;
}

void FixChuteHistory::write_restart(FILE *fp) {
  // a sealed record (core/restart_record.h); its body: every, nlags, last update, then per lag:
  // lag, slots, stamps...; then the positions' step
  std::vector<double> body{static_cast<double>(every_), static_cast<double>(nlags()),
                           static_cast<double>(last_update_)};
  for (int l = 0; l < nlags(); ++l) {
    body.push_back(static_cast<double>(lags_[l]));
    body.push_back(slots_[l]);
    for (bigint s : stamp_[l]) body.push_back(static_cast<double>(s));
  }
  body.push_back(static_cast<double>(positions_step_));
  const std::vector<double> record = chutecorr::seal_record(body);
  if (comm->me == 0) {
    int size = static_cast<int>(record.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(record.data(), sizeof(double), record.size(), fp);
  }
}

void FixChuteHistory::restart(char *raw) {
  // the most a record of this fix holds: its bounds on lags and snapshots (a lag keeps at most
  // kMaxSnapshots + 1 slots)
  const std::size_t max_body =
      4 + static_cast<std::size_t>(kMaxLags) * (3 + static_cast<std::size_t>(kMaxSnapshots));
  const chutecorr::OpenedRecord record =
      chutecorr::open_record(reinterpret_cast<const double *>(raw), max_body);
  if (record.kind == chutecorr::OpenedRecord::Kind::damaged)
    error->all(FLERR,
               "Compute chute/layer: the restart file's record of its lag history is "
               "damaged: " +
                   record.why);
  const std::vector<double> &body = record.body;
  // this run's lags, their slots and every: then the stamps are this run's, value for value
  size_t expected = 4;
  for (int l = 0; l < nlags(); ++l) expected += 2 + static_cast<size_t>(slots_[l]);
  // one walk over the record's lags: each must be this run's lag with its slots; its stamps are
  // kept to be checked once the whole record is known to be this run's
  bool same = record.kind == chutecorr::OpenedRecord::Kind::sealed && body.size() == expected &&
              body[0] == every_ && body[1] == nlags();
  std::vector<std::vector<double>> stamps;
  for (size_t l = 0, m = 3; same && l < static_cast<size_t>(nlags()); ++l) {
    same = body[m] == static_cast<double>(lags_[l]) && body[m + 1] == slots_[l];
    stamps.emplace_back(body.begin() + static_cast<std::ptrdiff_t>(m + 2),
                        body.begin() + static_cast<std::ptrdiff_t>(m + 2 + slots_[l]));
    m += 2 + static_cast<size_t>(slots_[l]);
  }
  if (!same) {
    for (auto &st : stamp_) std::fill(st.begin(), st.end(), -1);
    if (comm->me == 0)
      error->warning(FLERR, record.kind == chutecorr::OpenedRecord::Kind::older
                                ? "Compute chute/layer: restart file's lag history is from an "
                                  "older chutecorr; snapshots start anew"
                                : "Compute chute/layer: restart file has other lags; snapshots "
                                  "start anew");
    return;
  }
  const auto last = static_cast<bigint>(body[2]);
  for (size_t l = 0; l < stamps.size(); ++l)
    for (size_t s = 0; s < stamps[l].size(); ++s) {
      // a stamp is a step of a snapshot this history took: none (-1) or one at most `last`
      const double stamp = stamps[l][s];
      if (!(stamp == -1 || (stamp >= 0 && stamp <= body[2] && std::floor(stamp) == stamp)))
        error->all(FLERR,
                   "Compute chute/layer: the restart file's record of its lag history "
                   "is damaged: a snapshot's step {} is not one before step {}",
                   stamp, last);
      stamp_[l][s] = static_cast<bigint>(stamp);
    }
  last_update_ = last;
  expected_from_ = last;
  expected_to_ = last + every_ - 1;
  positions_step_ = static_cast<bigint>(body[expected - 1]);
}

double FixChuteHistory::memory_usage() {
  return static_cast<double>(rows_) * ncols_ * sizeof(double) +
         static_cast<double>(row_.size()) * sizeof(int);
}
