// fix chute/base: its keywords, each checked and bounded where it is read.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix_chute_base.h"
#include "group.h"
#include "keyword_args.h"
#include "math_const.h"
#include "update.h"
#include "utils.h"

using namespace LAMMPS_NS;

namespace {
// Bounds on size-like arguments, checked before anything is allocated.
constexpr double kMaxBoxInDiameters = 1e4;  // box edge / grain diameter
constexpr double kMaxBaseThickness = 10.0;  // bthick, in diameters: the base is a thin substrate
constexpr double kMaxCoverage = 4.0;        // bcover x d^2 (a dense monolayer is ~1.15)
}  // namespace

void FixChuteBase::parse(int narg, char **arg) {
  try {
    parse_keywords(narg, arg);
  } catch (const chutecorr::ArgumentError &e) {
    error->all(FLERR, "Fix chute/base: {}", e.what());
  }
}

// The keywords of the scene itself here; those of its models (the generated base, the base file,
// the fill, the three monitors) are read by the models (core/*.h, parse_keyword).
void FixChuteBase::parse_keywords(int narg, char **arg) {
  theta_deg_ = chutecorr::KeywordArgs::number_of(arg[3], "theta");
  if (!(theta_deg_ >= 0.0 && theta_deg_ < 90.0))
    chutecorr::KeywordArgs::fail(std::string("theta must be in [0, 90) degrees, got ") + arg[3]);
  chutecorr::KeywordArgs a(narg, arg, 4);
  auto positive = [&a]() {
    const double v = a.number(1);
    if (!(v > 0.0))
      a.fail(std::string(a.keyword()) + " must be positive and finite, got " + a.text(1));
    return v;
  };
  auto atom_type = [&a, this]() {
    const long long t = a.integer(1);
    if (t < 1 || t > atom->ntypes)
      a.fail(std::string(a.keyword()) + " " + a.text(1) + " is not an atom type (1.." +
             std::to_string(atom->ntypes) + ")");
    return static_cast<int>(t);
  };
  while (a.next()) {
    if (generated_.parse_keyword(a) || base_file_.parse_keyword(a) || fill_.parse_keyword(a) ||
        steady_.parse_keyword(a) || stationary_.parse_keyword(a) ||
        breathing_options_.parse_keyword(a))
      continue;
    if (a.is("g", 1)) {
      g_ = positive();
    } else if (a.is("type", 1)) {
      flow_type_ = atom_type();
    } else if (a.is("btype", 1)) {
      base_type_ = atom_type();
    } else if (a.is("diameter", 1)) {
      diameter_ = positive();
    } else if (a.is("density", 1)) {
      density_ = positive();
    } else if (a.is("zbase", 1)) {
      zbase_ = a.number(1);
    } else if (a.is("seed", 1)) {
      const long long s = a.integer(1);
      if (s <= 0 || s > std::numeric_limits<int>::max())
        a.fail("seed must be a positive integer (at most 2147483647)");
      seed_ = static_cast<int>(s);
    } else if (a.is("bgroup", 1)) {
      base_group_ = a.text(1);
      // LAMMPS makes the group, and the internal fix freeze of it, by this name: 'a b' ended in
      // "Could not find fix group ID"
      if (!utils::is_id(base_group_))
        a.fail("bgroup must be a group ID (letters, digits and _), got '" + base_group_ + "'");
      // the base group gets every grain of btype; a group that holds others would freeze them
      if (base_group_ == "all" || base_group_ == group->names[igroup])
        a.fail("bgroup " + base_group_ +
               " is the fix's own group or all; name a group of its own for the base");
    } else if (a.is("vunstable", 1)) {
      unstable_speed_ = positive();
    } else if (a.is("vstop", 1)) {
      stop_speed_ = positive();
    } else {
      a.unknown();
    }
  }
  // g 1, diameter 1, density 6/pi: in units si they were g = 1 m/s^2 and a grain of 1 m
  a.require_unless_lj(update->unit_style, {{"g"}, {"diameter"}, {"density"}});
  nevery = steady_.every;
  check_combinations();
}

// What no single keyword decides: exclusive keywords, defaults from the grain diameter, and the
// bounds of the work the values imply, checked before anything is allocated.
void FixChuteBase::check_combinations() {
  using chutecorr::KeywordArgs;
  if (flow_type_ == base_type_) KeywordArgs::fail("type and btype must differ");
  if (base_file_.tile_lx > 0 && !base_file_.given())
    KeywordArgs::fail("btile needs bfile (the tile is cut from that file)");
  if (base_file_.given() && generated_.any_given())
    KeywordArgs::fail(
        "bfile takes the base as it is in the file; bthick, bcover and bdiameter "
        "describe a generated base and cannot be combined with it");
  generated_.resolve(diameter_);
  if (stop_speed_ < 0) stop_speed_ = 0.01 * std::sqrt(g_ * diameter_);
  const double box_edge = std::max(domain->xprd, domain->yprd);
  for (auto [value, kw] :
       {std::pair<double, const char *>{diameter_, "diameter"}, {generated_.diameter, "bdiameter"}})
    if (box_edge / value > kMaxBoxInDiameters)
      KeywordArgs::fail(fmt::format("{} {} is below 1/{:.0f} of the box edge {}", kw, value,
                                    kMaxBoxInDiameters, box_edge));
  if (generated_.thickness > kMaxBaseThickness * generated_.diameter)
    KeywordArgs::fail(fmt::format("bthick {} exceeds {} base-grain diameters", generated_.thickness,
                                  kMaxBaseThickness));
  if (generated_.coverage * generated_.diameter * generated_.diameter > kMaxCoverage)
    KeywordArgs::fail(fmt::format("bcover {} exceeds {} grains per bdiameter^2",
                                  generated_.coverage, kMaxCoverage));
  {
    // the sealing check's voxels (spacing probe/20) over the plane and the base's depth
    const double probe = generated_.probe, h = probe / 20.0;
    const double depth = generated_.thickness + 2 * generated_.diameter + probe;
    const double voxels = (domain->xprd / h) * (domain->yprd / h) * (depth / h);
    if (probe > 2 * generated_.diameter || voxels > chutecorr::kMaxProbeVoxels)
      KeywordArgs::fail(fmt::format(
          "probe {} needs {:.3g} voxels to check the base's seal (limit {:.0g}); probe must lie "
          "in ({:.3g}, {}] for this box",
          probe, voxels, chutecorr::kMaxProbeVoxels,
          probe * std::cbrt(voxels / chutecorr::kMaxProbeVoxels), 2 * generated_.diameter));
  }
  if (stationary_.window / nevery > chutecorr::kMaxStationaritySamples)
    KeywordArgs::fail(fmt::format(
        "stationary: a window of {:.4g} steps sampled every {} steps (keyword steady) keeps "
        "{:.3g} samples, more than {:.0e}: a shorter window or a larger steady N",
        stationary_.window, nevery, stationary_.window / nevery,
        chutecorr::kMaxStationaritySamples));
  const double fewest_steps = (chutecorr::kMinStationaritySamples - 1.0) * nevery;
  if (stationary_.window > 0 && stationary_.window < fewest_steps)
    KeywordArgs::fail(fmt::format(
        "stationary: a window of {:.4g} steps sampled every {} steps (keyword steady) never "
        "holds the {} samples the verdict needs: a window of at least {:.0f} steps, or a "
        "smaller steady N",
        stationary_.window, nevery, chutecorr::kMinStationaritySamples, fewest_steps));
  fill_.resolve(domain->xprd * domain->yprd,
                MathConst::MY_PI / 6.0 * diameter_ * diameter_ * diameter_);
}
