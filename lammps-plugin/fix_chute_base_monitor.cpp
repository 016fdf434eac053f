// fix chute/base: the flow monitor - the pile's diagnostics, the flow state, the breathing-mode
// detector, the stationarity verdict and what of it goes into restart files.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "atom.h"
#include "comm.h"
#include "contact_law.h"
#include "core/breathing.h"
#include "core/restart_record.h"
#include "core/stationarity.h"
#include "core/steady_state.h"
#include "error.h"
#include "fix_chute_base.h"
#include "force.h"
#include "update.h"

using namespace LAMMPS_NS;

FixChuteBase::Diagnostics FixChuteBase::measure() const {
  double sum[5] = {0, 0, 0, 0, 0}, all[5];
  double **x = atom->x, **v = atom->v;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i) {
    if ((mask[i] & groupbit) && !(mask[i] & base_groupbit_)) {
      sum[0] += 1.0;
      if (x[i][2] < base_lowest_) sum[4] += 1.0;
      sum[1] += x[i][2] - zbase_;
      sum[2] += v[i][0];
      sum[3] += 0.5 * atom->rmass[i] * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    }
  }
  MPI_Allreduce(sum, all, 5, MPI_DOUBLE, MPI_SUM, world);
  Diagnostics d;
  d.nflow = all[0];
  d.below_base = all[4];
  if (all[0] > 0) {
    d.height = 2.0 * all[1] / all[0];  // a slab of uniform density has its centroid at h/2
    d.vx = all[2] / all[0];
    d.ke = all[3] / all[0];
    d.froude = d.height > 0 ? d.vx / std::sqrt(g_ * d.height) : 0.0;
  }
  d.finite = std::isfinite(all[1]) && std::isfinite(all[2]) && std::isfinite(all[3]);
  return d;
}

void FixChuteBase::end_of_step() {
  if (update->ntimestep % nevery) return;
  Diagnostics d = measure();
  if (!d.finite) check_stability(NAN);
  diag_ = d;
  diag_step_ = update->ntimestep;
  restart_monitors_after_a_time_jump();
  below_base_max_ = std::max(below_base_max_, d.below_base);
  if (d.below_base > 0 && !leak_reported_ && comm->me == 0)
    error->warning(FLERR,
                   "Fix chute/base: {} flowing grains are below the lowest base grain at step {}: "
                   "the base leaks (contacts too soft for its gaps: raise kn, or seal it with a "
                   "smaller probe). fix chute/h5 notes it in the run file; fitcorr warns",
                   d.below_base, update->ntimestep);
  leak_reported_ = leak_reported_ || d.below_base > 0;
  monitor_->add({d.vx, d.ke});
  if (d.nflow > 0) {
    // the window follows the pile's height (its relaxation time grows as h^2): a new fill
    // starts loose, up to ~3x its settled height, and a window fixed at the first height seen
    // would be ~10x too long
    const double w = stationary_.window > 0
                         ? stationary_.window
                         : chutecorr::stationarity_window_steps(d.height, update->dt);
    if (w / nevery > chutecorr::kMaxStationaritySamples)
      error->all(FLERR,
                 "Fix chute/base: the stationarity window for h = {:.4g} ({:.4g} steps of this "
                 "timestep) sampled every {} steps would keep {:.3g} samples, more than {:.0e}: "
                 "give keyword stationary a shorter window, or steady a larger N",
                 d.height, w, nevery, w / nevery, chutecorr::kMaxStationaritySamples);
    if (w < (chutecorr::kMinStationaritySamples - 1.0) * nevery && !short_window_reported_) {
      short_window_reported_ = true;
      error->warning(FLERR,
                     "Fix chute/base: the stationarity window for h = {:.4g} ({:.4g} steps) "
                     "sampled every {} steps never holds the {} samples the verdict needs: it "
                     "stays unknown (give keyword stationary a window, or steady a smaller N)",
                     d.height, w, nevery, chutecorr::kMinStationaritySamples);
    }
    if (!stationarity_)
      stationarity_ = std::make_unique<chutecorr::StationarityMonitor>(w, 3, stationary_.limit);
    else if (std::fabs(w - stationarity_->window_steps()) > 0.1 * stationarity_->window_steps())
      stationarity_->set_window(w);
  }
  if (stationarity_)
    stationarity_->add(update->ntimestep, {d.height, d.vx, d.ke});  // MonitorQuantity order
  watch_breathing(d.height);
}

