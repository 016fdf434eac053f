// Cell list for "does this new sphere overlap any placed sphere?" queries in a box that is
// periodic in x and y and open in z. Cells are at least one largest diameter wide, so only the
// 27 neighbouring cells need checking. At most kMaxCells cells (a tall or wide box gets wider
// cells: the same answers, more spheres per cell).
#pragma once
#include <vector>

#include "geometry.h"

namespace chutecorr {

class OverlapGrid {
 public:
  static constexpr double kMaxCells = 1 << 22;  // 4.2e6 cell lists, ~100 MB empty
  OverlapGrid(const PeriodicPlane &plane, double zlo, double zhi, double max_diameter);
  bool overlaps(const Sphere &s) const;
  void insert(const Sphere &s);
  const std::vector<Sphere> &spheres() const { return spheres_; }

 private:
  int cell_index(int ix, int iy, int iz) const { return (iz * ny_ + iy) * nx_ + ix; }
  void cell_of(const Sphere &s, int &ix, int &iy, int &iz) const;

  PeriodicPlane plane_;
  double zlo_, cz_;
  double cx_, cy_;
  int nx_, ny_, nz_;
  std::vector<std::vector<int>> cells_;
  std::vector<Sphere> spheres_;
};

}  // namespace chutecorr
