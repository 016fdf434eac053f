#include "fix_chute_base.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "core/base_file.h"
#include "core/breathing.h"
#include "core/packing.h"
#include "core/stationarity.h"
#include "core/steady_state.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "lammps_compat.h"
#include "math_const.h"
#include "modify.h"
#include "mpi_gather.h"
#include "update.h"
#include "utils.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr int kVectorSize = 19;
constexpr int kStabilityEvery = 10;
// Bounds on size-like arguments, checked before anything is allocated.
constexpr bigint kMaxGrains = 100000000;     // fill: 10^8 grains
constexpr double kMaxBoxInDiameters = 1e4;   // box edge / grain diameter
constexpr double kMaxBaseThickness = 10.0;   // bthick, in diameters: the base is a thin substrate
constexpr double kMaxCoverage = 4.0;         // bcover x d^2 (a dense monolayer is ~1.15)
constexpr double kMaxProbeVoxels = 2.0e8;    // the sealing check's voxel grid
}  // namespace

FixChuteBase::FixChuteBase(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg) {
  if (narg < 4) error->all(FLERR, "Illegal fix chute/base command: expected the angle theta");
  if (domain->dimension != 3) error->all(FLERR, "Fix chute/base requires a 3d simulation");
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix chute/base requires atom_style sphere");
  if (!domain->xperiodic || !domain->yperiodic)
    error->all(FLERR, "Fix chute/base requires periodic boundaries in x and y");
  if (domain->zperiodic)
    error->all(FLERR,
               "Fix chute/base requires a non-periodic z boundary (z is normal to the base)");
  if (domain->triclinic) error->all(FLERR, "Fix chute/base does not support triclinic boxes");

  density_ = 6.0 / MathConst::MY_PI;                  // m = 1 for d = 1
  box_height_ = domain->boxhi[2] - domain->boxlo[2];  // as defined: a shrink-wrapped top grows
  parse(narg, arg);

  const double rad = theta_deg_ * MathConst::MY_PI / 180.0;
  gvec_[0] = g_ * std::sin(rad);
  gvec_[1] = 0.0;
  gvec_[2] = -g_ * std::cos(rad);

  base_groupbit_ = group->bitmask[group->find_or_create(base_group_.c_str())];
  freeze_id_ = std::string(id) + "_freeze";
  monitor_ = std::make_unique<chutecorr::SteadyStateMonitor>(window_, tolerance_, stop_speed_);

  restart_global = 1;
  vector_flag = 1;
  size_vector = kVectorSize;
  global_freq = 1;
  extvector = 0;
  // end_of_step runs every steady_every_ steps for the flow-state monitor
  steady_every_ = nevery;
}

