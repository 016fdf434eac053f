#include "packing.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <string>

#include "keyword_args.h"
#include "overlap_grid.h"
#include "random.h"

namespace chutecorr {

namespace {

void check_plane(const PeriodicPlane &p, double diameter) {
  if (!(p.lx > 0) || !(p.ly > 0))
    throw PackingError("the periodic x-y plane must have positive size");
  if (p.lx < 3 * diameter || p.ly < 3 * diameter)
    throw PackingError("the periodic x and y lengths must be at least 3 grain diameters");
}

// Free space of a probe sphere's centre above, inside and below the base, on a voxel grid.
class ProbeVoxels {
 public:
  ProbeVoxels(const std::vector<Sphere> &base, const PeriodicPlane &plane, double probe,
              double spacing)
      : plane_(plane) {
    double zmin = base.empty() ? 0 : 1e300, zmax = base.empty() ? 0 : -1e300, dmax = 0;
    for (const Sphere &s : base) {
      zmin = std::min(zmin, s.z);
      zmax = std::max(zmax, s.z);
      dmax = std::max(dmax, s.diameter);
    }
    double reach = 0.5 * (probe + dmax);
    h_ = spacing > 0 ? spacing : probe / 20;
    nx_ = std::max(1, static_cast<int>(std::ceil(plane.lx / h_)));
    ny_ = std::max(1, static_cast<int>(std::ceil(plane.ly / h_)));
    hx_ = plane.lx / nx_;
    hy_ = plane.ly / ny_;
    z0_ = zmin - reach - 2 * h_;  // one free layer below and above everything
    // a base of grains far apart in z (a data file's grain at z = 1e6) needs a grid of its depth:
    // bounded as a double before any int or allocation (it aborted in std::length_error)
    const double layers = std::ceil((zmax + reach + 2 * h_ - z0_) / h_) + 1;
    if (!(static_cast<double>(nx_) * ny_ * layers <= kMaxProbeVoxels)) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "the base's grains span z from %g to %g: too deep to check its seal against "
                    "a probe of %g (%.3g voxels, limit %.0e)",
                    zmin, zmax, probe, static_cast<double>(nx_) * ny_ * layers, kMaxProbeVoxels);
      throw PackingError(buf);
    }
    nz_ = static_cast<int>(layers);
    blocked_.assign(static_cast<size_t>(nx_) * ny_ * nz_, 0);
    // Shrink each excluded ball by half a voxel diagonal: a passage narrower than the voxels
    // resolve is kept open, so a "sealed" verdict is never the grid's artefact.
    double slack = 0.5 * std::sqrt(hx_ * hx_ + hy_ * hy_ + h_ * h_);
    for (const Sphere &s : base) {
      double r = 0.5 * (probe + s.diameter) - slack;
      if (r <= 0) continue;
      int rx = static_cast<int>(std::ceil(r / hx_)), ry = static_cast<int>(std::ceil(r / hy_));
      int rz = static_cast<int>(std::ceil(r / h_));
      double sx = PeriodicPlane::wrap(s.x, plane.xlo, plane.lx) - plane.xlo;
      double sy = PeriodicPlane::wrap(s.y, plane.ylo, plane.ly) - plane.ylo;
      int cx = static_cast<int>(std::floor(sx / hx_)), cy = static_cast<int>(std::floor(sy / hy_));
      int cz = static_cast<int>(std::floor((s.z - z0_) / h_));
      for (int k = std::max(0, cz - rz); k <= std::min(nz_ - 1, cz + rz); ++k) {
        double dz = z0_ + (k + 0.5) * h_ - s.z;
        for (int j = cy - ry; j <= cy + ry; ++j) {
          double dy = (j + 0.5) * hy_ - sy;
          for (int i = cx - rx; i <= cx + rx; ++i) {
            double dx = (i + 0.5) * hx_ - sx;
            if (dx * dx + dy * dy + dz * dz < r * r)
              blocked_[index((i % nx_ + nx_) % nx_, (j % ny_ + ny_) % ny_, k)] = 1;
          }
        }
      }
    }
  }

