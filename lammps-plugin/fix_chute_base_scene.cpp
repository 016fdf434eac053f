// fix chute/base: the scene it creates (the base, generated or from a data file, and the fill).
#include <algorithm>
#include <cmath>

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "core/base_file.h"
#include "core/keyword_args.h"
#include "core/packing.h"
#include "domain.h"
#include "error.h"
#include "fix_chute_base.h"
#include "math_const.h"
#include "modify.h"
#include "mpi_gather.h"
#include "utils.h"

using namespace LAMMPS_NS;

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
  bool make_fill = fill_.count > 0 && count_type(flow_type_) == 0;
  if ((make_base || make_fill) && seed_ < 0)
    error->all(FLERR, "Fix chute/base: keyword seed is required to create the {}",
               make_base ? "base" : "flowing grains");
  try {
    if (make_base) {
      chutecorr::BaseSpec spec;
      spec.plane = plane;
      spec.ztop = zbase_;
      spec.thickness = generated_.thickness;
      spec.diameter = generated_.diameter;
      spec.coverage = generated_.coverage;
      spec.probe = generated_.probe;
      spec.seed = static_cast<std::uint64_t>(seed_);
      if (base_file_.given()) {
        base = read_base_file(plane);
      } else {
        base = chutecorr::make_rough_base(spec);
        check_base_in_box(base, zbase_);
      }
      insert_local(base, base_type_, base_groupbit_, density_, false, 0, 0);
      if (comm->me == 0)
        utils::logmesg(lmp,
                       "Fix chute/base: created {} base grains ({:.3f} per unit area){}, sealed "
                       "against a probe of diameter {}\n",
                       base.size(), base.size() / plane.area(),
                       !base_file_.given() ? "" : " from " + base_file_.path, generated_.probe);
    } else {
      // From a data or restart file: the base grains are there; make them the base group.
      for (int i = 0; i < atom->nlocal; ++i)
        if (atom->type[i] == base_type_) atom->mask[i] |= base_groupbit_;
      if (make_fill) base = gather_type(base_type_);
    }
    if (make_fill && fill_.counts_base) {
      // "9089 spheres in the system" may count the base too (docs/validation.md, (f))
      bigint flowing = fill_.count - static_cast<bigint>(base.size());
      if (flowing <= 0)
        error->all(FLERR,
                   "Fix chute/base: fill {} with count all leaves no flowing grains over "
                   "{} base grains",
                   fill_.count, base.size());
      if (comm->me == 0)
        utils::logmesg(lmp,
                       "Fix chute/base: fill {} counts the {} base grains: {} flowing grains\n",
                       fill_.count, base.size(), flowing);
      fill_.count = flowing;
    }
    if (make_fill) {
      chutecorr::FillSpec spec;
      spec.plane = plane;
      // above the highest base centre: a file's base may stand above its frame's z = 0
      double base_top = zbase_;
      for (const auto &g : base) base_top = std::max(base_top, g.z);
      spec.zlo = base_top + 0.5 * diameter_;
      spec.zhi = domain->boxhi[2] - 0.5 * diameter_;
      spec.count = fill_.count;
      spec.diameter = diameter_;
      spec.seed = static_cast<std::uint64_t>(seed_) * 7919u + 17u;
      const double grain_volume = MathConst::MY_PI / 6.0 * diameter_ * diameter_ * diameter_;
      double needed = zbase_ + 0.5 * diameter_ + fill_.count * grain_volume / (0.3 * plane.area());
      if (spec.zhi <= spec.zlo ||
          fill_.count * grain_volume / (plane.area() * (spec.zhi - spec.zlo)) > 0.3)
        error->all(FLERR,
                   "Fix chute/base: {} grains need a box up to z = {:.4g} for a loose random "
                   "fill (volume fraction 0.3); box zhi is {}",
                   fill_.count, needed + 0.5 * diameter_, domain->boxhi[2]);
      auto grains = chutecorr::fill_grains(spec, base);
      insert_local(grains, flow_type_, groupbit, density_, fill_.bagnold > 0, spec.zlo, spec.zhi);
      if (comm->me == 0)
        utils::logmesg(lmp,
                       "Fix chute/base: created {} flowing grains between z = {:.4g} and {:.4g}\n",
                       grains.size(), spec.zlo, spec.zhi);
    }
  } catch (const chutecorr::PackingError &e) {
    error->all(FLERR, "Fix chute/base: {}", e.what());
  }
}

// The base in the box's z range: a grain outside it is lost by LAMMPS (and one far outside made
// the seal check's grid that deep). `lowest` starts at the zero of heights, which the fill needs
// room below too.
void FixChuteBase::check_base_in_box(const std::vector<chutecorr::Sphere> &base, double lowest,
                                     const std::string &of) const {
  double highest = -INFINITY;
  for (const chutecorr::Sphere &s : base) {
    lowest = std::min(lowest, s.z - 0.5 * s.diameter);
    highest = std::max(highest, s.z + 0.5 * s.diameter);
  }
  if (lowest < domain->boxlo[2])
    error->all(FLERR,
               "Fix chute/base: the base{} reaches down to z = {:.4g}; box zlo {} is too high", of,
               lowest, domain->boxlo[2]);
  if (highest > domain->boxhi[2])
    error->all(FLERR, "Fix chute/base: the base{} reaches up to z = {:.4g}, above the box (zhi {})",
               of, highest, domain->boxhi[2]);
}

// The base of a data file (bfile), tiled over the box in the file's z frame, refused unless a
// probe grain cannot pass it: the same sealing criterion as a generated base.
std::vector<chutecorr::Sphere> FixChuteBase::read_base_file(
    const chutecorr::PeriodicPlane &plane) const {
  constexpr long kMaxBaseGrains = 10000000;
  chutecorr::DataFileGrains file =
      chutecorr::read_data_file_grains(base_file_.path, base_file_.type, kMaxBaseGrains);
  chutecorr::BaseTileSpec spec;
  spec.plane = plane;
  spec.tile_lx = base_file_.tile_lx;
  spec.tile_ly = base_file_.tile_ly;
  spec.max_grains = kMaxBaseGrains;
  std::vector<chutecorr::Sphere> base = chutecorr::tile_base(file, spec);
  // before the seal check: a grain far outside the box made its grid that deep
  check_base_in_box(base, zbase_, " of " + base_file_.path);
  if (chutecorr::base_has_hole(base, plane, generated_.probe))
    throw chutecorr::PackingError("the base of " + base_file_.path + " lets a probe of diameter " +
                                  chutecorr::KeywordArgs::show(generated_.probe) +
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
      atom->v[n][0] = fill_.bagnold * (1.0 - std::pow(1.0 - zeta, 1.5));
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