void FixChuteBase::parse(int narg, char **arg) {
  theta_deg_ = utils::numeric(FLERR, arg[3], false, lmp);
  if (!(theta_deg_ >= 0.0 && theta_deg_ < 90.0))
    error->all(FLERR, "Fix chute/base: theta must be in [0, 90) degrees, got {}", arg[3]);
  nevery = 1000;
  auto need = [&](int iarg, int n, const char *kw) {
    if (iarg + n >= narg) error->all(FLERR, "Fix chute/base: keyword {} needs {} value(s)", kw, n);
  };
  auto positive = [&](double v, const char *kw) {
    if (!(v > 0.0) || !std::isfinite(v))
      error->all(FLERR, "Fix chute/base: {} must be positive and finite, got {}", kw, v);
    return v;
  };
  auto finite = [&](double v, const char *kw) {
    if (!std::isfinite(v)) error->all(FLERR, "Fix chute/base: {} must be finite, got {}", kw, v);
    return v;
  };
  auto atom_type = [&](const char *s, const char *kw) {
    int t = utils::inumeric(FLERR, s, false, lmp);
    if (t < 1 || t > atom->ntypes)
      error->all(FLERR, "Fix chute/base: {} {} is not an atom type (1..{})", kw, t, atom->ntypes);
    return t;
  };
  for (int iarg = 4; iarg < narg;) {
    const char *kw = arg[iarg];
    if (strcmp(kw, "g") == 0) {
      need(iarg, 1, kw);
      g_ = positive(utils::numeric(FLERR, arg[iarg + 1], false, lmp), kw);
      iarg += 2;
    } else if (strcmp(kw, "type") == 0) {
      need(iarg, 1, kw);
      flow_type_ = atom_type(arg[iarg + 1], kw);
      iarg += 2;
    } else if (strcmp(kw, "btype") == 0) {
      need(iarg, 1, kw);
      base_type_ = atom_type(arg[iarg + 1], kw);
      iarg += 2;
    } else if (strcmp(kw, "diameter") == 0) {
      need(iarg, 1, kw);
      diameter_ = positive(utils::numeric(FLERR, arg[iarg + 1], false, lmp), kw);
      iarg += 2;
    } else if (strcmp(kw, "density") == 0) {
      need(iarg, 1, kw);
      density_ = positive(utils::numeric(FLERR, arg[iarg + 1], false, lmp), kw);
      iarg += 2;
    } else if (strcmp(kw, "bdiameter") == 0) {
      need(iarg, 1, kw);
      base_diameter_ = positive(utils::numeric(FLERR, arg[iarg + 1], false, lmp), kw);
      iarg += 2;
    } else if (strcmp(kw, "bthick") == 0) {
      need(iarg, 1, kw);
      base_thickness_ = finite(utils::numeric(FLERR, arg[iarg + 1], false, lmp), kw);
      if (base_thickness_ < 0.0) error->all(FLERR, "Fix chute/base: bthick must not be negative");
      iarg += 2;
    } else if (strcmp(kw, "bcover") == 0) {
      need(iarg, 1, kw);
      base_coverage_ = positive(utils::numeric(FLERR, arg[iarg + 1], false, lmp), kw);
      iarg += 2;
    } else if (strcmp(kw, "probe") == 0) {
      need(iarg, 1, kw);
      probe_ = positive(utils::numeric(FLERR, arg[iarg + 1], false, lmp), kw);
      iarg += 2;
    } else if (strcmp(kw, "bfile") == 0) {
      need(iarg, 2, kw);
      // NULL: no file (the generated base), so that an input can always pass the keyword
      base_file_ = strcmp(arg[iarg + 1], "NULL") == 0 ? "" : arg[iarg + 1];
      base_file_type_ = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
      if (base_file_type_ < 1)
        error->all(FLERR, "Fix chute/base: bfile type must be a positive atom type, got {}",
                   arg[iarg + 2]);
      iarg += 3;
    } else if (strcmp(kw, "btile") == 0) {
      need(iarg, 2, kw);
      // 0 0: the file's box is the tile
      base_tile_lx_ = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      base_tile_ly_ = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (!(base_tile_lx_ >= 0.0) || !(base_tile_ly_ >= 0.0) ||
          (base_tile_lx_ > 0.0) != (base_tile_ly_ > 0.0) || !std::isfinite(base_tile_lx_) ||
          !std::isfinite(base_tile_ly_))
        error->all(FLERR, "Fix chute/base: btile needs two positive lengths (or 0 0), got {} {}",
                   arg[iarg + 1], arg[iarg + 2]);
      iarg += 3;
    } else if (strcmp(kw, "zbase") == 0) {
      need(iarg, 1, kw);
      zbase_ = finite(utils::numeric(FLERR, arg[iarg + 1], false, lmp), kw);
      iarg += 2;
    } else if (strcmp(kw, "fill") == 0) {
      need(iarg, 1, kw);
      fill_count_ = utils::bnumeric(FLERR, arg[iarg + 1], false, lmp);
      if (fill_count_ < 0 || fill_count_ > kMaxGrains)
        error->all(FLERR, "Fix chute/base: fill must be in 0..{}, got {}", kMaxGrains,
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(kw, "count") == 0) {
      need(iarg, 1, kw);
      if (strcmp(arg[iarg + 1], "all") == 0)
        fill_counts_base_ = true;
      else if (strcmp(arg[iarg + 1], "flowing") == 0)
        fill_counts_base_ = false;
      else
        error->all(FLERR, "Fix chute/base: count must be flowing or all, got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(kw, "height") == 0) {
      need(iarg, 1, kw);
      fill_height_ = positive(utils::numeric(FLERR, arg[iarg + 1], false, lmp), kw);
      iarg += 2;
    } else if (strcmp(kw, "packing") == 0) {
      need(iarg, 1, kw);
      packing_ = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(packing_ > 0.0 && packing_ < 0.75))
        error->all(FLERR, "Fix chute/base: packing must be in (0, 0.75), got {}", packing_);
      iarg += 2;
    } else if (strcmp(kw, "bagnold") == 0) {
      need(iarg, 1, kw);
      bagnold_speed_ = finite(utils::numeric(FLERR, arg[iarg + 1], false, lmp), kw);
      if (bagnold_speed_ < 0.0) error->all(FLERR, "Fix chute/base: bagnold must not be negative");
      iarg += 2;
    } else if (strcmp(kw, "seed") == 0) {
      need(iarg, 1, kw);
      seed_ = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (seed_ <= 0) error->all(FLERR, "Fix chute/base: seed must be a positive integer");
      iarg += 2;
    } else if (strcmp(kw, "bgroup") == 0) {
      need(iarg, 1, kw);
      base_group_ = arg[iarg + 1];
      // the base group gets every grain of btype; a group that holds others would freeze them
      if (base_group_ == "all" || base_group_ == group->names[igroup])
        error->all(FLERR,
                   "Fix chute/base: bgroup {} is the fix's own group or all; name a group of its "
                   "own for the base",
                   base_group_);
      iarg += 2;
    } else if (strcmp(kw, "steady") == 0) {
      need(iarg, 3, kw);
      nevery = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      window_ = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
      tolerance_ = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
      if (nevery <= 0 || window_ < 2 || window_ > 1000000 || !(tolerance_ > 0.0) ||
          !std::isfinite(tolerance_))
        error->all(FLERR,
                   "Fix chute/base: steady needs Nevery > 0, 2 <= Nwindow <= 10^6, finite tol > 0");
      iarg += 4;
    } else if (strcmp(kw, "stationary") == 0) {
      need(iarg, 2, kw);
      stationary_window_ = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      stationary_limit_ = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (!(stationary_window_ >= 0) || stationary_window_ > 1e12 ||
          !(stationary_limit_ > 0 && stationary_limit_ < 1))
        error->all(FLERR,
                   "Fix chute/base: stationary needs a window of 0 (from h) .. 1e12 steps and a "
                   "limit in (0, 1), got {} {}",
                   arg[iarg + 1], arg[iarg + 2]);
      iarg += 3;
    } else if (strcmp(kw, "breathing") == 0) {
      need(iarg, 2, kw);
      breathing_window_ = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      breathing_threshold_ = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (breathing_window_ != 0 &&
          (breathing_window_ < 32 || breathing_window_ > 65536 ||
           !(breathing_threshold_ > 1.0) || !std::isfinite(breathing_threshold_)))
        error->all(FLERR,
                   "Fix chute/base: breathing needs Nwindow = 0 (off) or >= 32 samples (at most "
                   "65536) and a finite threshold > 1, got {} {}",
                   arg[iarg + 1], arg[iarg + 2]);
      iarg += 3;
    } else if (strcmp(kw, "vunstable") == 0) {
      need(iarg, 1, kw);
      unstable_speed_ = positive(utils::numeric(FLERR, arg[iarg + 1], false, lmp), kw);
      iarg += 2;
    } else if (strcmp(kw, "vstop") == 0) {
      need(iarg, 1, kw);
      stop_speed_ = positive(utils::numeric(FLERR, arg[iarg + 1], false, lmp), kw);
      iarg += 2;
    } else {
      error->all(FLERR, "Fix chute/base: unknown keyword {}", kw);
    }
  }
  if (flow_type_ == base_type_) error->all(FLERR, "Fix chute/base: type and btype must differ");
  if (base_tile_lx_ > 0 && base_file_.empty())
    error->all(FLERR, "Fix chute/base: btile needs bfile (the tile is cut from that file)");
  if (!base_file_.empty() && (base_thickness_ >= 0 || base_coverage_ > 0 || base_diameter_ > 0))
    error->all(FLERR,
               "Fix chute/base: bfile takes the base as it is in the file; bthick, bcover and "
               "bdiameter describe a generated base and cannot be combined with it");
  if (fill_count_ >= 0 && fill_height_ > 0)
    error->all(FLERR, "Fix chute/base: use either fill or height, not both");
  if (base_diameter_ < 0) base_diameter_ = diameter_;
  if (base_thickness_ < 0) base_thickness_ = diameter_;
  if (base_coverage_ < 0) base_coverage_ = 1.0 / (diameter_ * diameter_);
  if (probe_ < 0) probe_ = 0.9 * diameter_;
  if (stop_speed_ < 0) stop_speed_ = 0.01 * std::sqrt(g_ * diameter_);
  const double box_edge = std::max(domain->xprd, domain->yprd);
  for (auto [value, kw] : {std::pair<double, const char *>{diameter_, "diameter"},
                           {base_diameter_, "bdiameter"}})
    if (box_edge / value > kMaxBoxInDiameters)
      error->all(FLERR, "Fix chute/base: {} {} is below 1/{:.0f} of the box edge {}", kw, value,
                 kMaxBoxInDiameters, box_edge);
  if (base_thickness_ > kMaxBaseThickness * base_diameter_)
    error->all(FLERR, "Fix chute/base: bthick {} exceeds {} base-grain diameters", base_thickness_,
               kMaxBaseThickness);
  if (base_coverage_ * base_diameter_ * base_diameter_ > kMaxCoverage)
    error->all(FLERR, "Fix chute/base: bcover {} exceeds {} grains per bdiameter^2",
               base_coverage_, kMaxCoverage);
  {
    // the sealing check's voxels (spacing probe/20) over the plane and the base's depth
    const double h = probe_ / 20.0;
    const double depth = base_thickness_ + 2 * base_diameter_ + probe_;
    const double voxels = (domain->xprd / h) * (domain->yprd / h) * (depth / h);
    if (probe_ > 2 * base_diameter_ || voxels > kMaxProbeVoxels)
      error->all(FLERR,
                 "Fix chute/base: probe {} needs {:.3g} voxels to check the base's seal (limit "
                 "{:.0g}); probe must lie in ({:.3g}, {}] for this box",
                 probe_, voxels, kMaxProbeVoxels,
                 probe_ * std::cbrt(voxels / kMaxProbeVoxels), 2 * base_diameter_);
  }
  if (fill_height_ > 0) {
    const double grain_volume = MathConst::MY_PI / 6.0 * diameter_ * diameter_ * diameter_;
    const double count = fill_height_ * domain->xprd * domain->yprd * packing_ / grain_volume;
    if (!(count <= kMaxGrains))
      error->all(FLERR, "Fix chute/base: height {} means {:.3g} grains, more than {}",
                 fill_height_, count, kMaxGrains);
    fill_count_ = static_cast<bigint>(std::llround(count));
  }
}

FixChuteBase::~FixChuteBase() {
  if (modify->nfix && modify->find_fix(freeze_id_) >= 0) modify->delete_fix(freeze_id_);
}

int FixChuteBase::setmask() {
  return POST_FORCE | END_OF_STEP;
}

void FixChuteBase::post_constructor() {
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
}

bigint FixChuteBase::count_type(int t) const {
  bigint mine = 0, all = 0;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->type[i] == t) ++mine;
  MPI_Allreduce(&mine, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return all;
}

std::vector<chutecorr::Sphere> FixChuteBase::gather_type(int t) const {
  std::vector<double> mine;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->type[i] == t)
      mine.insert(mine.end(), {atom->x[i][0], atom->x[i][1], atom->x[i][2], 2 * atom->radius[i]});
  std::vector<double> all = chutecorr::allgather(mine, world);
  std::vector<chutecorr::Sphere> out;
  for (size_t k = 0; k + 3 < all.size(); k += 4)
    out.push_back({all[k], all[k + 1], all[k + 2], all[k + 3]});
  return out;
}

