#include "base_file.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "file_kind.h"
#include "keyword_args.h"
#include "number_word.h"

namespace chutecorr {

namespace {

std::string trimmed(const std::string &s) {
  size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

// Section names of the LAMMPS data format that may follow the header; "Atoms" is the one we read.
bool is_section_name(const std::string &word) {
  static const char *names[] = {"Atoms",
                                "Velocities",
                                "Masses",
                                "Ellipsoids",
                                "Lines",
                                "Triangles",
                                "Bodies",
                                "Bonds",
                                "Angles",
                                "Dihedrals",
                                "Impropers",
                                "Pair",
                                "PairIJ",
                                "Bond",
                                "Angle",
                                "Dihedral",
                                "Improper",
                                "BondBond",
                                "BondAngle",
                                "MiddleBondTorsion",
                                "EndBondTorsion",
                                "AngleTorsion",
                                "AngleAngleTorsion",
                                "BondBond13",
                                "AngleAngle"};
  for (const char *n : names)
    if (word == n) return true;
  return false;
}

// Whole number of periods `tile` in `length`, or -1.
long whole_multiple(double length, double tile) {
  double k = length / tile;
  long n = std::lround(k);
  return (n >= 1 && std::fabs(k - n) < 1e-6 * std::max(1.0, k)) ? n : -1;
}

}  // namespace

DataFileGrains read_data_file_grains(std::istream &in, int type, long max_grains) {
  DataFileGrains out;
  bool have_x = false, have_y = false, have_z = false, in_atoms = false, saw_atoms = false;
  // the header's counts, as LAMMPS's read_data checks them (-1: not declared): a file cut short
  // or a row's type damaged made a base of fewer grains, without a word when it still sealed
  double declared_atoms = -1, declared_types = -1;
  std::string line;
  long lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (lineno == 1) continue;  // the title line
    std::string body = trimmed(line.substr(0, line.find('#')));
    std::string comment =
        line.find('#') == std::string::npos ? "" : line.substr(line.find('#') + 1);
    if (body.empty()) continue;
    std::istringstream words(body);
    std::string first;
    words >> first;
    if (is_section_name(first)) {
      in_atoms = first == "Atoms";
      if (in_atoms) {
        saw_atoms = true;
        std::string style = trimmed(comment);
        if (!style.empty() && style != "sphere")
          throw PackingError("data file: the Atoms section is of atom style '" + style +
                             "', not sphere");
      }
      continue;
    }
    if (!saw_atoms) {  // header
      double a, b;
      std::istringstream h(body);
      std::string w1, w2;
      if (body.find("xlo xhi") != std::string::npos && (h >> a >> b)) {
        out.xlo = a, out.xhi = b, have_x = true;
      } else if (body.find("ylo yhi") != std::string::npos && (h >> a >> b)) {
        out.ylo = a, out.yhi = b, have_y = true;
      } else if (body.find("zlo zhi") != std::string::npos && (h >> a >> b)) {
        out.zlo = a, out.zhi = b, have_z = true;
      } else if (body.find("xy xz yz") != std::string::npos) {
        throw PackingError("data file: a triclinic box cannot be tiled over the chute's plane");
      } else if ((h >> w1 >> w2) && (body == w1 + " atoms" || body == w1 + " atom types")) {
        const std::optional<double> n = chutecorr::number_word(w1.c_str());
        if (!n || !(*n >= 0 && *n < 9e15) || *n != std::floor(*n))
          throw PackingError("data file: line " + std::to_string(lineno) + ": '" + body +
                             "' does not give a count");
        (w2 == "atoms" ? declared_atoms : declared_types) = *n;
      }
      continue;
    }
    if (!in_atoms) continue;
    std::istringstream cols(body);
    std::string word[7];
    if (!(cols >> word[0] >> word[1] >> word[2] >> word[3] >> word[4] >> word[5] >> word[6]))
      throw PackingError("data file: line " + std::to_string(lineno) +
                         " of the Atoms section has fewer than the 7 columns of atom style "
                         "sphere (id type diameter density x y z)");
    // word by word (number_word.h): 'nan' or 'inf' is read as what it is (and refused below for a
    // grain of the base's type), not taken for a missing column
    double v[7];
    for (int k = 0; k < 7; ++k) {
      const std::optional<double> value = chutecorr::number_word(word[k].c_str());
      if (!value)
        throw PackingError("data file: line " + std::to_string(lineno) + ", column " +
                           std::to_string(k + 1) + " of the Atoms section: '" + word[k] +
                           "' is not a number");
      v[k] = *value;
    }
    const double t = v[1], diameter = v[2], x = v[4], y = v[5], z = v[6];
    if (!(t >= 1 && t == std::floor(t) && (declared_types < 0 ? t < 1e9 : t <= declared_types)))
      throw PackingError("data file: line " + std::to_string(lineno) + ": atom type '" + word[1] +
                         "' is not one of the file's " +
                         (declared_types < 0
                              ? std::string("types")
                              : std::to_string(static_cast<long long>(declared_types)) + " types"));
    ++out.atoms_in_file;
    if (static_cast<int>(t) != type) continue;
    if (!(diameter > 0) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw PackingError("data file: line " + std::to_string(lineno) +
                         " has a grain with a non-positive diameter or non-finite position");
    if (static_cast<long>(out.grains.size()) >= max_grains)
      throw PackingError("data file: more than " + std::to_string(max_grains) + " grains of type " +
                         std::to_string(type));
    out.grains.push_back({x, y, z, diameter});
  }
  if (!have_x || !have_y || !have_z)
    throw PackingError("data file: the header has no 'xlo xhi', 'ylo yhi' or 'zlo zhi' line");
  if (!(out.xhi > out.xlo) || !(out.yhi > out.ylo))
    throw PackingError("data file: the box has no extent in x or y");
  if (!saw_atoms) throw PackingError("data file: no Atoms section");
  if (declared_atoms >= 0 && out.atoms_in_file != static_cast<long>(declared_atoms))
    throw PackingError("data file: the header declares " +
                       std::to_string(static_cast<long long>(declared_atoms)) +
                       " atoms, its Atoms section holds " + std::to_string(out.atoms_in_file) +
                       " (a file cut short?)");
  if (out.grains.empty())
    throw PackingError("data file: no grains of type " + std::to_string(type) + " among its " +
                       std::to_string(out.atoms_in_file) + " atoms");
  return out;
}

DataFileGrains read_data_file_grains(const std::string &path, int type, long max_grains) {
  // before the open: a FIFO's open blocks until something writes it (a hang); a folder opened
  // and read as an empty file
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw PackingError("data file '" + path + "' is " + kind_of(st) + ", not a data file");
  std::ifstream in(path);
  if (!in) throw PackingError("cannot open data file '" + path + "'");
  return read_data_file_grains(in, type, max_grains);
}

std::vector<Sphere> tile_base(const DataFileGrains &file, const BaseTileSpec &spec) {
  const double flx = file.xhi - file.xlo, fly = file.yhi - file.ylo;
  const double tlx = spec.tile_lx > 0 ? spec.tile_lx : flx;
  const double tly = spec.tile_ly > 0 ? spec.tile_ly : fly;
  const long fx = whole_multiple(flx, tlx), fy = whole_multiple(fly, tly);
  if (fx < 0 || fy < 0)
    throw PackingError("the tile " + KeywordArgs::show(tlx) + " x " + KeywordArgs::show(tly) +
                       " does not divide the data file's box " + KeywordArgs::show(flx) + " x " +
                       KeywordArgs::show(fly));
  const long nx = whole_multiple(spec.plane.lx, tlx), ny = whole_multiple(spec.plane.ly, tly);
  if (nx < 0 || ny < 0)
    throw PackingError("the box " + KeywordArgs::show(spec.plane.lx) + " x " +
                       KeywordArgs::show(spec.plane.ly) + " is not a whole number of base tiles " +
                       KeywordArgs::show(tlx) + " x " + KeywordArgs::show(tly));
  double dmax = 0;
  for (const Sphere &s : file.grains) dmax = std::max(dmax, s.diameter);
  if (tlx < 2 * dmax || tly < 2 * dmax)
    throw PackingError("the base tile must be at least two grain diameters wide");

  // The tile: the file's grains in its first period, coordinates relative to the tile's corner.
  std::vector<Sphere> tile;
  for (Sphere s : file.grains) {
    s.x = PeriodicPlane::wrap(s.x, file.xlo, flx) - file.xlo;
    s.y = PeriodicPlane::wrap(s.y, file.ylo, fly) - file.ylo;
    if (s.x < tlx && s.y < tly) tile.push_back(s);
  }
  if (static_cast<double>(tile.size()) * nx * ny > static_cast<double>(spec.max_grains))
    throw PackingError("tiling gives " + std::to_string(tile.size() * nx * ny) +
                       " base grains, more than the limit " + std::to_string(spec.max_grains));

  // One cell list over the tile (periodic, cells at least a diameter wide) serves both checks
  // below: each visits only the grains of its 3 x 3 neighbouring cells, never all pairs.
  const PeriodicPlane tp{0, 0, tlx, tly};
  const long ncx = std::clamp(static_cast<long>(tlx / dmax), 1L, 1000000L);
  const long ncy = std::clamp(static_cast<long>(tly / dmax), 1L, 1000000L);
  std::unordered_map<long, std::vector<int>> cells;
  auto cell = [&](double x, double y) {
    return std::make_pair(std::min(ncx - 1, static_cast<long>(x / tlx * ncx)),
                          std::min(ncy - 1, static_cast<long>(y / tly * ncy)));
  };
  for (size_t k = 0; k < tile.size(); ++k) {
    auto [i, j] = cell(tile[k].x, tile[k].y);
    cells[i * ncy + j].push_back(static_cast<int>(k));
  }
  // calls f(k) for the tile grains near (x, y), each neighbouring cell once (fewer than 3 cells
  // along an axis wrap onto each other)
  auto for_near = [&](double x, double y, auto &&f) {
    auto [i, j] = cell(x, y);
    std::vector<long> seen;
    for (long di = -1; di <= 1; ++di)
      for (long dj = -1; dj <= 1; ++dj) {
        long c = ((i + di + ncx) % ncx) * ncy + (j + dj + ncy) % ncy;
        if (std::find(seen.begin(), seen.end(), c) != seen.end()) continue;
        seen.push_back(c);
        auto it = cells.find(c);
        if (it != cells.end())
          for (int k : it->second) f(k);
      }
  };

  // The file must repeat with the tile's period: every grain has its copy in the tile.
  if (fx * fy > 1) {
    if (static_cast<long>(tile.size()) * fx * fy != static_cast<long>(file.grains.size()))
      throw PackingError("the data file's base does not repeat with the tile's period (" +
                         std::to_string(tile.size()) + " grains in the tile, " +
                         std::to_string(file.grains.size()) + " in the file)");
    const double tol = 1e-3 * dmax;
    for (Sphere s : file.grains) {
      s.x = PeriodicPlane::wrap(s.x - file.xlo, 0, tlx);
      s.y = PeriodicPlane::wrap(s.y - file.ylo, 0, tly);
      bool found = false;
      for_near(s.x, s.y, [&](int k) {
        const Sphere &t = tile[k];
        found = found || (std::fabs(tp.dx(s.x, t.x)) < tol && std::fabs(tp.dy(s.y, t.y)) < tol &&
                          std::fabs(s.z - t.z) < tol);
      });
      if (!found)
        throw PackingError(
            "the data file's base does not repeat with the tile's period: a grain "
            "at (" +
            KeywordArgs::show(s.x) + ", " + KeywordArgs::show(s.y) +
            ") of the tile frame has no copy");
    }
  }

  // Seams: the tile as its own periodic image holds every pair that the tiled base holds.
  for (size_t i = 0; i < tile.size(); ++i)
    for_near(tile[i].x, tile[i].y, [&](int j) {
      if (j <= static_cast<int>(i)) return;
      double dx = tp.dx(tile[i].x, tile[j].x), dy = tp.dy(tile[i].y, tile[j].y);
      double dz = tile[i].z - tile[j].z;
      double depth =
          0.5 * (tile[i].diameter + tile[j].diameter) - std::sqrt(dx * dx + dy * dy + dz * dz);
      if (depth > spec.max_overlap)
        throw PackingError("two base grains of the tile overlap by " + KeywordArgs::show(depth) +
                           " (more than " + KeywordArgs::show(spec.max_overlap) +
                           "): the tile's period does not match its grains");
    });

  std::vector<Sphere> out;
  out.reserve(tile.size() * nx * ny);
  for (long a = 0; a < nx; ++a)
    for (long b = 0; b < ny; ++b)
      for (const Sphere &s : tile)
        out.push_back(
            {spec.plane.xlo + s.x + a * tlx, spec.plane.ylo + s.y + b * tly, s.z, s.diameter});
  return out;
}

bool BaseFileOptions::parse_keyword(KeywordArgs &a) {
  if (a.is("bfile", 2)) {
    path = std::string(a.text(1)) == "NULL" ? "" : a.text(1);
    const long long t = a.integer(2);
    if (t < 1 || t > 1000000)
      a.fail(std::string("bfile type must be a positive atom type, got ") + a.text(2));
    type = static_cast<int>(t);
    return true;
  }
  if (a.is("btile", 2)) {
    const std::string message = std::string("btile needs two positive lengths (or 0 0), got ") +
                                a.text(1) + " " + a.text(2);
    tile_lx = a.number_or(1, message);
    tile_ly = a.number_or(2, message);
    if (!(tile_lx >= 0) || !(tile_ly >= 0) || (tile_lx > 0) != (tile_ly > 0)) a.fail(message);
    return true;
  }
  return false;
}

}  // namespace chutecorr