  // Flood from the top layer; returns true if the bottom layer is reached. `reached` receives the
  // reachable voxels of the z level with the fewest of them (the narrowest part of the leak).
  bool leaks(std::vector<Sphere> *bottleneck) {
    std::vector<std::uint8_t> seen(blocked_.size(), 0);
    std::deque<int> queue;
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) {
        int v = index(i, j, nz_ - 1);
        if (!blocked_[v]) {
          seen[v] = 1;
          queue.push_back(v);
        }
      }
    bool leak = false;
    while (!queue.empty()) {
      int v = queue.front();
      queue.pop_front();
      int i = v % nx_, j = (v / nx_) % ny_, k = v / (nx_ * ny_);
      if (k == 0) leak = true;
      const int nb[6] = {index((i + 1) % nx_, j, k),      index((i + nx_ - 1) % nx_, j, k),
                         index(i, (j + 1) % ny_, k),      index(i, (j + ny_ - 1) % ny_, k),
                         k > 0 ? index(i, j, k - 1) : -1, k + 1 < nz_ ? index(i, j, k + 1) : -1};
      for (int w : nb)
        if (w >= 0 && !blocked_[w] && !seen[w]) {
          seen[w] = 1;
          queue.push_back(w);
        }
    }
    if (leak && bottleneck) {
      std::vector<long> per_level(nz_, 0);
      for (size_t v = 0; v < seen.size(); ++v)
        if (seen[v]) ++per_level[v / (nx_ * ny_)];
      // The few narrowest levels: a grain placed there closes the leak with the fewest grains.
      std::vector<int> levels(nz_);
      for (int k = 0; k < nz_; ++k) levels[k] = k;
      std::stable_sort(levels.begin(), levels.end(),
                       [&](int a, int b) { return per_level[a] < per_level[b]; });
      bottleneck->clear();
      for (int n = 0; n < std::min(nz_, 4); ++n) {
        int k = levels[n];
        for (int j = 0; j < ny_; ++j)
          for (int i = 0; i < nx_; ++i)
            if (seen[index(i, j, k)])
              bottleneck->push_back({plane_.xlo + (i + 0.5) * hx_, plane_.ylo + (j + 0.5) * hy_,
                                     z0_ + (k + 0.5) * h_, 0});
      }
    }
    return leak;
  }

 private:
  int index(int i, int j, int k) const { return (k * ny_ + j) * nx_ + i; }
  PeriodicPlane plane_;
  double h_, hx_, hy_, z0_;
  int nx_, ny_, nz_;
  std::vector<std::uint8_t> blocked_;
};

}  // namespace

bool base_has_hole(const std::vector<Sphere> &base, const PeriodicPlane &plane, double probe,
                   double spacing) {
  if (base.empty()) return true;
  ProbeVoxels voxels(base, plane, probe, spacing);
  return voxels.leaks(nullptr);
}