void FixChuteBase::create_scene() {
  chutecorr::PeriodicPlane plane{domain->boxlo[0], domain->boxlo[1], domain->xprd, domain->yprd};
  std::vector<chutecorr::Sphere> base;
  bool make_base = count_type(base_type_) == 0;
  bool make_fill = fill_count_ > 0 && count_type(flow_type_) == 0;
  if ((make_base || make_fill) && seed_ < 0)
    error->all(FLERR, "Fix chute/base: keyword seed is required to create the {}",
               make_base ? "base" : "flowing grains");
  try {
    if (make_base) {
      chutecorr::BaseSpec spec;
      spec.plane = plane;
      spec.ztop = zbase_;
      spec.thickness = base_thickness_;
      spec.diameter = base_diameter_;
      spec.coverage = base_coverage_;
      spec.probe = probe_;
      spec.seed = static_cast<std::uint64_t>(seed_);
      base = base_file_.empty() ? chutecorr::make_rough_base(spec) : read_base_file(plane);
      double lowest = zbase_;
      for (const auto &s : base) lowest = std::min(lowest, s.z - 0.5 * s.diameter);
      if (lowest < domain->boxlo[2])
        error->all(FLERR,
                   "Fix chute/base: the base reaches down to z = {:.4g}; box zlo {} is too high",
                   lowest, domain->boxlo[2]);
      insert_local(base, base_type_, base_groupbit_, density_, false, 0, 0);
      if (comm->me == 0)
        utils::logmesg(lmp,
                       "Fix chute/base: created {} base grains ({:.3f} per unit area){}, sealed "
                       "against a probe of diameter {}\n",
                       base.size(), base.size() / plane.area(),
                       base_file_.empty() ? "" : " from " + base_file_, probe_);
    } else {
      // From a data or restart file: the base grains are there; make them the base group.
      for (int i = 0; i < atom->nlocal; ++i)
        if (atom->type[i] == base_type_) atom->mask[i] |= base_groupbit_;
      if (make_fill) base = gather_type(base_type_);
    }
    if (make_fill && fill_counts_base_) {
      // "9089 spheres in the system" may count the base too (docs/validation.md, (f))
      bigint flowing = fill_count_ - static_cast<bigint>(base.size());
      if (flowing <= 0)
        error->all(FLERR,
                   "Fix chute/base: fill {} with count all leaves no flowing grains over "
                   "{} base grains",
                   fill_count_, base.size());
      if (comm->me == 0)
        utils::logmesg(lmp,
                       "Fix chute/base: fill {} counts the {} base grains: {} flowing grains\n",
                       fill_count_, base.size(), flowing);
      fill_count_ = flowing;
    }
    if (make_fill) {
      chutecorr::FillSpec spec;
      spec.plane = plane;
      // above the highest base centre: a file's base may stand above its frame's z = 0
      double base_top = zbase_;
      for (const auto &g : base) base_top = std::max(base_top, g.z);
      spec.zlo = base_top + 0.5 * diameter_;
      spec.zhi = domain->boxhi[2] - 0.5 * diameter_;
      spec.count = fill_count_;
      spec.diameter = diameter_;
      spec.seed = static_cast<std::uint64_t>(seed_) * 7919u + 17u;
      const double grain_volume = MathConst::MY_PI / 6.0 * diameter_ * diameter_ * diameter_;
      double needed = zbase_ + 0.5 * diameter_ + fill_count_ * grain_volume / (0.3 * plane.area());
      if (spec.zhi <= spec.zlo ||
          fill_count_ * grain_volume / (plane.area() * (spec.zhi - spec.zlo)) > 0.3)
        error->all(FLERR,
                   "Fix chute/base: {} grains need a box up to z = {:.4g} for a loose random "
                   "fill (volume fraction 0.3); box zhi is {}",
                   fill_count_, needed + 0.5 * diameter_, domain->boxhi[2]);
      auto grains = chutecorr::fill_grains(spec, base);
      insert_local(grains, flow_type_, groupbit, density_, bagnold_speed_ > 0, spec.zlo, spec.zhi);
      if (comm->me == 0)
        utils::logmesg(lmp,
                       "Fix chute/base: created {} flowing grains between z = {:.4g} and {:.4g}\n",
                       grains.size(), spec.zlo, spec.zhi);
    }
  } catch (const chutecorr::PackingError &e) {
    error->all(FLERR, "Fix chute/base: {}", e.what());
  }
}

