// fitcorr on run files damaged or crafted after they were written: exit 2 and a message naming
// what is wrong, before anything is allocated from the file's sizes.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "cli_runner.h"
#include "run_description.h"
#include "runfile.h"

// A run file damaged or crafted after it was written (by h5py, a crashed copy, a foreign
// tool): fitcorr refuses it with exit 2 and a message naming what is wrong, before anything is
// allocated from its sizes. Each case changes one thing in a file the writer made; the
// unchanged file is read (the control). Without the reader's checks these ran to the end with
// exit 0 (wrong lags read past an array, an inf or NaN block averaged in, an int dataset
// truncated, a theta string shown as "-"), or ended in std::bad_alloc.
namespace damage {
void set_number(hid_t f, const char *name, double v) {
  if (H5Aexists(f, name) > 0) H5Adelete(f, name);
  hid_t sp = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(f, name, H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  H5Sclose(sp);
}
void set_array(hid_t f, const char *name, const std::vector<double> &v) {
  if (H5Aexists(f, name) > 0) H5Adelete(f, name);
  hsize_t n = v.size();
  hid_t sp = H5Screate_simple(1, &n, nullptr);
  hid_t a = H5Acreate2(f, name, H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_DOUBLE, v.data());
  H5Aclose(a);
  H5Sclose(sp);
}
std::vector<double> array(hid_t f, const char *name) {
  hid_t a = H5Aopen(f, name, H5P_DEFAULT);
  hid_t sp = H5Aget_space(a);
  std::vector<double> v(H5Sget_simple_extent_npoints(sp));
  H5Aread(a, H5T_NATIVE_DOUBLE, v.data());
  H5Sclose(sp);
  H5Aclose(a);
  return v;
}
void set_string(hid_t f, const char *name, const std::string &v) {
  if (H5Aexists(f, name) > 0) H5Adelete(f, name);
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, v.size());
  hid_t sp = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(f, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, t, v.c_str());
  H5Aclose(a);
  H5Sclose(sp);
  H5Tclose(t);
}
// an attribute of n fixed-length strings (h5py writes a list of bytes so)
void set_string_array(hid_t f, const char *name, const std::string &v, hsize_t n) {
  if (H5Aexists(f, name) > 0) H5Adelete(f, name);
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, v.size());
  hid_t sp = H5Screate_simple(1, &n, nullptr);
  hid_t a = H5Acreate2(f, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
  std::string all;
  for (hsize_t i = 0; i < n; ++i) all += v;
  H5Awrite(a, t, all.data());
  H5Aclose(a);
  H5Sclose(sp);
  H5Tclose(t);
}
// a variable-length UTF-8 string attribute (h5py's default for a str)
void set_vlen_string(hid_t f, const char *name, const char *v) {
  if (H5Aexists(f, name) > 0) H5Adelete(f, name);
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  hid_t sp = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(f, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, t, &v);
  H5Aclose(a);
  H5Sclose(sp);
  H5Tclose(t);
}
// the first value of a dataset replaced
void set_first_value(hid_t f, const char *name, double v) {
  hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
  hid_t sp = H5Dget_space(d);
  std::vector<double> all(H5Sget_simple_extent_npoints(sp));
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, all.data());
  all[0] = v;
  H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, all.data());
  H5Sclose(sp);
  H5Dclose(d);
}
// a dataset rewritten as 32-bit integers of the same extent
void as_integers(hid_t f, const char *name) {
  hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
  hid_t sp = H5Dget_space(d);
  std::vector<int> all(H5Sget_simple_extent_npoints(sp));
  H5Dread(d, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, all.data());
  H5Dclose(d);
  std::vector<hsize_t> dims(H5Sget_simple_extent_ndims(sp));
  H5Sget_simple_extent_dims(sp, dims.data(), nullptr);
  H5Sclose(sp);
  H5Ldelete(f, name, H5P_DEFAULT);
  sp = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);  // fixed extent
  d = H5Dcreate2(f, name, H5T_NATIVE_INT, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, all.data());
  H5Dclose(d);
  H5Sclose(sp);
}
// a dataset made anew with `rows` rows of zeros, chunked and compressed (deflate), as h5repack or
// h5py can write it: a few kB of the file for each 10 MB it claims
void as_compressed_zeros(hid_t f, const std::string &name, hsize_t rows) {
  hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  hid_t sp = H5Dget_space(d);
  std::vector<hsize_t> dims(H5Sget_simple_extent_ndims(sp));
  H5Sget_simple_extent_dims(sp, dims.data(), nullptr);
  H5Sclose(sp);
  H5Dclose(d);
  H5Ldelete(f, name.c_str(), H5P_DEFAULT);
  hsize_t per_row = 1;
  for (size_t i = 1; i < dims.size(); ++i) per_row *= dims[i];
  std::vector<hsize_t> chunk = dims;
  chunk[0] = std::max<hsize_t>(1, std::min<hsize_t>(rows, (1 << 17) / per_row));  // 1 MiB
  dims[0] = rows;
  sp = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(plist, static_cast<int>(chunk.size()), chunk.data());
  H5Pset_deflate(plist, 1);
  d = H5Dcreate2(f, name.c_str(), H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, plist, H5P_DEFAULT);
  const std::vector<double> zeros(chunk[0] * per_row, 0.0);
  for (hsize_t row = 0; row < rows; row += chunk[0]) {
    std::vector<hsize_t> start(dims.size(), 0), count = dims;
    start[0] = row;
    count[0] = std::min(chunk[0], rows - row);
    hid_t file_space = H5Dget_space(d);
    H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
    const hsize_t n = count[0] * per_row;
    hid_t memory = H5Screate_simple(1, &n, nullptr);
    H5Dwrite(d, H5T_NATIVE_DOUBLE, memory, file_space, H5P_DEFAULT, zeros.data());
    H5Sclose(memory);
    H5Sclose(file_space);
  }
  H5Dclose(d);
  H5Pclose(plist);
  H5Sclose(sp);
}
// every block dataset so: `rows` blocks of no samples and no sums, which the reader accepts
void every_block_compressed_zeros(const std::string &file, hsize_t rows) {
  const chutecorr::BlockShape shape = chutecorr::read_run_file(file).shape;
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  for (const char *index : {"blocks/step_first", "blocks/step_last", "blocks/samples"})
    as_compressed_zeros(f, index, rows);
  for (const chutecorr::BlockArray &a : chutecorr::Block::arrays(shape))
    if (H5Lexists(f, a.name, H5P_DEFAULT) > 0) as_compressed_zeros(f, a.name, rows);
  H5Fclose(f);
}
}  // namespace damage