std::vector<Sphere> make_rough_base(const BaseSpec &spec) {
  check_plane(spec.plane, spec.diameter);
  if (!(spec.diameter > 0)) throw PackingError("base grain diameter must be positive");
  if (!(spec.thickness >= 0)) throw PackingError("base thickness must not be negative");
  if (!(spec.coverage > 0)) throw PackingError("base coverage must be positive");
  if (!(spec.probe > 0)) throw PackingError("probe diameter must be positive");
  const PeriodicPlane &p = spec.plane;
  const double zlo = spec.ztop - spec.thickness;
  Random rng(spec.seed);
  OverlapGrid grid(p, zlo - 2 * spec.diameter, spec.ztop + spec.diameter, spec.diameter);
  auto try_place = [&](double x, double y, double z) {
    Sphere s{PeriodicPlane::wrap(x, p.xlo, p.lx), PeriodicPlane::wrap(y, p.ylo, p.ly), z,
             spec.diameter};
    if (grid.overlaps(s)) return false;
    grid.insert(s);
    return true;
  };

  // 1. Random sequential addition up to the target coverage.
  const long target = std::lround(spec.coverage * p.area());
  // no grain to start from: the probe grid spanned z from 1e300 down (std::length_error, abort)
  if (target < 1)
    throw PackingError("base coverage " + KeywordArgs::show(spec.coverage) +
                       " per unit area gives no base grain on this base of area " +
                       KeywordArgs::show(p.area()) + ": raise bcover to at least " +
                       KeywordArgs::show(0.5 / p.area()));
  const long max_attempts = 5000 * std::max(1L, target);
  long attempts = 0;
  while (static_cast<long>(grid.spheres().size()) < target && attempts < max_attempts) {
    ++attempts;
    try_place(rng.uniform(p.xlo, p.xlo + p.lx), rng.uniform(p.ylo, p.ylo + p.ly),
              rng.uniform(zlo, spec.ztop));
  }
  if (static_cast<long>(grid.spheres().size()) < target)
    throw PackingError("base coverage " + KeywordArgs::show(spec.coverage) +
                       " per unit area does not fit in a slab of thickness " +
                       KeywordArgs::show(spec.thickness) + " (placed " +
                       std::to_string(grid.spheres().size()) + " of " + std::to_string(target) +
                       "): lower bcover or raise bthick");

  // 2. Seal: while a probe sphere can pass, add grains at the narrowest part of the leak.
  for (int round = 0; round < 1000; ++round) {
    ProbeVoxels voxels(grid.spheres(), p, spec.probe, 0);
    std::vector<Sphere> leak;
    if (!voxels.leaks(&leak)) return grid.spheres();
    // A grain whose centre lies within reach of a leak voxel excludes that voxel. Sealing grains
    // may sit up to one diameter below the slab, where a passage opens out.
    const double reach = 0.5 * (spec.probe + spec.diameter);
    int added = 0;
    for (int tries = 0; tries < 2000 && added < 4; ++tries) {
      const Sphere &v = leak[static_cast<size_t>(rng.uniform() * leak.size())];
      double ux, uy, uz, r2;
      do {
        ux = rng.uniform(-1, 1), uy = rng.uniform(-1, 1), uz = rng.uniform(-1, 1);
        r2 = ux * ux + uy * uy + uz * uz;
      } while (r2 > 1);
      double z = v.z + reach * uz;
      if (z < zlo - spec.diameter || z > spec.ztop) continue;
      if (try_place(v.x + reach * ux, v.y + reach * uy, z)) ++added;
    }
    if (added == 0) break;
  }
  throw PackingError("could not seal the base against a probe of diameter " +
                     KeywordArgs::show(spec.probe) + ": raise bcover or lower bthick");
}

std::vector<Sphere> fill_grains(const FillSpec &spec, const std::vector<Sphere> &obstacles) {
  check_plane(spec.plane, spec.diameter);
  if (!(spec.diameter > 0)) throw PackingError("grain diameter must be positive");
  if (spec.count < 0) throw PackingError("number of grains must not be negative");
  if (!(spec.zhi > spec.zlo)) throw PackingError("fill region is empty: zhi <= zlo");
  const PeriodicPlane &p = spec.plane;
  double dmax = spec.diameter;
  double zmin = spec.zlo, zmax = spec.zhi;
  for (const Sphere &s : obstacles) {
    dmax = std::max(dmax, s.diameter);
    zmin = std::min(zmin, s.z);
    zmax = std::max(zmax, s.z);
  }
  OverlapGrid grid(p, zmin - dmax, zmax + dmax, dmax);
  for (const Sphere &s : obstacles) grid.insert(s);
  Random rng(spec.seed);
  std::vector<Sphere> placed;
  placed.reserve(spec.count);
  for (long n = 0; n < spec.count; ++n) {
    bool ok = false;
    for (long a = 0; a < spec.max_attempts_per_grain && !ok; ++a) {
      Sphere s{rng.uniform(p.xlo, p.xlo + p.lx), rng.uniform(p.ylo, p.ylo + p.ly),
               rng.uniform(spec.zlo, spec.zhi), spec.diameter};
      if (!grid.overlaps(s)) {
        grid.insert(s);
        placed.push_back(s);
        ok = true;
      }
    }
    if (!ok)
      throw PackingError("only " + std::to_string(n) + " of " + std::to_string(spec.count) +
                         " grains fit without overlap between z = " + KeywordArgs::show(spec.zlo) +
                         " and " + KeywordArgs::show(spec.zhi) +
                         ": make the box taller or ask for fewer grains");
  }
  return placed;
}