// The base of a data file (bfile), tiled over the box in the file's z frame, refused unless a
// probe grain cannot pass it: the same sealing criterion as a generated base.
std::vector<chutecorr::Sphere> FixChuteBase::read_base_file(
    const chutecorr::PeriodicPlane &plane) const {
  constexpr long kMaxBaseGrains = 10000000;
  chutecorr::DataFileGrains file =
      chutecorr::read_data_file_grains(base_file_, base_file_type_, kMaxBaseGrains);
  chutecorr::BaseTileSpec spec;
  spec.plane = plane;
  spec.tile_lx = base_tile_lx_;
  spec.tile_ly = base_tile_ly_;
  spec.max_grains = kMaxBaseGrains;
  std::vector<chutecorr::Sphere> base = chutecorr::tile_base(file, spec);
  if (chutecorr::base_has_hole(base, plane, probe_))
    throw chutecorr::PackingError("the base of " + base_file_ +
                                  " lets a probe of diameter " + std::to_string(probe_) +
                                  " (keyword probe) pass through it");
  return base;
}

void FixChuteBase::insert_local(const std::vector<chutecorr::Sphere> &grains, int t,
                                int extra_groupbit, double density, bool bagnold, double zlo,
                                double zhi) {
  if (grains.empty()) return;
  tagint maxtag = 0, maxtag_all = 0;
  for (int i = 0; i < atom->nlocal; ++i) maxtag = MAX(maxtag, atom->tag[i]);
  MPI_Allreduce(&maxtag, &maxtag_all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  const double *lo = domain->sublo, *hi = domain->subhi;
  for (size_t k = 0; k < grains.size(); ++k) {
    double x[3] = {grains[k].x, grains[k].y, grains[k].z};
    bool upper_z = comm->myloc[2] == comm->procgrid[2] - 1;
    if (x[0] < lo[0] || x[0] >= hi[0] || x[1] < lo[1] || x[1] >= hi[1] || x[2] < lo[2] ||
        (x[2] >= hi[2] && !(upper_z && x[2] >= domain->boxhi[2])))
      continue;
    atom->avec->create_atom(t, x);
    int n = atom->nlocal - 1;
    atom->tag[n] = maxtag_all + static_cast<tagint>(k) + 1;
    atom->mask[n] = 1 | extra_groupbit;
    double r = 0.5 * grains[k].diameter;
    atom->radius[n] = r;
    atom->rmass[n] = 4.0 * MathConst::MY_PI / 3.0 * r * r * r * density;
    atom->v[n][0] = atom->v[n][1] = atom->v[n][2] = 0.0;
    if (bagnold) {
      // v_x(z) = V [1 - (1 - z/h)^(3/2)] on the loose fill, mapped onto [zlo, zhi].
      double zeta = std::clamp((x[2] - zlo) / (zhi - zlo), 0.0, 1.0);
      atom->v[n][0] = bagnold_speed_ * (1.0 - std::pow(1.0 - zeta, 1.5));
    }
    modify->create_attribute(n);
  }
  bigint added = grains.size();
  atom->natoms += added;
  if (maxtag_all + added >= MAXTAGINT) error->all(FLERR, "Fix chute/base: too many atom IDs");
  if (atom->map_style != Atom::MAP_NONE) {
    atom->map_init();
    atom->map_set();
  }
}

void FixChuteBase::setup(int vflag) {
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
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->type[i] == base_type_) lowest = std::min(lowest, atom->x[i][2]);
  MPI_Allreduce(&lowest, &base_lowest_, 1, MPI_DOUBLE, MPI_MIN, world);
  // Whatever the data file said, base grains belong to the base group and stand still.
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->type[i] == base_type_) {
      atom->mask[i] |= base_groupbit_;
      atom->v[i][0] = atom->v[i][1] = atom->v[i][2] = 0.0;
      atom->omega[i][0] = atom->omega[i][1] = atom->omega[i][2] = 0.0;
    }
  post_force(vflag);
}