struct DamageCase {
  const char *name;
  std::function<void(hid_t)> damage;
  const char *message;
};

void PrintTo(const DamageCase &c, std::ostream *os) {
  *os << c.name;
}

class FitcorrDamaged : public FitcorrCli, public ::testing::WithParamInterface<DamageCase> {};

TEST_P(FitcorrDamaged, RefusedWithExit2NamingWhatIsWrong) {
  const DamageCase &c = GetParam();
  Result control = run("table " + file);
  ASSERT_EQ(control.code, 0) << control.err;
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  c.damage(f);
  H5Fclose(f);
  for (const char *sub : {"table ", "fit "}) {
    Result r = run(sub + file);
    EXPECT_EQ(r.code, 2) << sub << r.out << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  }
}

using namespace damage;
INSTANTIATE_TEST_SUITE_P(
    Hostile, FitcorrDamaged,
    ::testing::Values(
        DamageCase{"LagsTauShort",
                   [](hid_t f) {
                     auto v = array(f, "lags_tau");
                     v.pop_back();
                     set_array(f, "lags_tau", v);
                   },
                   "attribute lags_tau has 3 entries for the shape's 4 lags"},
        DamageCase{"LagsStepsLong",
                   [](hid_t f) {
                     auto v = array(f, "lags_steps");
                     v.push_back(1e5);
                     set_array(f, "lags_steps", v);
                   },
                   "attribute lags_steps has 5 entries"},
        DamageCase{"LagNegative",
                   [](hid_t f) {
                     set_array(f, "lags_tau", {0.1, -0.3, 1, 3});
                   },
                   "attribute lags_tau must be positive lags"},
        // the strain interpolation between neighbouring lags divided by a zero for a repeated
        // lag and chose the wrong pair for lags out of order
        DamageCase{"LagsOutOfOrder",
                   [](hid_t f) {
                     set_array(f, "lags_tau", {0.1, 1, 0.3, 3});
                   },
                   "attribute lags_tau must be increasing (each lag once), got 0.3"},
        DamageCase{"LagRepeated",
                   [](hid_t f) {
                     set_array(f, "lags_tau", {0.1, 0.3, 0.3, 3});
                   },
                   "attribute lags_tau must be increasing (each lag once), got 0.3"},
        DamageCase{"NrOtherThanTheShape", [](hid_t f) { set_number(f, "nr", 7); },
                   "attribute nr must be the shape's"},
        DamageCase{"DtZero", [](hid_t f) { set_number(f, "dt", 0); },
                   "attribute dt must be positive, got 0"},
        DamageCase{"DrNaN", [](hid_t f) { set_number(f, "dr", NAN); },
                   "attribute dr must be positive, got nan"},
        DamageCase{"AreaZero", [](hid_t f) { set_number(f, "area", 0); },
                   "attribute area must be positive"},
        DamageCase{"HNegative", [](hid_t f) { set_number(f, "h", -20); },
                   "attribute h must be positive"},
        DamageCase{"ThetaBeyond90", [](hid_t f) { set_number(f, "theta", 120); },
                   "attribute theta must be an angle"},
        DamageCase{"ThetaAString", [](hid_t f) { set_string(f, "theta", "steep"); },
                   "attribute theta must be a number"},
        DamageCase{"ComponentsANumber", [](hid_t f) { set_number(f, "components", 6); },
                   "attribute components must be a string"},
        // a list of 2000 strings was read into a one-string buffer: a segmentation fault
        DamageCase{"ComponentsAStringArray",
                   [](hid_t f) { set_string_array(f, "components", "xx,yy", 2000); },
                   "attribute components must be a string"},
        DamageCase{"ComponentsNotComponents", [](hid_t f) { set_string(f, "components", "qq,zz"); },
                   "attribute components must list the shape's"},
        DamageCase{"ShapeNaN",
                   [](hid_t f) {
                     auto v = array(f, "shape");
                     v[1] = NAN;
                     set_array(f, "shape", v);
                   },
                   "attribute shape: components must be a whole number"},
        DamageCase{"ShapeNegative",
                   [](hid_t f) {
                     auto v = array(f, "shape");
                     v[0] = -5;
                     set_array(f, "shape", v);
                   },
                   "attribute shape: lags must be a whole number"},
        DamageCase{"ShapeHuge",
                   [](hid_t f) {
                     auto v = array(f, "shape");
                     v[3] = 1e30;
                     set_array(f, "shape", v);
                   },
                   "attribute shape: histogram bins must be a whole number"},
        DamageCase{"ShapeBeyondAnyBlock",
                   [](hid_t f) {
                     auto v = array(f, "shape");
                     v[0] = v[1] = v[2] = 1e6;
                     set_array(f, "shape", v);
                     H5Adelete(f, "lags_tau");
                     H5Adelete(f, "lags_steps");
                     H5Adelete(f, "nr");
                   },
                   "values per block"},
        DamageCase{"MapOfAnEvenCount",
                   [](hid_t f) {
                     auto v = array(f, "shape");
                     v.resize(8, 0);
                     v[6] = 4;
                     v[7] = 5;
                     set_array(f, "shape", v);
                   },
                   "the map's points must be odd counts (centred on zero), got 4 x 5"},
        DamageCase{"SchemaNaN", [](hid_t f) { set_number(f, "schema_version", NAN); },
                   "run-file schema version nan"},
        DamageCase{"InfiniteDenominator",
                   [](hid_t f) { set_first_value(f, "corr/denominator", INFINITY); },
                   "dataset corr/denominator holds a non-finite value (row 0)"},
        DamageCase{"NaNLayerVelocity", [](hid_t f) { set_first_value(f, "layer/vbar", NAN); },
                   "dataset layer/vbar holds a non-finite value"},
        DamageCase{"NegativeCount", [](hid_t f) { set_first_value(f, "layer/count", -3); },
                   "dataset layer/count holds a negative count"},
        DamageCase{"NegativeSamples", [](hid_t f) { set_first_value(f, "blocks/samples", -1); },
                   "dataset blocks/samples is negative"},
        DamageCase{"SumsInABlockOfNoSamples",
                   [](hid_t f) { set_first_value(f, "blocks/samples", 0); },
                   "holds sums in a block of no samples (row 0)"},
        DamageCase{"MoreFramesThanSamples", [](hid_t f) { set_first_value(f, "corr/frames", 1e6); },
                   "dataset corr/frames holds more frames than the block's samples (row 0)"},
        DamageCase{"StepBeyond64Bits",
                   [](hid_t f) { set_first_value(f, "blocks/step_first", 1e300); },
                   "beyond 64-bit range"},
        // found by mutating a replica's run file one attribute or dataset at a time (session 18)
        DamageCase{"LagsStepsMissing", [](hid_t f) { H5Adelete(f, "lags_steps"); },
                   "the run file lacks attribute lags_steps"},  // was a segmentation fault
        DamageCase{"ProfileZloNaN", [](hid_t f) { set_number(f, "profile_zlo", NAN); },
                   "attribute profile_zlo must be a finite number, got nan"},
        DamageCase{"ProfileZloMissing", [](hid_t f) { H5Adelete(f, "profile_zlo"); },
                   "the run file lacks attribute profile_zlo"},
        DamageCase{"ProfileBinMissing", [](hid_t f) { H5Adelete(f, "profile_bin"); },
                   "the run file lacks attribute profile_bin"},
        DamageCase{"LayerCentreMissing", [](hid_t f) { H5Adelete(f, "layer_zcenter"); },
                   "the run file lacks attribute layer_zcenter"},
        DamageCase{"UserNumberInfinite", [](hid_t f) { set_number(f, "kn", INFINITY); },
                   "attribute kn must be a finite number, got inf"},
        DamageCase{"EveryFractional", [](hid_t f) { set_number(f, "every", 0.5); },
                   "attribute every must be a whole number, got 0.5"},
        DamageCase{"SurfaceFlagNotAFlag", [](hid_t f) { set_number(f, "layer_is_surface", 0.5); },
                   "attribute layer_is_surface must be 0 or 1"},
        DamageCase{"DtNotThatOfTheLags", [](hid_t f) { set_number(f, "dt", 0.5); },
                   "attribute lags_tau must be lags_steps x dt: lag 1 is"},
        DamageCase{"AreaNotTheBoxs",
                   [](hid_t f) { set_array(f, "box", {0, 10, 0, 10, 0, 40}); },
                   "attribute area must be the box's x y extent 100, got 400"},
        DamageCase{"BoxUpsideDown", [](hid_t f) { set_array(f, "box", {0, 20, 20, 0, 0, 40}); },
                   "attribute box must be xlo xhi ylo yhi zlo zhi"},
        DamageCase{"FractionalSamples",
                   [](hid_t f) { set_first_value(f, "blocks/samples", 1e-300); },
                   "dataset blocks/samples holds a fractional count (row 0)"},
        DamageCase{"NegativeStep", [](hid_t f) { set_first_value(f, "blocks/step_last", -1); },
                   "a block's step is negative or fractional (row 0)"},
        DamageCase{"BlockEndsBeforeItBegins",
                   [](hid_t f) { set_first_value(f, "blocks/step_first", 1e12); },
                   "a block ends before it begins (steps 1e+12 to"},
        DamageCase{"MoreSamplesThanSteps",
                   [](hid_t f) {
                     set_number(f, "every", 10);
                     set_first_value(f, "blocks/samples", 1e6);
                   },
                   "a block holds 1e+06 samples, more than steps 0 to 999 give at every 10"},
        DamageCase{"FractionalFrames", [](hid_t f) { set_first_value(f, "corr/frames", 0.5); },
                   "dataset corr/frames holds a fractional count of frames (row 0)"},
        DamageCase{"IntegerNumerator", [](hid_t f) { as_integers(f, "corr/numerator"); },
                   "dataset corr/numerator is not floating point"},
        DamageCase{"ExtentBeyondItsStorage",
                   [](hid_t f) {
                     hid_t d = H5Dopen2(f, "blocks/step_last", H5P_DEFAULT);
                     hsize_t n = 100000000000ULL;
                     H5Dset_extent(d, &n);
                     H5Dclose(d);
                   },
                   "dataset blocks/step_last claims 100000000000 rows"}),
    [](const ::testing::TestParamInfo<DamageCase> &i) { return std::string(i.param.name); });