long count_overlaps_brute_force(const std::vector<Sphere> &s, const PeriodicPlane &plane,
                                double tolerance) {
  long n = 0;
  for (size_t i = 0; i < s.size(); ++i)
    for (size_t j = i + 1; j < s.size(); ++j) {
      double dx = plane.dx(s[i].x, s[j].x), dy = plane.dy(s[i].y, s[j].y), dz = s[i].z - s[j].z;
      double c = 0.5 * (s[i].diameter + s[j].diameter) - tolerance;
      if (dx * dx + dy * dy + dz * dz < c * c) ++n;
    }
  return n;
}

namespace {
double positive_value(const KeywordArgs &a) {
  const double v = a.number(1);
  if (!(v > 0))
    KeywordArgs::fail(std::string(a.keyword()) + " must be positive and finite, got " + a.text(1));
  return v;
}
}  // namespace

void GeneratedBaseOptions::resolve(double d) {
  if (diameter < 0) diameter = d;
  if (thickness < 0) thickness = d;
  if (coverage < 0) coverage = 1.0 / (d * d);
  if (probe < 0) probe = 0.9 * d;
}

bool GeneratedBaseOptions::parse_keyword(KeywordArgs &a) {
  if (a.is("bdiameter", 1)) {
    diameter = positive_value(a);
  } else if (a.is("bthick", 1)) {
    thickness = a.number(1);
    if (thickness < 0) a.fail("bthick must not be negative");
  } else if (a.is("bcover", 1)) {
    coverage = positive_value(a);
  } else if (a.is("probe", 1)) {
    probe = positive_value(a);
  } else {
    return false;
  }
  return true;
}

bool FillOptions::parse_keyword(KeywordArgs &a) {
  if (a.is("fill", 1)) {
    count = a.integer(1);
    if (count < 0 || count > kMaxGrains)
      a.fail("fill must be in 0.." + std::to_string(kMaxGrains) + ", got " + a.text(1));
  } else if (a.is("count", 1)) {
    counts_base = a.choice(1, {"flowing", "all"}) == 1;
  } else if (a.is("height", 1)) {
    height = positive_value(a);
  } else if (a.is("packing", 1)) {
    const std::string message = std::string("packing must be in (0, 0.75), got ") + a.text(1);
    packing = a.number_or(1, message);
    if (!(packing > 0.0 && packing < 0.75)) a.fail(message);
  } else if (a.is("bagnold", 1)) {
    bagnold = a.number(1);
    if (bagnold < 0.0) a.fail("bagnold must not be negative");
  } else {
    return false;
  }
  return true;
}

void FillOptions::resolve(double area, double grain_volume) {
  if (height <= 0) return;
  if (count >= 0) KeywordArgs::fail("use either fill or height, not both");
  const double n = height * area * packing / grain_volume;
  if (!(n <= kMaxGrains)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "height %g means %.3g grains, more than %lld", height, n,
                  kMaxGrains);
    KeywordArgs::fail(buf);
  }
  count = std::llround(n);
  // a pile of no grain (packing 1e-9) was made without a word
  if (count < 1) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "height %g at packing %g means %.3g grains: no flowing grain",
                  height, packing, n);
    KeywordArgs::fail(buf);
  }
}

}  // namespace chutecorr
