// fix chute/base: the adapter (construction, LAMMPS callbacks, per-step force, thermo vector).
// Keyword parsing is in fix_chute_base_parse.cpp, the scene in fix_chute_base_scene.cpp, the flow
// monitor (diagnostics, breathing, stationarity, restart) in fix_chute_base_monitor.cpp.
#include "fix_chute_base.h"

#include <algorithm>
#include <cmath>

#include "atom.h"
#include "comm.h"
#include "core/stationarity.h"
#include "core/steady_state.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "lammps_compat.h"
#include "math_const.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr int kStabilityEvery = 10;
}  // namespace

FixChuteBase::FixChuteBase(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg) {
  if (narg < 4) error->all(FLERR, "Illegal fix chute/base command: expected the angle theta");
  if (domain->dimension != 3) error->all(FLERR, "Fix chute/base requires a 3d simulation");
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix chute/base requires atom_style sphere");
  check_box();

  density_ = 6.0 / MathConst::MY_PI;                  // m = 1 for d = 1
  box_height_ = domain->boxhi[2] - domain->boxlo[2];  // as defined: a shrink-wrapped top grows
  plane_lx_ = domain->xprd;
  plane_ly_ = domain->yprd;
  parse(narg, arg);

  const double rad = theta_deg_ * MathConst::MY_PI / 180.0;
  gvec_[0] = g_ * std::sin(rad);
  gvec_[1] = 0.0;
  gvec_[2] = -g_ * std::cos(rad);

  base_groupbit_ = group->bitmask[group->find_or_create(base_group_.c_str())];
  freeze_id_ = std::string(id) + "_freeze";
  monitor_ = std::make_unique<chutecorr::SteadyStateMonitor>(steady_.window, steady_.tolerance,
                                                             stop_speed_);

  restart_global = 1;
  vector_flag = 1;
  size_vector = kElements;
  global_freq = 1;
  extvector = 0;
  // end_of_step runs every steady_every_ steps for the flow-state monitor
  steady_every_ = nevery;
}

FixChuteBase::~FixChuteBase() {
  if (modify->nfix && modify->find_fix(freeze_id_) >= 0) modify->delete_fix(freeze_id_);
}

int FixChuteBase::setmask() {
  return POST_FORCE | END_OF_STEP;
}

void FixChuteBase::post_constructor() {
  // A second scene on top of the first would make a second base and add gravity twice.
  for (int i = 0; i < modify->nfix; ++i)
    if (modify->fix[i] != this && utils::strmatch(modify->fix[i]->style, "^chute/base$"))
      error->all(FLERR,
                 "Fix chute/base: fix {} is a chute/base already; a scene has one (unfix it "
                 "first, or give this one its ID to replace it)",
                 modify->fix[i]->id);
  // The granular pair styles give base contacts infinite mass only for the group of a fix whose
  // style begins with "freeze"; this one marks the base group.
  modify->add_fix(fmt::format("{} {} freeze/chute", freeze_id_, base_group_));
  // The scene is made now, as create_atoms would: the granular pair styles size their cut-off
  // from the radii of the atoms present at init (and only fix pour/deposit can announce others).
  create_scene();
}

void FixChuteBase::init() {
  // The base's own freeze fix can be removed behind our back (unfix, or plugin unload of its
  // style): without it the granular pair styles would give the base a finite mass.
  if (modify->find_fix(freeze_id_) < 0)
    error->all(FLERR,
               "Fix chute/base: its internal fix {} (style freeze/chute) was removed (unfix or "
               "plugin unload); the base would no longer be immovable. Unfix {} too, or define "
               "it anew",
               freeze_id_, id);
  int ifreeze = chutecorr::compat::first_fix_by_style(modify, "^freeze");
  if (ifreeze < 0 || freeze_id_ != modify->fix[ifreeze]->id)
    error->all(FLERR,
               "Fix chute/base: another fix freeze (ID {}) precedes the base's own; granular pair "
               "styles use only the first one. Remove it: fix chute/base keeps the base frozen",
               modify->fix[ifreeze]->id);
  chutecorr::compat::keep_last_words(lmp);
}

// The base tiles the plane of the box the fix was defined in; a change_box between runs or a fix
// deform during one stretched the frozen base (gaps the flow leaks through) without a word.
// The box the scene needs, when the fix is defined and at every run (a change_box between runs
// can tilt it or make z periodic).
void FixChuteBase::check_box() const {
  if (!domain->xperiodic || !domain->yperiodic || domain->zperiodic)
    error->all(FLERR,
               "Fix chute/base requires periodic boundaries in x and y and a non-periodic z "
               "boundary (z is normal to the base; change_box all boundary?)");
  if (domain->triclinic)
    error->all(FLERR,
               "Fix chute/base does not support triclinic boxes (change_box all triclinic?)");
}

void FixChuteBase::check_plane() const {
  check_box();
  if (std::fabs(domain->xprd - plane_lx_) > 1e-12 * plane_lx_ ||
      std::fabs(domain->yprd - plane_ly_) > 1e-12 * plane_ly_)
    error->all(FLERR,
               "Fix chute/base: the box changed in x or y since the fix was defined (change_box, "
               "fix deform): its base no longer tiles the plane. Change the box before defining "
               "the fix");
}