void FixChuteBase::post_force(int /*vflag*/) {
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

void FixChuteBase::end_of_step() {
  if (update->ntimestep % nevery) return;
  Diagnostics d = measure();
  if (!d.finite) check_stability(NAN);
  diag_ = d;
  diag_step_ = update->ntimestep;
  below_base_max_ = std::max(below_base_max_, d.below_base);
  if (d.below_base > 0 && !leak_reported_ && comm->me == 0)
    error->warning(FLERR,
                   "Fix chute/base: {} flowing grains are below the lowest base grain at step {}: "
                   "the base leaks (contacts too soft for its gaps: raise kn, or seal it with a "
                   "smaller probe). fix chute/h5 notes it in the run file; fitcorr warns",
                   d.below_base, update->ntimestep);
  leak_reported_ = leak_reported_ || d.below_base > 0;
  monitor_->add({d.vx, d.ke});
  if (!stationarity_ && d.nflow > 0) {
    // the window is set by the first height seen (the pile's relaxation time grows as h^2)
    const double w = stationary_window_ > 0
                         ? stationary_window_
                         : chutecorr::stationarity_window_steps(d.height, update->dt);
    stationarity_ = std::make_unique<chutecorr::StationarityMonitor>(w, 3, stationary_limit_);
  }
  if (stationarity_) stationarity_->add(update->ntimestep, {d.height, d.vx, d.ke});
  watch_breathing(d.height);
}

// The breathing mode: a periodic dilation of the whole pile, seen in the flow height sampled with
// the flow-state monitor. Checked every eighth of a window once the window is full.
void FixChuteBase::watch_breathing(double height) {
  if (breathing_window_ <= 0) return;
  heights_.push_back(height);
  if (static_cast<int>(heights_.size()) > breathing_window_) heights_.pop_front();
  if (static_cast<int>(heights_.size()) < breathing_window_ ||
      ++breathing_countdown_ < std::max(1, breathing_window_ / 8))
    return;
  breathing_countdown_ = 0;
  std::vector<double> series(heights_.begin(), heights_.end());
  chutecorr::Oscillation o = chutecorr::find_oscillation(series, nevery * update->dt,
                                                         breathing_threshold_, 3, 1e-3 * diameter_);
  breathing_ = o;
  if (o.found && !breathing_reported_ && comm->me == 0)
    error->warning(FLERR,
                   "Fix chute/base: breathing mode at step {}: the flow height oscillates with "
                   "period {:.4g} tau0, amplitude {:.3g} d ({:.3g} x the spectral background); "
                   "it adds a common z motion to every layer (Baran et al. 2006, Sec. I)",
                   update->ntimestep, o.period, o.amplitude, o.significance);
  breathing_reported_ = breathing_reported_ || o.found;
}

double FixChuteBase::compute_vector(int n) {
  if (diag_step_ != update->ntimestep) {
    diag_ = measure();
    diag_step_ = update->ntimestep;
  }
  switch (n) {
    case 0:
      return diag_.height;
    case 1:
      return diag_.nflow;
    case 2:
      return diag_.vx;
    case 3:
      return diag_.froude;
    case 4:
      return diag_.ke;
    case 5: {
      double d = monitor_->drift_ke();
      return std::isnan(d) ? 0.0 : d;
    }
    case 6: {
      double d = monitor_->drift_vx();
      return std::isnan(d) ? 0.0 : d;
    }
    case 7:
      return static_cast<double>(monitor_->state());
    case 8:
      return breathing_.found ? breathing_.period : 0.0;
    case 9:
      return breathing_.found ? breathing_.amplitude : 0.0;
    case 10:
      return breathing_.significance;
    case 11:
      return diag_.below_base;
    case 12:
      return stationarity();
    case 13:  // elements 14..19: <v_x>, kinetic energy, h: drift per 1e6 steps, its error
    case 14:
    case 15:
    case 16:
    case 17:
    case 18: {
      static constexpr int kQuantity[3] = {1, 2, 0};  // the monitor holds h, <v_x>, ke
      return drift_per_million(kQuantity[(n - 13) / 2], (n - 13) % 2 == 1);
    }
    default:
      return 0.0;
  }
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

// The stationarity window goes into restart files, so a chunked run keeps its verdict; the
// flow-state and breathing windows start anew. Layout: count of the values that follow, the
// window in steps (0: none yet), then the samples (step, h, <v_x>, ke).
void FixChuteBase::write_restart(FILE *fp) {
  std::vector<double> buf{0.0, stationarity_ ? stationarity_->window_steps() : 0.0};
  if (stationarity_) {
    std::vector<double> flat = stationarity_->pack();
    buf.insert(buf.end(), flat.begin(), flat.end());
  }
  buf[0] = static_cast<double>(buf.size() - 1);
  if (comm->me == 0) {
    int size = static_cast<int>(buf.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(buf.data(), sizeof(double), buf.size(), fp);
  }
}

void FixChuteBase::restart(char *raw) {
  const double *buf = reinterpret_cast<const double *>(raw);
  const size_t n = static_cast<size_t>(buf[0]);
  if (n < 1 || !(buf[1] > 0)) return;
  const double w = stationary_window_ > 0 ? stationary_window_ : buf[1];
  stationarity_ = std::make_unique<chutecorr::StationarityMonitor>(w, 3, stationary_limit_);
  stationarity_->unpack(std::vector<double>(buf + 2, buf + 1 + n));
}
