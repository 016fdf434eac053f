#include "overlap_grid.h"

#include <algorithm>
#include <cmath>

namespace chutecorr {

namespace {
// Cells one diameter wide along an axis, at most `most` (and at least 1), counted as a double
// before the int: a box 10^9 d tall asked for 3.6e10 cells (std::bad_alloc, an abort inside
// LAMMPS), and 2^31 of them overflowed the int. Cells wider than a diameter only cost time.
int cells_along(double length, double diameter, double most) {
  return static_cast<int>(std::clamp(std::floor(length / diameter), 1.0, std::max(1.0, most)));
}
}  // namespace

OverlapGrid::OverlapGrid(const PeriodicPlane &plane, double zlo, double zhi, double max_diameter)
    : plane_(plane), zlo_(zlo) {
  nx_ = cells_along(plane.lx, max_diameter, std::sqrt(kMaxCells));
  ny_ = cells_along(plane.ly, max_diameter, std::sqrt(kMaxCells));
  nz_ = cells_along(zhi - zlo, max_diameter, kMaxCells / (static_cast<double>(nx_) * ny_));
  cx_ = plane.lx / nx_;
  cy_ = plane.ly / ny_;
  cz_ = (zhi - zlo) / nz_;
  cells_.resize(static_cast<size_t>(nx_) * ny_ * nz_);
}

void OverlapGrid::cell_of(const Sphere &s, int &ix, int &iy, int &iz) const {
  double x = PeriodicPlane::wrap(s.x, plane_.xlo, plane_.lx) - plane_.xlo;
  double y = PeriodicPlane::wrap(s.y, plane_.ylo, plane_.ly) - plane_.ylo;
  ix = std::min(nx_ - 1, static_cast<int>(x / cx_));
  iy = std::min(ny_ - 1, static_cast<int>(y / cy_));
  iz = std::clamp(static_cast<int>(std::floor((s.z - zlo_) / cz_)), 0, nz_ - 1);
}

bool OverlapGrid::overlaps(const Sphere &s) const {
  int ix, iy, iz;
  cell_of(s, ix, iy, iz);
  // With fewer than three cells along an axis the neighbour offsets would visit a cell twice;
  // that is harmless for a yes/no query.
  for (int oz = -1; oz <= 1; ++oz) {
    int jz = iz + oz;
    if (jz < 0 || jz >= nz_) continue;
    for (int oy = -1; oy <= 1; ++oy) {
      int jy = (iy + oy + ny_) % ny_;
      for (int ox = -1; ox <= 1; ++ox) {
        int jx = (ix + ox + nx_) % nx_;
        for (int k : cells_[cell_index(jx, jy, jz)]) {
          const Sphere &o = spheres_[k];
          double dx = plane_.dx(s.x, o.x), dy = plane_.dy(s.y, o.y), dz = s.z - o.z;
          double contact = 0.5 * (s.diameter + o.diameter);
          if (dx * dx + dy * dy + dz * dz < contact * contact) return true;
        }
      }
    }
  }
  return false;
}

void OverlapGrid::insert(const Sphere &s) {
  int ix, iy, iz;
  cell_of(s, ix, iy, iz);
  cells_[cell_index(ix, iy, iz)].push_back(static_cast<int>(spheres_.size()));
  spheres_.push_back(s);
}

}  // namespace chutecorr