void FixChuteBase::setup(int vflag) {
  check_plane();
  // The base group freezes what it holds: it must hold base grains only (bgroup names a group
  // that may have been given other members).
  bigint strangers = 0, all_strangers = 0;
  for (int i = 0; i < atom->nlocal; ++i)
    if ((atom->mask[i] & base_groupbit_) && atom->type[i] != base_type_) ++strangers;
  MPI_Allreduce(&strangers, &all_strangers, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all_strangers > 0)
    error->all(FLERR,
               "Fix chute/base: bgroup {} holds {} grains that are not of btype {}; they would be "
               "frozen as base. Name a group of its own for the base",
               base_group_, all_strangers, base_type_);
  double lowest = INFINITY;
  bigint base_here = 0, base_now = 0;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->type[i] == base_type_) {
      lowest = std::min(lowest, atom->x[i][2]);
      ++base_here;
    }
  MPI_Allreduce(&lowest, &base_lowest_, 1, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(&base_here, &base_now, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  // base grains deleted between runs (delete_atoms) open the seal that was checked: the leak
  // warning that follows blamed soft contacts. Counted from the first run's base (or the data
  // file's, or the restart file's)
  if (base_grains_ > 0 && base_now < base_grains_)
    error->warning(FLERR,
                   "Fix chute/base: the base holds {} grains, {} fewer than at the first run "
                   "(delete_atoms?): the seal checked then no longer holds, and flowing grains "
                   "may fall through",
                   base_now, base_grains_ - base_now);
  base_grains_ = std::max(base_grains_, base_now);
  // Whatever the data file said, base grains belong to the base group and stand still.
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->type[i] == base_type_) {
      atom->mask[i] |= base_groupbit_;
      atom->v[i][0] = atom->v[i][1] = atom->v[i][2] = 0.0;
      atom->omega[i][0] = atom->omega[i][1] = atom->omega[i][2] = 0.0;
    }
  check_restored_scene();
  post_force(vflag);
}

void FixChuteBase::post_force(int /*vflag*/) {
  if (domain->deform_flag) check_plane();  // a fix deform changes the box during the run
  // One pass: zero force and torque on the base, add m g to every other grain of the group, and
  // note the fastest motion across the flow for the stability guard.
  double **f = atom->f, **torque = atom->torque, **v = atom->v;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double gx = gvec_[0], gz = gvec_[2];
  double vt2max = 0.0;
  for (int i = 0; i < nlocal; ++i) {
    if (mask[i] & base_groupbit_) {
      f[i][0] = f[i][1] = f[i][2] = 0.0;
      torque[i][0] = torque[i][1] = torque[i][2] = 0.0;
    } else if (mask[i] & groupbit) {
      f[i][0] += rmass[i] * gx;
      f[i][2] += rmass[i] * gz;
      double vt2 = v[i][1] * v[i][1] + v[i][2] * v[i][2];
      if (!(vt2 <= vt2max)) vt2max = std::isfinite(vt2) ? vt2 : INFINITY;
    }
  }
  local_vt2max_ = std::max(local_vt2max_, vt2max);
  // every 10 steps, one all-reduce of one number: cheap, and soon enough to stop a blow-up
  // before grains leave the box
  if (update->ntimestep % kStabilityEvery == 0) {
    double all = 0.0;
    MPI_Allreduce(&local_vt2max_, &all, 1, MPI_DOUBLE, MPI_MAX, world);
    local_vt2max_ = 0.0;
    check_stability(std::sqrt(all));
  }
}

// Grains of a stable dense flow move across it (y, z) at a few sqrt(g d); an integration that
// resolves contacts too coarsely (timestep too large for the stiffness) throws grains off at
// speeds far beyond any free fall in the box. Stop before such states reach any output.
void FixChuteBase::check_stability(double max_transverse) const {
  if (!std::isfinite(max_transverse))
    error->all(FLERR,
               "Fix chute/base: non-finite velocities at step {}: the integration is "
               "unstable; lower the timestep (or the stiffness)",
               update->ntimestep);
  double limit = unstable_speed_ > 0 ? unstable_speed_ : 10.0 * std::sqrt(2.0 * g_ * box_height_);
  if (max_transverse > limit)
    error->all(FLERR,
               "Fix chute/base: a grain moves across the flow at {:.4g} (limit {:.4g}, keyword "
               "vunstable) at step {}: the integration is unstable; lower the timestep (or the "
               "stiffness)",
               max_transverse, limit, update->ntimestep);
}

double FixChuteBase::compute_vector(int n) {
  if (diag_step_ != update->ntimestep) {
    diag_ = measure();
    diag_step_ = update->ntimestep;
  }
  switch (n) {
    case kHeight:
      return diag_.height;
    case kFlowing:
      return diag_.nflow;
    case kVx:
      return diag_.vx;
    case kFroude:
      return diag_.froude;
    case kKineticEnergy:
      return diag_.ke;
    case kDriftKeHalves: {
      double d = monitor_->drift_ke();
      return std::isnan(d) ? 0.0 : d;
    }
    case kDriftVxHalves: {
      double d = monitor_->drift_vx();
      return std::isnan(d) ? 0.0 : d;
    }
    case kFlowState:
      return static_cast<double>(monitor_->state());
    case kBreathingPeriod:
      return breathing_.found ? breathing_.period : 0.0;
    case kBreathingAmplitude:
      return breathing_.found ? breathing_.amplitude : 0.0;
    case kBreathingSignificance:
      return breathing_.significance;
    case kBelowBase:
      return diag_.below_base;
    case kStationarity:
      return stationarity();
    case kDriftVx:
      return drift_per_million(kMonitorVx, false);
    case kDriftVxError:
      return drift_per_million(kMonitorVx, true);
    case kDriftKe:
      return drift_per_million(kMonitorKe, false);
    case kDriftKeError:
      return drift_per_million(kMonitorKe, true);
    case kDriftHeight:
      return drift_per_million(kMonitorHeight, false);
    case kDriftHeightError:
      return drift_per_million(kMonitorHeight, true);
    default:
      return 0.0;
  }
}
