// Generators for the chute scene: the rough base and the random fill of flowing grains.
// LAMMPS-free; the fix chute/base calls them identically on every rank and keeps its own part.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "geometry.h"

namespace chutecorr {

// Why a scene cannot be made; the message names the parameter to change.
struct PackingError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct BaseSpec {
  PeriodicPlane plane;
  double ztop = 0;        // highest base-grain centre; the base fills [ztop - thickness, ztop]
  double thickness = 1;   // spread of base-grain centres in z
  double diameter = 1;    // base-grain diameter
  double coverage = 1.0;  // target base grains per unit area (random sequential addition)
  double probe = 0.9;     // diameter of the probe sphere that must not pass through the base
  std::uint64_t seed = 1;
};

// Random, non-overlapping base grains with centres in a slab, then more grains added where a
// probe sphere could still pass, until none can. Throws PackingError if it cannot be sealed.
std::vector<Sphere> make_rough_base(const BaseSpec &spec);

// The seal check's voxel grid (spacing probe/20 over the plane and the base's depth) is bounded:
// 2e8 voxels of a byte each.
constexpr double kMaxProbeVoxels = 2.0e8;

// True if a rigid sphere of diameter `probe` can move from above the base to below it without
// overlapping a base grain (flood fill of the free space of its centre on a voxel grid).
// The test errs on the side of finding holes: voxels count as free up to half a voxel diagonal
// inside the excluded zone. `spacing` <= 0 picks probe/20.
bool base_has_hole(const std::vector<Sphere> &base, const PeriodicPlane &plane, double probe,
                   double spacing = 0);

struct FillSpec {
  PeriodicPlane plane;
  double zlo = 0, zhi = 1;  // range of centres of the flowing grains
  long count = 0;
  double diameter = 1;
  std::uint64_t seed = 2;
  long max_attempts_per_grain = 2000;
};

// Random sequential addition of `count` grains that overlap neither each other nor `obstacles`.
// Throws PackingError naming how many fitted when the region is too small.
std::vector<Sphere> fill_grains(const FillSpec &spec, const std::vector<Sphere> &obstacles);

// Number of overlapping pairs (periodic in x and y), by brute force: for tests and checks.
long count_overlaps_brute_force(const std::vector<Sphere> &spheres, const PeriodicPlane &plane,
                                double tolerance = 1e-12);

// fix chute/base's keywords for the generated base: bdiameter, bthick, bcover, probe (-1: not
// given; resolve() puts in the defaults of a grain diameter d).
struct GeneratedBaseOptions {
  double diameter = -1, thickness = -1, coverage = -1, probe = -1;
  bool any_given() const { return thickness >= 0 || coverage > 0 || diameter > 0; }
  void resolve(double d);  // bdiameter d, bthick d, bcover 1/d^2, probe 0.9 d
  bool parse_keyword(class KeywordArgs &a);
};

// fix chute/base's keywords for the flowing grains: fill N or height H (with packing), count
// flowing|all, bagnold v.
struct FillOptions {
  static constexpr long long kMaxGrains = 100000000;  // fill: 10^8 grains
  long long count = -1;                               // -1: not given
  bool counts_base = false;                           // count all: N includes the base grains
  double height = -1, packing = 0.595;
  double bagnold = 0;  // surface speed of the Bagnold start (0: at rest)
  bool parse_keyword(class KeywordArgs &a);
  // height H: the count that fills H over `area` at the packing (bounded by kMaxGrains)
  void resolve(double area, double grain_volume);
};

}  // namespace chutecorr
