// A base read from a LAMMPS data file and tiled over the plane, against brute-force checks.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <sstream>

#include "base_file.h"
#include "packing.h"

using namespace chutecorr;

namespace {

// A data file in LAMMPS's format holding `base` (type 2) repeated rx x ry times with period
// (lx, ly), a few type-1 grains, a Masses and a Velocities section.
std::string data_file(const std::vector<Sphere> &base, double lx, double ly, int rx, int ry) {
  std::ostringstream o;
  o << "LAMMPS data file for a test\n\n" << base.size() * rx * ry + 2 << " atoms\n2 atom types\n\n";
  o << "0 " << lx * rx << " xlo xhi\n0 " << ly * ry << " ylo yhi\n-2 30 zlo zhi\n\n";
  o << "Masses\n\n1 1\n2 1\n\nAtoms # sphere\n\n";
  int id = 1;
  o.precision(17);
  o << id++ << " 1 1 1 1.5 1.5 5 0 0 0\n";
  for (int a = 0; a < rx; ++a)
    for (int b = 0; b < ry; ++b)
      for (const Sphere &s : base)
        o << id++ << " 2 " << s.diameter << " 1 " << s.x + a * lx << " " << s.y + b * ly << " "
          << s.z << " 0 0 0\n";
  o << id++ << " 1 1 1 2.5 2.5 7\n";
  o << "\nVelocities\n\n1 0 0 0 0 0 0\n";
  return o.str();
}

std::vector<Sphere> sealed_tile(double lx, double ly, std::uint64_t seed) {
  BaseSpec spec;
  spec.plane = {0, 0, lx, ly};
  spec.seed = seed;
  return make_rough_base(spec);
}

DataFileGrains read(const std::string &text, int type = 2, long max = 100000) {
  std::istringstream in(text);
  return read_data_file_grains(in, type, max);
}

}  // namespace

TEST(BaseFile, ReadsTheGrainsOfOneTypeAndTheBox) {
  auto tile = sealed_tile(6, 5, 3);
  DataFileGrains f = read(data_file(tile, 6, 5, 1, 1));
  EXPECT_EQ(f.atoms_in_file, static_cast<long>(tile.size()) + 2);
  ASSERT_EQ(f.grains.size(), tile.size());
  EXPECT_DOUBLE_EQ(f.xhi, 6);
  EXPECT_DOUBLE_EQ(f.yhi, 5);
  EXPECT_DOUBLE_EQ(f.zlo, -2);
  EXPECT_DOUBLE_EQ(f.grains[0].x, tile[0].x);
  EXPECT_DOUBLE_EQ(f.grains[0].z, tile[0].z);
  EXPECT_EQ(read(data_file(tile, 6, 5, 1, 1), 1).grains.size(), 2u);
}

TEST(BaseFile, TiledBaseHasNoOverlapNoHoleAndRepeats) {
  auto tile = sealed_tile(6, 5, 7);
  ASSERT_FALSE(base_has_hole(tile, {0, 0, 6, 5}, 0.9));
  // the file holds the tile 2 x 2 (like LAMMPS's bench/data.chute); the chute is 3 x 3 tiles
  DataFileGrains f = read(data_file(tile, 6, 5, 2, 2));
  BaseTileSpec spec;
  spec.plane = {-4, 1, 18, 15};
  spec.tile_lx = 6;
  spec.tile_ly = 5;
  auto base = tile_base(f, spec);
  ASSERT_EQ(base.size(), 9 * tile.size());
  // brute force over the whole plane, seams included (minimum image across its edges)
  EXPECT_EQ(count_overlaps_brute_force(base, spec.plane, 1e-9), 0);
  EXPECT_FALSE(base_has_hole(base, spec.plane, 0.9));
  for (const Sphere &s : base) {
    EXPECT_GE(s.x, spec.plane.xlo);
    EXPECT_LT(s.x, spec.plane.xlo + spec.plane.lx);
    EXPECT_GE(s.y, spec.plane.ylo);
    EXPECT_LT(s.y, spec.plane.ylo + spec.plane.ly);
  }
  // the file's z frame is kept: same set of heights
  double zmax_tile = -1e9, zmax_base = -1e9;
  for (const Sphere &s : tile) zmax_tile = std::max(zmax_tile, s.z);
  for (const Sphere &s : base) zmax_base = std::max(zmax_base, s.z);
  EXPECT_DOUBLE_EQ(zmax_tile, zmax_base);
  // every tiled grain has its copy one period away in x and in y (periodic, brute force)
  for (size_t i = 0; i < base.size(); i += 17) {
    int copies = 0;
    for (const Sphere &t : base)
      if (std::fabs(spec.plane.dx(base[i].x + 6, t.x)) < 1e-9 &&
          std::fabs(spec.plane.dy(base[i].y + 5, t.y)) < 1e-9 && t.z == base[i].z)
        ++copies;
    EXPECT_EQ(copies, 1);
  }
}

TEST(BaseFile, WholeFileIsTheTileByDefault) {
  auto tile = sealed_tile(6, 5, 9);
  DataFileGrains f = read(data_file(tile, 6, 5, 1, 1));
  BaseTileSpec spec;
  spec.plane = {0, 0, 12, 5};
  EXPECT_EQ(tile_base(f, spec).size(), 2 * tile.size());
}

