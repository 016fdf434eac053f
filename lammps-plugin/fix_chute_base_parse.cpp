// fix chute/base: its keywords, each checked and bounded where it is read.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix_chute_base.h"
#include "group.h"
#include "math_const.h"
#include "utils.h"

using namespace LAMMPS_NS;

namespace {
// Bounds on size-like arguments, checked before anything is allocated.
constexpr bigint kMaxGrains = 100000000;    // fill: 10^8 grains
constexpr double kMaxBoxInDiameters = 1e4;  // box edge / grain diameter
constexpr double kMaxBaseThickness = 10.0;  // bthick, in diameters: the base is a thin substrate
constexpr double kMaxCoverage = 4.0;        // bcover x d^2 (a dense monolayer is ~1.15)
constexpr double kMaxProbeVoxels = 2.0e8;   // the sealing check's voxel grid
}  // namespace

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
          (breathing_window_ < 32 || breathing_window_ > 65536 || !(breathing_threshold_ > 1.0) ||
           !std::isfinite(breathing_threshold_)))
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
  for (auto [value, kw] :
       {std::pair<double, const char *>{diameter_, "diameter"}, {base_diameter_, "bdiameter"}})
    if (box_edge / value > kMaxBoxInDiameters)
      error->all(FLERR, "Fix chute/base: {} {} is below 1/{:.0f} of the box edge {}", kw, value,
                 kMaxBoxInDiameters, box_edge);
  if (base_thickness_ > kMaxBaseThickness * base_diameter_)
    error->all(FLERR, "Fix chute/base: bthick {} exceeds {} base-grain diameters", base_thickness_,
               kMaxBaseThickness);
  if (base_coverage_ * base_diameter_ * base_diameter_ > kMaxCoverage)
    error->all(FLERR, "Fix chute/base: bcover {} exceeds {} grains per bdiameter^2", base_coverage_,
               kMaxCoverage);
  {
    // the sealing check's voxels (spacing probe/20) over the plane and the base's depth
    const double h = probe_ / 20.0;
    const double depth = base_thickness_ + 2 * base_diameter_ + probe_;
    const double voxels = (domain->xprd / h) * (domain->yprd / h) * (depth / h);
    if (probe_ > 2 * base_diameter_ || voxels > kMaxProbeVoxels)
      error->all(FLERR,
                 "Fix chute/base: probe {} needs {:.3g} voxels to check the base's seal (limit "
                 "{:.0g}); probe must lie in ({:.3g}, {}] for this box",
                 probe_, voxels, kMaxProbeVoxels, probe_ * std::cbrt(voxels / kMaxProbeVoxels),
                 2 * base_diameter_);
  }
  if (fill_height_ > 0) {
    const double grain_volume = MathConst::MY_PI / 6.0 * diameter_ * diameter_ * diameter_;
    const double count = fill_height_ * domain->xprd * domain->yprd * packing_ / grain_volume;
    if (!(count <= kMaxGrains))
      error->all(FLERR, "Fix chute/base: height {} means {:.3g} grains, more than {}", fill_height_,
                 count, kMaxGrains);
    fill_count_ = static_cast<bigint>(std::llround(count));
  }
}
