// A rough base read from a LAMMPS data file (atom_style sphere) and tiled periodically over the
// chute's plane, in the file's own z frame. This is how a scene gets the authors' base: the frozen
// type-2 grains of LAMMPS's bench/data.chute, from the paper's group (docs/validation.md, the
// pre-registration). LAMMPS-free: fix chute/base reads and checks it identically on every rank.
#pragma once
#include <istream>
#include <string>
#include <vector>

#include "geometry.h"
#include "packing.h"

namespace chutecorr {

// The grains of one atom type in a data file, and the file's box.
struct DataFileGrains {
  double xlo = 0, xhi = 0, ylo = 0, yhi = 0, zlo = 0, zhi = 0;
  long atoms_in_file = 0;
  std::vector<Sphere> grains;  // of the requested type, coordinates as written
};

// Reads the header box and the "Atoms" section (sphere columns: id type diameter density x y z
// [ix iy iz]). Throws PackingError naming the problem: no box, no Atoms section, a section styled
// other than sphere, a malformed line, more than `max_grains` grains of the type, none at all.
DataFileGrains read_data_file_grains(std::istream &in, int type, long max_grains);
DataFileGrains read_data_file_grains(const std::string &path, int type, long max_grains);

struct BaseTileSpec {
  PeriodicPlane plane;  // the chute's plane, which the tile must cover a whole number of times
  double tile_lx = 0, tile_ly = 0;  // the period of the file's base; <= 0: the file's box
  double max_overlap = 0.05;        // deepest overlap between two tiled grains (in d) allowed
  long max_grains = 10000000;       // tiled grains allowed (bounds the allocation)
};

// The file's grains with x in [xlo, xlo + tile_lx) and y in [ylo, ylo + tile_ly) (coordinates
// wrapped by the file's box first), repeated over the plane; z unchanged. Throws PackingError if
// the plane is not a whole number of tiles, if the file's grains do not repeat with the tile's
// period (a seam would open or overlap), if tiled grains overlap deeper than max_overlap, or if
// the result would exceed max_grains.
std::vector<Sphere> tile_base(const DataFileGrains &file, const BaseTileSpec &spec);

// fix chute/base's "bfile FILE TYPE" (FILE NULL: no file, the generated base) and "btile Lx Ly"
// (0 0: the file's box is the tile).
struct BaseFileOptions {
  std::string path;  // empty: no file
  int type = 0;
  double tile_lx = -1, tile_ly = -1;  // -1: btile not given
  bool given() const { return !path.empty(); }
  // true if the current keyword was bfile or btile (then read and checked)
  bool parse_keyword(class KeywordArgs &a);
};

}  // namespace chutecorr