// The monitors' windows hold samples every nevery steps of one time line. A sample that is not
// nevery steps after the previous one means the timestep was reset (reset_timestep, or a restart
// file's series followed by one): a drift per step across the jump would be meaningless, so the
// windows start afresh, and the user is told once.
void FixChuteBase::restart_monitors_after_a_time_jump() {
  const double now = static_cast<double>(update->ntimestep);
  const double last =
      stationarity_ && !stationarity_->empty() ? stationarity_->last_step() : last_sample_step_;
  last_sample_step_ = now;
  if (last < 0 || (now > last && now - last <= nevery)) return;
  if (stationarity_) stationarity_->clear();
  monitor_->clear();
  heights_.clear();
  breathing_countdown_ = 0;
  if (comm->me == 0 && !time_jump_reported_)
    error->warning(FLERR,
                   "Fix chute/base: step {} follows step {:.0f} (the timestep was reset): its "
                   "stationarity verdict, flow-state and breathing windows start afresh",
                   update->ntimestep, last);
  time_jump_reported_ = true;
}

// The breathing mode: a periodic dilation of the whole pile, seen in the flow height sampled with
// the flow-state monitor. Checked every eighth of a window once the window is full.
void FixChuteBase::watch_breathing(double height) {
  if (breathing_options_.window <= 0) return;
  heights_.push_back(height);
  if (static_cast<int>(heights_.size()) > breathing_options_.window) heights_.pop_front();
  if (static_cast<int>(heights_.size()) < breathing_options_.window ||
      ++breathing_countdown_ < std::max(1, breathing_options_.window / 8))
    return;
  breathing_countdown_ = 0;
  std::vector<double> series(heights_.begin(), heights_.end());
  chutecorr::Oscillation o = chutecorr::find_oscillation(
      series, nevery * update->dt, breathing_options_.threshold, 3, 1e-3 * diameter_);
  breathing_ = o;
  if (o.found && !breathing_reported_ && comm->me == 0)
    error->warning(FLERR,
                   "Fix chute/base: breathing mode at step {}: the flow height oscillates with "
                   "period {:.4g} tau0, amplitude {:.3g} d ({:.3g} x the spectral background); "
                   "it adds a common z motion to every layer (Baran et al. 2006, Sec. I)",
                   update->ntimestep, o.period, o.amplitude, o.significance);
  breathing_reported_ = breathing_reported_ || o.found;
}

int FixChuteBase::stationarity() const {
  return stationarity_ ? static_cast<int>(stationarity_->verdict()) : 0;
}

double FixChuteBase::drift_per_million(int q, bool error) const {
  if (!stationarity_ || !stationarity_->full()) return 0.0;
  chutecorr::Drift d = stationarity_->drift(q);
  if (!d.ok) return 0.0;
  return (error ? d.drift_se : d.drift) * 1e6 / stationarity_->window_steps();
}

namespace {
bool differ(double a, double b) {
  return std::fabs(a - b) > 1e-12 * std::max(std::fabs(a), std::fabs(b));
}
}  // namespace

// The stationarity window goes into restart files, so a chunked run keeps its verdict; the
// flow-state and breathing windows start anew. The record is sealed (core/restart_record.h);
// its body: the window in steps (0: none yet), the samples (step, h, <v_x>, ke), then the scene
// they were taken in (theta, g, dt, the contact law as two exact 32-bit halves).
namespace {
constexpr std::size_t kSceneValues = 5;
constexpr std::size_t kValuesPerSample = 4;
}  // namespace