// What a file's blocks take in memory is checked before any is read: a 3 MB file of compressed
// zeros claiming 1.5 GB of blocks ended, under a 1 GB address-space limit (prlimit --as, as
// ulimit -v), in std::bad_alloc or HDF5's "read corr/numerator failed"; without a limit a 25 MB
// one takes more than this machine's memory, and the OOM killer may take another process.
TEST_F(FitcorrCli, ABlockCountBeyondTheMemoryLeftIsRefusedBeforeAnyIsRead) {
  double per_block = 3;  // the index's values, then each array read and copied into a Block
  for (const chutecorr::BlockArray &a :
       chutecorr::Block::arrays(chutecorr::read_run_file(file).shape))
    per_block += 2.0 * static_cast<double>(a.size());
  const auto rows = static_cast<hsize_t>(1.5e9 / (sizeof(double) * per_block)) + 1;
  damage::every_block_compressed_zeros(file, rows);
  ASSERT_LT(std::filesystem::file_size(file), 20u << 20) << "the file should claim, not hold";
  for (const char *sub : {"table ", "fit "}) {
    Result r = run(sub + file, "prlimit --as=1000000000 ");
    EXPECT_EQ(r.code, 2) << sub << r.err;
    EXPECT_NE(r.err.find("its " + std::to_string(rows) + " blocks would take 1.4 GiB in memory, " +
                         "more than this process can take now ("),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("): the file is damaged, or too large to read here"), std::string::npos)
        << r.err;
  }
}