TEST(BaseFile, BadInputsAreRefusedWithTheirReason) {
  auto tile = sealed_tile(6, 5, 11);
  const std::string good = data_file(tile, 6, 5, 2, 2);
  EXPECT_THROW(read(good, 3), PackingError);                          // no grains of that type
  EXPECT_THROW(read(good, 2, 10), PackingError);                      // more than the bound
  EXPECT_THROW(read("title\n\n1 atoms\n\nAtoms\n\n"), PackingError);  // no box
  EXPECT_THROW(read("title\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n"), PackingError);  // no Atoms
  EXPECT_THROW(read("t\n0 9 xlo xhi\n0 9 ylo yhi\n0 9 zlo zhi\nAtoms # atomic\n\n1 2 1 1 1\n"),
               PackingError);  // not sphere
  EXPECT_THROW(read("t\n0 9 xlo xhi\n0 9 ylo yhi\n0 9 zlo zhi\nAtoms\n\n1 2 1 1 1\n"),
               PackingError);  // too few columns
  try {
    read(good, 3);
  } catch (const PackingError &e) {
    EXPECT_NE(std::string(e.what()).find("type 3"), std::string::npos);
  }
  std::istringstream none;
  EXPECT_THROW(read_data_file_grains("/nonexistent/base.data", 2, 10), PackingError);
  // each text refused, with `said` in its reason
  auto refused = [](const std::string &text, const std::string &said) {
    try {
      read(text);
      ADD_FAILURE() << text;
    } catch (const PackingError &e) {
      EXPECT_NE(std::string(e.what()).find(said), std::string::npos) << e.what();
    }
  };
  // a word where a number belongs is said as such ('nan' was taken for a missing column); a 'nan'
  // read as a number is a non-finite position
  const std::string head = "t\n0 9 xlo xhi\n0 9 ylo yhi\n0 9 zlo zhi\nAtoms # sphere\n\n";
  refused(head + "1 2 1 1.9 1 1 nan\n", "non-finite position");
  refused(head + "1 2 1 1.9 1 1 z0\n", "column 7 of the Atoms section: 'z0' is not a number");
  refused(head + "1 2 1 1.9 1 1\n", "fewer than the 7 columns");
  // the header's counts, as read_data checks them: a file cut short, or a row whose type is no
  // type of the file (a 'nan' type was read as some int and the grain left out), made a base of
  // fewer grains, silently where it still sealed (found by mutating each line of a data file)
  const std::string counted =
      "t\n2 atoms\n2 atom types\n0 9 xlo xhi\n0 9 ylo yhi\n0 9 zlo zhi\n"
      "Atoms # sphere\n\n1 2 1 1.9 1 1 1\n";
  EXPECT_EQ(read(counted + "2 2 1 1.9 3 3 1\n").grains.size(), 2u);  // the control
  refused(counted, "the header declares 2 atoms, its Atoms section holds 1 (a file cut short?)");
  refused(counted + "2 nan 1 1.9 3 3 1\n",
          "line 10: atom type 'nan' is not one of the file's 2 types");
  refused(counted + "2 3 1 1.9 3 3 1\n", "atom type '3' is not one of the file's 2 types");
  refused(counted + "2 1.5 1 1.9 3 3 1\n", "atom type '1.5' is not one of the file's 2 types");
  refused("t\n1e300 atoms\n0 9 xlo xhi\n0 9 ylo yhi\n0 9 zlo zhi\nAtoms\n\n1 2 1 1.9 1 1 1\n",
          "line 2: '1e300 atoms' does not give a count");
  // a FIFO (its open blocks until something writes it: a hang) and a folder, refused before
  // any open, naming what they are
  const std::string dir = ::testing::TempDir() + "base_file_kinds_" + std::to_string(getpid());
  ASSERT_EQ(::mkdir(dir.c_str(), 0755), 0);
  ASSERT_EQ(::mkfifo((dir + "/fifo.data").c_str(), 0644), 0);
  for (const auto &[path, kind] :
       {std::pair<std::string, std::string>{dir + "/fifo.data", "a FIFO"}, {dir, "a folder"}}) {
    try {
      read_data_file_grains(path, 2, 10);
      ADD_FAILURE() << path;
    } catch (const PackingError &e) {
      EXPECT_NE(std::string(e.what()).find("is " + kind + ", not a data file"), std::string::npos)
          << e.what();
    }
  }
  ::unlink((dir + "/fifo.data").c_str());
  ::rmdir(dir.c_str());

  DataFileGrains f = read(good);
  BaseTileSpec spec;
  spec.tile_lx = 6;
  spec.tile_ly = 5;
  spec.plane = {0, 0, 17, 15};  // not a whole number of tiles
  EXPECT_THROW(tile_base(f, spec), PackingError);
  spec.plane = {0, 0, 18, 15};
  spec.tile_lx = 5;  // does not divide the file's 12
  EXPECT_THROW(tile_base(f, spec), PackingError);
  spec.tile_lx = 6;
  spec.max_grains = 100;
  EXPECT_THROW(tile_base(f, spec), PackingError);  // bounded before allocating

  // a base that is not periodic with the claimed tile: a seam would open or overlap
  auto wide = sealed_tile(12, 10, 13);
  DataFileGrains g = read(data_file(wide, 12, 10, 1, 1));
  spec.max_grains = 10000000;
  spec.plane = {0, 0, 12, 10};
  EXPECT_THROW(tile_base(g, spec), PackingError);
  // and one whose own period is wrong (cut from a larger base): its seams overlap
  DataFileGrains h = g;
  h.xhi = 11;  // claims a period of 11 for grains laid on 12
  h.grains.clear();
  for (const Sphere &s : wide)
    if (s.x < 11) h.grains.push_back(s);
  spec.tile_lx = spec.tile_ly = 0;
  spec.plane = {0, 0, 22, 10};
  EXPECT_THROW(tile_base(h, spec), PackingError);
}