void FixChuteBase::write_restart(FILE *fp) {
  std::vector<double> body{stationarity_ ? stationarity_->window_steps() : 0.0};
  if (stationarity_) {
    std::vector<double> flat = stationarity_->pack();
    body.insert(body.end(), flat.begin(), flat.end());
  }
  const std::uint64_t law = chutecorr::contact_law_hash(lmp);  // collective
  body.insert(body.end(), {theta_deg_, g_, update->dt, static_cast<double>(law >> 32),
                           static_cast<double>(law & 0xffffffffULL)});
  const std::vector<double> record = chutecorr::seal_record(body);
  if (comm->me == 0) {
    int size = static_cast<int>(record.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(record.data(), sizeof(double), record.size(), fp);
  }
}

void FixChuteBase::restart(char *raw) {
  const auto max_body = static_cast<std::size_t>(
      1 + kValuesPerSample * chutecorr::kMaxStationaritySamples + kSceneValues);
  const chutecorr::OpenedRecord record =
      chutecorr::open_record(reinterpret_cast<const double *>(raw), max_body);
  if (record.kind == chutecorr::OpenedRecord::Kind::older) {
    // records before the seal were read by a count word of their own, which a damaged file
    // turned into reads past the record: not read at all now; the window only is lost
    if (comm->me == 0)
      error->warning(FLERR,
                     "Fix chute/base: the restart file's record of this fix is from an older "
                     "chutecorr: its stationarity verdict starts afresh");
    return;
  }
  const std::vector<double> &body = record.body;
  if (record.kind == chutecorr::OpenedRecord::Kind::damaged || body.size() < 1 + kSceneValues ||
      (body.size() - 1 - kSceneValues) % kValuesPerSample != 0)
    error->all(FLERR, "Fix chute/base: the restart file's record of this fix is damaged: " +
                          (record.why.empty() ? std::to_string(body.size()) +
                                                    " values are not a window, whole samples "
                                                    "and the scene"
                                              : record.why));
  if (!(body[0] > 0)) return;  // no window yet
  const size_t scene = body.size() - kSceneValues;
  // A state continued at another angle or gravity (-var restart with another -var theta) is a
  // pile that relaxes: the old scene's window said "stationary" of it until it slid past.
  const double theta = body[scene], g = body[scene + 1];
  if (differ(theta, theta_deg_) || differ(g, g_)) {
    if (comm->me == 0)
      error->warning(FLERR,
                     "Fix chute/base: the restart file's pile ran at theta {} and g {}, this "
                     "scene's are {} and {}: its stationarity verdict starts afresh",
                     theta, g, theta_deg_, g_);
    return;
  }
  // the timestep and the pair style are set after this fix: checked at setup
  restored_dt_ = body[scene + 2];
  restored_contact_law_ = (static_cast<std::uint64_t>(body[scene + 3]) << 32) |
                          static_cast<std::uint64_t>(body[scene + 4]);
  const double w = stationary_.window > 0 ? stationary_.window : body[0];
  stationarity_ = std::make_unique<chutecorr::StationarityMonitor>(w, 3, stationary_.limit);
  stationarity_->unpack(std::vector<double>(body.begin() + 1, body.begin() + scene));
}

// The window's samples are so many steps apart; at another timestep a drift per step means
// another drift per time. Under another contact law (kn, damping, friction: a restart continued
// with another pair_style) the pile relaxes to another state, as at another angle.
void FixChuteBase::check_restored_scene() {
  if (restored_dt_ > 0 && stationarity_ && differ(update->dt, restored_dt_)) {
    stationarity_->clear();
    if (comm->me == 0)
      error->warning(FLERR,
                     "Fix chute/base: the restart file's pile ran at timestep {}, this run's is "
                     "{}: its stationarity verdict starts afresh",
                     restored_dt_, update->dt);
  }
  if (restored_contact_law_ != 0 && stationarity_ && restored_contact_law_ != chutecorr::contact_law_hash(lmp)) {
    stationarity_->clear();
    if (comm->me == 0)
      error->warning(FLERR,
                     "Fix chute/base: the restart file's pile ran under another contact law "
                     "(pair style {} or its coefficients changed): its stationarity verdict "
                     "starts afresh",
                     force->pair_style ? force->pair_style : "none");
  }
  restored_dt_ = -1;
  restored_contact_law_ = 0;
}