// Blocks of no samples and no sums are read (the reader allows them) but give nothing to fit:
// said so, where a file of them ended in "no correlation function could be fitted" for every
// component and lag, after a minute of bootstrap at 10^5 blocks.
TEST_F(FitcorrCli, AFileOfEmptyBlocksSaysItHoldsNoSamples) {
  damage::every_block_compressed_zeros(file, 3);
  for (const char *sub : {"table ", "fit "}) {
    Result r = run(sub + file);
    EXPECT_EQ(r.code, 2) << sub << r.err;
    EXPECT_NE(r.err.find("the run file's 3 blocks hold no samples"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("no exponential fit"), std::string::npos) << r.err;
  }
}

// An attribute h5py rewrote as a variable-length UTF-8 string is read as the string it holds
// (before, as an empty one: "the run file lacks ... components").
TEST_F(FitcorrCli, AVariableLengthStringAttributeIsRead) {
  Result before = run("table " + file);
  ASSERT_EQ(before.code, 0) << before.err;
  const std::string components =
      chutecorr::RunDescription::from_metadata(chutecorr::read_run_file(file).meta).components;
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  damage::set_vlen_string(f, "components", components.c_str());
  H5Fclose(f);
  Result after = run("table " + file);
  EXPECT_EQ(after.code, 0) << after.err;
  EXPECT_EQ(after.out, before.out);
}
