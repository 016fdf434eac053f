// Hostile input (issue #14): every size-like, non-finite or out-of-range value of every style
// keyword ends in a LAMMPS ERROR that names the keyword, never a crash, a hang or a silent
// result; internal fixes removed behind a style's back are detected. Each case is one LAMMPS run.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "lmp_runner.h"

namespace {

// An 8 d x 8 d chute box with the base and a few grains, as far as each case needs.
std::string base_line(const std::string &args) {
  return chute_preamble(8, 8, 16) + "fix s all chute/base " + args + "\n";
}
const std::string kBase = "25 btype 2 seed 1 fill 40 ";
// The same in another unit style.
std::string in_units(const std::string &style, std::string input) {
  input.replace(input.find("units lj"), 8, "units " + style);
  return input;
}
std::string scene_run(const std::string &extra_fix_args, const std::string &after = "run 0\n") {
  return base_line(kBase + extra_fix_args) +
         "pair_style gran/hertz/history 4.0e5 NULL 100.0 0.0 0.5 0\npair_coeff * *\n"
         "timestep 1e-4\nfix i all nve/sphere\n" +
         after;
}
// A free-streaming 4 x 4 x 10 lattice (no chute/base), for the measurement styles; `head` may
// replace the atom style and boundaries.
std::string streaming(const std::string &lines,
                      const std::string &head = "atom_style sphere\nboundary p p f\n",
                      const std::string &after_box = "") {
  return "plugin load PLUGIN\nunits lj\n" + head +
         "lattice sc 1.0\nregion box block 0 4 0 4 0 10\ncreate_box 1 box\ncreate_atoms 1 box\n" +
         after_box +
         "pair_style zero 1.0\npair_coeff * *\ncomm_modify vel yes\n"
         "velocity all set 1.0 0.0 0.0\ntimestep 0.01\nfix nve all nve\n" +
         lines + "run 20\n";
}
const std::string kLayer = "compute L all chute/layer every 10 lags 10 20 bulk 5 1\n";
std::string corr(const std::string &args) {
  return streaming(kLayer + "compute C all chute/corr L " + args + "\n");
}
std::string h5(const std::string &args) {
  return streaming(kLayer + "compute C all chute/corr L\nfix H all chute/h5 10 5 x.h5 corr C " +
                   args + "\n");
}
std::string layer(const std::string &args) {
  return streaming("compute L all chute/layer " + args + "\n");
}

}  // namespace

class HostileInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(HostileInput, EndsInAClearErrorNamingTheKeyword) {
  // a hang would hit the wrapper's limit (exit 137): never a pass. CHUTECORR_HOSTILE_NP=2 runs
  // every case on two ranks (.ci/run does): an error that one rank finds and the other does not
  // must still end the run with the message, never a rank waiting in a collective forever
  const char *np = std::getenv("CHUTECORR_HOSTILE_NP");
  const int ranks = np ? std::atoi(np) : 1;
  ASSERT_GE(ranks, 1) << "CHUTECORR_HOSTILE_NP=" << np;
  expect_lammps_error(run_lmp(GetParam().input, ranks, "", "timeout -s KILL 120"),
                      GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    ChuteBase, HostileInput,
    ::testing::Values(
        BadInput{"ThetaNaN", base_line("nan btype 2 seed 1"),
                 "instead of 'nan' || theta must be in [0, 90)"},
        BadInput{"ThetaHuge", base_line("1e300 btype 2 seed 1"), "theta must be in [0, 90)"},
        BadInput{"GravityNaN", base_line(kBase + "g nan"),
                 "instead of 'nan' || g must be positive and finite"},
        BadInput{"GravityInf", base_line(kBase + "g inf"),
                 "instead of 'inf' || g must be positive and finite"},
        BadInput{"GravityNegative", base_line(kBase + "g -1"), "g must be positive"},
        BadInput{"TypeZero", base_line(kBase + "type 0"), "type 0 is not an atom type"},
        BadInput{"TypeTooLarge", base_line(kBase + "type 9"), "type 9 is not an atom type"},
        BadInput{"BtypeSameAsType", base_line("25 btype 1 seed 1"), "type and btype must differ"},
        BadInput{"DiameterTiny", base_line(kBase + "diameter 1e-300"), "diameter 1e-300 is below"},
        BadInput{"DiameterInf", base_line(kBase + "diameter inf"),
                 "instead of 'inf' || diameter must be positive and"},
        BadInput{"DensityZero", base_line(kBase + "density 0"), "density must be positive"},
        BadInput{"BaseDiameterTiny", base_line(kBase + "bdiameter 1e-9"), "bdiameter 1e-09 is"},
        // no base grain to start the seal from: std::length_error, abort (exit 134)
        BadInput{"BaseCoverTiny", base_line(kBase + "bcover 1e-6"), "gives no base grain"},
        BadInput{"BaseGroupNotAnId", base_line(kBase + "bgroup 'a b'"),
                 "bgroup must be a group ID"},
        BadInput{"HeightOfNoGrain", base_line("25 btype 2 seed 1 height 10 packing 1e-9"),
                 "means 1.22e-06 grains: no flowing grain"},
        BadInput{"BaseThicknessHuge", base_line(kBase + "bthick 1000"), "bthick 1000 exceeds"},
        BadInput{"BaseThicknessNegative", base_line(kBase + "bthick -1"), "bthick must not be"},
        BadInput{"BaseThicknessNaN", base_line(kBase + "bthick nan"),
                 "instead of 'nan' || bthick must be finite"},
        BadInput{"CoverageHuge", base_line(kBase + "bcover 100"), "bcover 100 exceeds"},
        BadInput{"CoverageZero", base_line(kBase + "bcover 0"), "bcover must be positive"},
        BadInput{"ProbeTiny", base_line(kBase + "probe 0.001"), "probe 0.001 needs"},
        BadInput{"ProbeHuge", base_line(kBase + "probe 5"), "probe 5 needs"},
        BadInput{"ProbeNaN", base_line(kBase + "probe nan"),
                 "instead of 'nan' || probe must be positive"},
        BadInput{"ZbaseNaN", base_line(kBase + "zbase nan"),
                 "instead of 'nan' || zbase must be finite"},
        BadInput{"FillNegative", base_line("25 btype 2 seed 1 fill -1"), "fill must be in 0.."},
        BadInput{"FillHuge", base_line("25 btype 2 seed 1 fill 1000000000000"),
                 "fill must be in 0.."},
        BadInput{"HeightHuge", base_line("25 btype 2 seed 1 height 1e12"), "means 7.27e+13 grains"},
        BadInput{"HeightZero", base_line("25 btype 2 seed 1 height 0"), "height must be positive"},
        BadInput{"FillAndHeight", base_line("25 btype 2 seed 1 fill 3 height 2"),
                 "either fill or height"},
        BadInput{"CountUnknown", base_line(kBase + "count some"), "count must be flowing or all"},
        BadInput{"PackingTooDense", base_line(kBase + "packing 0.8"), "packing must be in"},
        BadInput{"PackingNaN", base_line(kBase + "packing nan"),
                 "instead of 'nan' || packing must be in"},
        BadInput{"BagnoldNegative", base_line(kBase + "bagnold -1"), "bagnold must not be"},
        BadInput{"BagnoldInf", base_line(kBase + "bagnold inf"),
                 "instead of 'inf' || bagnold must be finite"},
        BadInput{"SeedZero", base_line("25 btype 2 seed 0"), "seed must be a positive"},
        BadInput{"SeedMissing", base_line("25 btype 2 fill 3"), "keyword seed is required"},
        BadInput{"BaseGroupAll", base_line(kBase + "bgroup all"), "bgroup all is the fix's own"},
        BadInput{"BaseGroupOfOthers",
                 chute_preamble(8, 8, 16) +
                     "fix s all chute/base 25 btype 2 seed 1 fill 40\ngroup flow type 1\n"
                     "fix s2 flow chute/base 25 btype 2 seed 1 bgroup flow\n"
                     "pair_style gran/hertz/history 4.0e5 NULL 100.0 0.0 0.5 0\n"
                     "pair_coeff * *\nrun 0\n",
                 "bgroup flow is the fix's own group || bgroup flow holds"},
        BadInput{"BaseGroupWithStrangers",
                 scene_run("",
                           "group flowers type 1\nunfix s\nfix s all chute/base 25 btype 2 "
                           "bgroup flowers\nrun 0\n"),
                 "bgroup flowers holds"},
        // change_box between runs: a tilted box's minimum image is not per axis; a periodic z
        // lets grains leave through the top and fall onto the base
        BadInput{"BoxMadeTriclinicBetweenRuns",
                 scene_run("", "run 0\nchange_box all triclinic\nrun 0\n"),
                 "Fix chute/base does not support triclinic boxes"},
        BadInput{"BoundaryMadePeriodicInZBetweenRuns",
                 scene_run("", "run 0\nchange_box all boundary p p p\nrun 0\n"),
                 "Fix chute/base requires periodic boundaries in x and y and a non-periodic z"},
        // the defaults are the paper's d = m = g = 1 (units lj): in units si they were g = 1 m/s^2
        // and a grain of 1 m, without a word
        BadInput{"UnitsSiWithoutTheScales", in_units("si", base_line(kBase)),
                 "in units si give g, diameter, density"},
        BadInput{"UnitsMetalWithoutDensity",
                 in_units("metal", base_line(kBase + "g 9.81e-20 diameter 1")),
                 "in units metal give density"},
        BadInput{"StationaryWindowNaN", base_line(kBase + "stationary nan 0.01"),
                 "instead of 'nan' || stationary needs a window"},
        BadInput{"StationaryWindowNegative", base_line(kBase + "stationary -5 0.01"),
                 "stationary needs a window"},
        BadInput{"StationaryLimitOne", base_line(kBase + "stationary 2000000 1"),
                 "stationary needs a window"},
        // samples kept grow with the window: 1e12 steps every 1000 would be 32 GB
        // 1 step sampled every 1000 holds one sample: the verdict was "unknown" forever
        BadInput{"StationaryWindowTooFewSamples", base_line(kBase + "stationary 1 0.01"),
                 "never holds the 20 samples the verdict needs"},
        BadInput{"StationaryWindowTooManySamples", base_line(kBase + "stationary 1e12 0.01"),
                 "keeps 1e+09 samples, more than 1e+07"},
        BadInput{"StationaryAutoWindowTooManySamples",
                 scene_run("steady 1 50 0.02", "timestep 1e-9\nrun 2\n"), "would keep"},
        BadInput{"SteadyEveryZero", base_line(kBase + "steady 0 50 0.02"), "steady needs"},
        BadInput{"SteadyWindowOne", base_line(kBase + "steady 1000 1 0.02"), "steady needs"},
        BadInput{"SteadyWindowHuge", base_line(kBase + "steady 1000 2000000 0.02"), "steady needs"},
        BadInput{"SteadyTolNaN", base_line(kBase + "steady 1000 50 nan"),
                 "instead of 'nan' || steady needs"},
        BadInput{"BreathingWindowHuge", base_line(kBase + "breathing 100000 20"),
                 "breathing needs"},
        BadInput{"BreathingThresholdInf", base_line(kBase + "breathing 64 inf"),
                 "instead of 'inf' || breathing needs"},
        BadInput{"UnstableZero", base_line(kBase + "vunstable 0"), "vunstable must be positive"},
        BadInput{"StopSpeedNaN", base_line(kBase + "vstop nan"),
                 "instead of 'nan' || vstop must be positive"},
        BadInput{"UnknownKeyword", base_line(kBase + "roughness 3"), "unknown keyword roughness"},
        BadInput{"KeywordWithoutValue", base_line(kBase + "probe"), "keyword probe needs 1"},
        BadInput{"BaseFileMissing", base_line(kBase + "bfile /nonexistent/base.data 2"),
                 "cannot open data file '/nonexistent/base.data'"},
        BadInput{"BaseFileNoSuchType", base_line(kBase + "bfile " CHUTECORR_DATA_CHUTE " 7"),
                 "no grains of type 7"},
        BadInput{"BaseFileDoesNotTile",
                 base_line(kBase + "bfile " CHUTECORR_DATA_CHUTE " 2 btile 20 10"),
                 "the box 8 x 8 is not a whole number of base tiles 20 x 10"},
        // the tile's size was printed in full (%f): 301 digits for 1e300
        BadInput{"BaseFileTileHuge",
                 base_line(kBase + "bfile " CHUTECORR_DATA_CHUTE " 2 btile 1e300 10"),
                 "the tile 1e+300 x 10 does not divide the data file's box 40 x 20"},
        BadInput{"BaseFileWrongPeriod",
                 base_line(kBase + "bfile " CHUTECORR_DATA_CHUTE " 2 btile 8 8"),
                 "does not divide the data file's box"},
        BadInput{"BaseFileNotData", base_line(kBase + "bfile " CHUTECORR_SOURCE_DIR "/README.md 2"),
                 "data file:"},
        BadInput{"BaseFileIsAFolder", base_line(kBase + "bfile " CHUTECORR_SOURCE_DIR " 2"),
                 "is a folder, not a data file"},
        BadInput{"BaseFileIsAFifo",
                 "shell mkfifo base.fifo\n" + base_line(kBase + "bfile base.fifo 2"),
                 "is a FIFO, not a data file"},
        // a grain far above the box made the seal check's grid that deep (std::length_error)
        BadInput{"BaseFileGrainAboveTheBox",
                 "units lj\natom_style sphere\nboundary p p f\nregion b block 0 8 0 8 -3 2e6\n"
                 "create_box 2 b\ncreate_atoms 2 single 1 1 0\ncreate_atoms 2 single 1 1 1e6\n"
                 "write_data above.data\nclear\n" +
                     base_line(kBase + "bfile above.data 2"),
                 "the base of above.data reaches up to z = 1e+06, above the box (zhi 16)"},
        BadInput{"BaseFileTypeZero", base_line(kBase + "bfile x.data 0"), "bfile type must be"},
        BadInput{"TileWithoutFile", base_line(kBase + "btile 20 10"), "btile needs bfile"},
        BadInput{"TileHalfGiven", base_line(kBase + "bfile x.data 2 btile 20 0"),
                 "btile needs two positive lengths"},
        BadInput{"TileNaN", base_line(kBase + "bfile x.data 2 btile nan 10"),
                 "instead of 'nan' || btile needs two positive lengths"},
        BadInput{"FileWithThickness", base_line(kBase + "bfile x.data 2 bthick 2"),
                 "bfile takes the base as it is"},
        BadInput{"FreezeFixUnfixed", scene_run("", "unfix s_freeze\nrun 10\n"),
                 "its internal fix s_freeze"},
        BadInput{"FreezeStyleUnloaded", scene_run("", "plugin unload fix freeze/chute\nrun 10\n"),
                 "its internal fix s_freeze || Unrecognized fix style"},
        // the frozen base tiles the box it was made for: stretched, the flow leaks through its
        // gaps (both ran to exit 0)
        BadInput{"BoxChangedBetweenRuns",
                 scene_run("", "run 10\nchange_box all x final 0 10 remap\nrun 10\n"),
                 "the box changed in x or y since the fix was defined"},
        BadInput{"BoxDeformedDuringTheRun",
                 scene_run("", "fix D all deform 1 x final 0 10 remap x\nrun 10\n"),
                 "the box changed in x or y since the fix was defined"},
        // a second scene: a second base and gravity twice (caught only by the freeze check,
        // whose message spoke of a fix freeze the user never defined)
        BadInput{"TwoScenes", scene_run("", "fix s2 all chute/base 25 btype 2\nrun 10\n"),
                 "fix s is a chute/base already; a scene has one"}),
    [](const ::testing::TestParamInfo<BadInput> &info) { return std::string(info.param.name); });

INSTANTIATE_TEST_SUITE_P(
    ChuteLayer, HostileInput,
    ::testing::Values(
        BadInput{"EveryZero", layer("every 0 lags 10"), "every must be positive"},
        BadInput{"EveryBeyondInt", layer("every 3000000000 lags 3000000000"),
                 "Expected integer || every must be positive || is out of range"},
        BadInput{"LagZero", layer("every 10 lags 0"), "each lag must be in 1.."},
        BadInput{"LagHuge", layer("every 10 lags 10000000000000"), "each lag must be in 1.."},
        // fitcorr's strain interpolation between neighbouring lags divided by a zero for a
        // repeated lag (exit 0) and chose the wrong pair for lags out of order
        BadInput{"LagRepeated", layer("every 10 lags 10 10"),
                 "lags must increase, each given once: 10 after 10"},
        BadInput{"LagsOutOfOrder", layer("every 10 lags 10 30 20"),
                 "lags must increase, each given once: 20 after 30"},
        BadInput{"TooManyLags",
                 layer("every 1 lags 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 "
                       "24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 "
                       "48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65"),
                 "at most 64 lags"},
        BadInput{"SnapshotsZero", layer("every 10 lags 10 snapshots 0"),
                 "snapshots must be in 1.."},
        BadInput{"SnapshotsHuge", layer("every 10 lags 10 snapshots 2147483647"),
                 "snapshots must be in 1.."},
        BadInput{"IssueLagsAndSnapshots", layer("every 1 lags 2147483647 snapshots 2147483647"),
                 "snapshots must be in 1.."},
        BadInput{"HistoryTooLarge", layer("every 1 lags 1000 2000 3000 4000 5000 snapshots 1000"),
                 "values per grain"},
        BadInput{"BulkCentreNaN", layer("every 10 lags 10 bulk nan 1"),
                 "instead of 'nan' || centre finite"},
        BadInput{"BulkHalfInf", layer("every 10 lags 10 bulk 5 inf"),
                 "instead of 'inf' || half-width must be"},
        BadInput{"BulkHalfNegative", layer("every 10 lags 10 bulk 5 -1"), "half-width must be"},
        BadInput{"ZbaseNaN", layer("every 10 lags 10 zbase nan"),
                 "instead of 'nan' || zbase must be finite"},
        BadInput{"SurfaceZero", layer("every 10 lags 10 surface 0"), "surface count must be"},
        // the 4 x 4 x 10 lattice holds 160 grains: their "top 5000" is all of them
        BadInput{"SurfaceBeyondTheGroup",
                 streaming("compute L all chute/layer every 10 lags 10 "
                           "surface 5000\n"),
                 "surface 5000 asks for at least all 160 grains of group all"},
        BadInput{"SurfaceNegative", layer("every 10 lags 10 surface -3"), "surface count must be"},
        BadInput{"PeratomMaybe", layer("every 10 lags 10 peratom maybe"), "peratom must be yes"},
        BadInput{"HistoryUnfixed", streaming(kLayer + "unfix L_CHUTE_HISTORY\n"),
                 "its history fix L_CHUTE_HISTORY was deleted"},
        // fix dt/reset changes the timestep within a run: a lag of steps is no fixed time
        BadInput{"TimestepChangedWithinARun",
                 streaming(kLayer + "fix dtr all dt/reset 1 NULL 0.02 0.5 units box\n"),
                 "the timestep changed during a run"},
        // 4.1 box lengths a sample look like 0.1 modulo the box: v_x came out as 1 for 41
        BadInput{"SampledTooRarelyForItsSpeed",
                 streaming("velocity all set 41.0 0.0 0.0\n" + kLayer),
                 "a grain moved more than a quarter box length in 10 steps"},
        BadInput{"BoxMadeTriclinicBetweenRuns",
                 streaming(kLayer + "run 20\nchange_box all triclinic\n"),
                 "Compute chute/layer does not support triclinic boxes"},
        BadInput{"BoundaryMadePeriodicInZBetweenRuns",
                 streaming(kLayer + "run 20\nchange_box all boundary p p p\n"),
                 "Compute chute/layer requires a non-periodic z boundary"},
        // the default layer, bulk 0 0.5, is in grain diameters
        BadInput{"UnitsSiWithoutALayer", in_units("si", layer("every 10 lags 10")),
                 "in units si give bulk or surface"},
        // group all holds the frozen base: a layer at the base measured it (17 grains, v_x 0)
        BadInput{"BulkLayerInTheBaseOfGroupAll",
                 scene_run("", "compute L all chute/layer every 10 lags 10 bulk 0 0.5\nrun 0\n"),
                 "frozen base grains of group all"},
        BadInput{"HistoryByHandBadLag", streaming("fix h all chute/history 10 15 snapshots 3\n"),
                 "must be a positive multiple of every"},
        BadInput{"HistoryByHandHuge",
                 streaming("fix h all chute/history 1 2147483647 snapshots 2147483647\n"),
                 "snapshots in 1..1000"}),
    [](const ::testing::TestParamInfo<BadInput> &info) { return std::string(info.param.name); });

INSTANTIATE_TEST_SUITE_P(
    ChuteCorr, HostileInput,
    ::testing::Values(
        BadInput{"UnitsSiWithoutDrAndWidth", in_units("si", corr("")),
                 "in units si give dr, width"},
        BadInput{"DrTiny", corr("dr 1e-12"), "r points up to rmax"},
        // a spacing beyond the range: C(0) alone, said only by fitcorr after the run
        BadInput{"DrBeyondRmax", corr("dr 1.5 rmax 1"), "dr 1.5 exceeds rmax 1: the r grid would"},
        BadInput{"DrBeyondHalfTheBox", corr("dr 1e300"), "exceeds half the box, the default rmax"},
        BadInput{"DrNaN", corr("dr nan"), "instead of 'nan' || dr must be positive"},
        BadInput{"DrInf", corr("dr inf"), "instead of 'inf' || dr must be positive"},
        BadInput{"WidthTinyFft", corr("width 1e-4 method fft"), "width 0.0001 needs an fft grid"},
        BadInput{"WidthHugeFft", corr("width 1e6 method fft"), "exceeds half the box"},
        BadInput{"WidthHugeAuto", corr("width 1e6"), "exceeds half the box"},
        BadInput{"WidthHugeDirect", corr("width 1e6 method direct"), "exceeds half the box"},
        BadInput{"WidthNaN", corr("width nan"), "instead of 'nan' || width must be positive"},
        BadInput{"RmaxNaN", corr("rmax nan"), "instead of 'nan' || rmax must not be negative"},
        BadInput{"RmaxNegative", corr("rmax -1"), "rmax must not be negative"},
        BadInput{"NrZero", corr("nr 0"), "nr must be at least 1"},
        BadInput{"NrHuge", corr("nr 2000000 dr 1e-9"), "more than 1000000"},
        BadInput{"NrAndRmax", corr("nr 3 rmax 1"), "either nr or rmax"},
        BadInput{"TolTooLarge", corr("tol 0.5"), "tol must be in (0, 1e-3)"},
        BadInput{"FftolZero", corr("fftol 0"), "fftol must be in (0, 1e-3)"},
        BadInput{"ComponentsEmpty", corr("components ,"), "components:"},
        BadInput{"MeanUnknown", corr("mean global"), "mean must be instant, none or time"},
        BadInput{"MapNegative", corr("map -1"), "map must not be negative"},
        BadInput{"MapNaN", corr("map nan"), "instead of 'nan'"},
        BadInput{"MapBeyondHalfTheBox", corr("map 100"), "map 100 exceeds half the box"},
        BadInput{"MapWithTheDirectKernel", corr("map 2 method direct"), "map needs method fft"},
        BadInput{"MapTooFine", corr("map 2 width 0.003 fftol 1e-4"), "values per sample"},
        BadInput{"UnknownKeyword", corr("kernel gauss"), "unknown keyword kernel"},
        // C(r) over a plane with a wall would pair grains across it (minimum image, fft grid)
        BadInput{"WallInX",
                 streaming(kLayer + "compute C all chute/corr L\n",
                           "atom_style sphere\nboundary f p f\n"),
                 "requires periodic x and y boundaries"},
        // the plane's lengths are the box's when the compute was defined: a fix deform during
        // the run left C(r) wrapped on the old ones, exit 0
        BadInput{"BoxDeformedDuringTheRun",
                 streaming(kLayer + "compute C all chute/corr L\nfix H all chute/h5 10 5 x.h5 "
                                    "corr C\nfix D all deform 1 x final 0 6 remap x\n"),
                 "the box changed in x or y since the compute was defined"},
        BadInput{"LayerRemoved",
                 streaming(kLayer + "compute C all chute/corr L\nthermo_style custom step "
                                    "c_C[1][2]\nthermo 10\nuncompute L\n"),
                 "compute L no longer exists || Could not find thermo custom compute ID"},
        // the layer defined anew between runs with more lags: its array's columns and the sums
        // were read past their end, a segmentation fault
        BadInput{
            "LayerDefinedAnewWithMoreLags",
            streaming(kLayer + "compute C all chute/corr L\nfix A all ave/time 10 1 10 c_C[*] mode "
                               "vector file a.txt\nrun 20\nuncompute L\n"
                               "compute L all chute/layer every 10 lags 10 20 30 bulk 5 1\n"),
            "compute L now has 3 lags, not the 2 it had when this compute was defined"}),
    [](const ::testing::TestParamInfo<BadInput> &info) { return std::string(info.param.name); });

INSTANTIATE_TEST_SUITE_P(
    ChuteH5, HostileInput,
    ::testing::Values(
        BadInput{"EveryZero",
                 streaming(kLayer + "compute C all chute/corr L\nfix H all chute/h5 0 5 x.h5 corr "
                                    "C\n"),
                 "N (sample every N steps) must be in 1..2147483647, got 0"},
        // 2^31 wrapped to a negative N ("N must be positive"); NaN was said without N's name
        BadInput{"EveryBeyondInt",
                 streaming(kLayer + "compute C all chute/corr L\nfix H all chute/h5 2147483648 5 "
                                    "x.h5 corr C\n"),
                 "N (sample every N steps) must be in 1..2147483647, got 2147483648"},
        BadInput{"EveryNaN",
                 streaming(kLayer + "compute C all chute/corr L\nfix H all chute/h5 nan 5 x.h5 "
                                    "corr C\n"),
                 "N (sample every N steps): Expected integer parameter instead of 'nan'"},
        BadInput{"PerBlockZero",
                 streaming(kLayer + "compute C all chute/corr L\nfix H all chute/h5 10 0 x.h5 corr "
                                    "C\n"),
                 "M (samples per block) must be in 1..2147483647, got 0"},
        BadInput{"PerBlockFractional",
                 streaming(kLayer + "compute C all chute/corr L\nfix H all chute/h5 10 0.5 x.h5 "
                                    "corr C\n"),
                 "M (samples per block): Expected integer parameter instead of '0.5'"},
        // was a segmentation fault: the profiles read atom->radius
        BadInput{"ProfilesWithoutRadii",
                 streaming(kLayer + "compute C all chute/corr L\nfix H all chute/h5 10 5 x.h5 "
                                    "corr C\n",
                           "atom_style atomic\nboundary p p f\n", "mass * 1.0\n"),
                 "the profiles need each grain's radius"},
        // one rank's error (MPI_Abort): its message was lost when the output is a pipe
        BadInput{"BlownUpFlowInTheProfiles",
                 streaming("velocity all set 1e5 0 0\ntimestep 1e-7\n" + kLayer +
                           "compute C all chute/corr L\nfix H all chute/h5 10 5 x.h5 corr C\n"),
                 "beyond the profiles' exact fixed-point range"},
        // a compute defined anew between runs under the same ID: its blocks went into the file
        // under the attributes it was opened with (another lag: a silent wrong lag), or of
        // another shape (a segmentation fault)
        BadInput{
            "LayerDefinedAnewWithOtherLags",
            h5("\nrun 20\nuncompute L\ncompute L all chute/layer every 10 lags 10 30 bulk 5 1"),
            "the lags_steps (the lags) changed since x.h5 was opened"},
        BadInput{
            "LayerDefinedAnewInAnotherLayer",
            h5("\nrun 20\nuncompute L\ncompute L all chute/layer every 10 lags 10 20 bulk 4 1"),
            "layer changed from bulk z 5 half 1 to bulk z 4 half 1 since x.h5 was opened"},
        BadInput{"CorrDefinedAnewWithOtherComponents",
                 h5("\nrun 20\nuncompute C\ncompute C all chute/corr L components xx,yy"),
                 "components changed from xx,xy,xz,yx,yy,yz to xx,yy since x.h5 was opened"},
        BadInput{"HistHuge", h5("hist 2000000000 6"), "hist needs 0..100000 bins"},
        BadInput{"HistNegative", h5("hist -1 6"), "hist needs 0..100000 bins"},
        BadInput{"HistRangeNaN", h5("hist 10 nan"),
                 "instead of 'nan' || hist needs 0..100000 bins"},
        BadInput{"ProfileTiny", h5("profile 1e-9"), "profile bin must be at least 0.001"},
        BadInput{"ProfileNaN", h5("profile nan"),
                 "instead of 'nan' || profile bin must be at least 0.001"},
        BadInput{"ProfileNegative", h5("profile -1"), "profile bin must be at least 0.001"},
        BadInput{"FramesMaybe", h5("frames maybe"), "frames must be yes or no"},
        BadInput{"AttrNaN", h5("attr kn nan"), "instead of 'nan' || attr kn must be finite"},
        BadInput{"AttrContradictsDt", h5("attr dt 5"), "attr dt: the run file's dt is written"},
        BadInput{"AttrContradictsWidth", h5("attr width 2"), "attr width: the run file's width"},
        BadInput{"AttrContradictsSchema", h5("attr schema_version 9"), "attr schema_version:"},
        BadInput{"AttrMissingValue", h5("attr kn"), "keyword attr needs 2"},
        BadInput{"UnknownKeyword", h5("compress 9"), "unknown keyword compress"},
        BadInput{"AppendWithAnotherTimestep",
                 streaming(kLayer + "compute C all chute/corr L\nfix H all chute/h5 10 5 x.h5 "
                                    "corr C\nrun 20\nunfix H\ntimestep 0.02\n"
                                    "fix H2 all chute/h5 10 5 x.h5 corr C mode append\n"),
                 "was written with dt = 0.01, this run has 0.02"},
        // another contact law (here pair zero's cutoff; k_n of a granular style alike): its
        // blocks were appended to the file of the first, exit 0
        BadInput{"AppendWithAnotherContactLaw",
                 streaming(kLayer + "compute C all chute/corr L\nfix H all chute/h5 10 5 x.h5 "
                                    "corr C\nrun 20\nunfix H\npair_style zero 2.0\n"
                                    "pair_coeff * *\n"
                                    "fix H2 all chute/h5 10 5 x.h5 corr C mode append\n"),
                 "was written with contact_law 'zero "},
        BadInput{"ContactLawChangedBetweenRuns",
                 streaming(kLayer + "compute C all chute/corr L\nfix H all chute/h5 10 5 x.h5 "
                                    "corr C\nrun 20\npair_coeff * * 3.0\n"),
                 "Fix chute/h5: contact_law changed from zero "},
        // the file is opened when the fix is defined, and its contact law with it
        BadInput{"PairStyleDefinedAfterTheFile",
                 "plugin load PLUGIN\nunits lj\natom_style sphere\nboundary p p f\n"
                 "lattice sc 1.0\nregion box block 0 4 0 4 0 10\ncreate_box 1 box\n"
                 "create_atoms 1 box\ncomm_modify vel yes\nvelocity all set 1.0 0.0 0.0\n"
                 "timestep 0.01\nfix nve all nve\n" +
                     kLayer +
                     "compute C all chute/corr L\nfix H all chute/h5 10 5 x.h5 corr C\n"
                     "pair_style zero 1.0\npair_coeff * *\nrun 20\n",
                 "the pair style zero is new since x.h5 was opened, which was opened without one"},
        BadInput{"AppendWithOtherLags",
                 streaming(kLayer + "compute C all chute/corr L\nfix H all chute/h5 10 5 x.h5 "
                                    "corr C\nrun 20\nunfix H\nuncompute C\nuncompute L\n"
                                    "compute L2 all chute/layer every 10 lags 10 30 bulk 5 1\n"
                                    "compute C2 all chute/corr L2\n"
                                    "fix H2 all chute/h5 10 5 x.h5 corr C2 mode append\n"),
                 "was written with other lags"},
        // each fix counted its own rows: the second replaced the first's file (overwrite) or
        // wrote over its blocks (append), exit 0
        // a finished file is renamed onto its path: onto a device it replaced the device, a
        // FIFO hung the run's start (its open blocks until something writes into it)
        BadInput{"OverwriteOntoAFifo",
                 streaming(kLayer + "shell mkfifo x.h5\ncompute C all chute/corr L\nfix H all "
                                    "chute/h5 10 5 x.h5 corr C mode overwrite\n"),
                 "cannot write a run file to x.h5: it is a FIFO"},
        BadInput{"AppendOntoAFolder",
                 streaming(kLayer + "shell mkdir x.h5\ncompute C all chute/corr L\nfix H all "
                                    "chute/h5 10 5 x.h5 corr C mode append\n"),
                 "cannot write a run file to x.h5: it is a folder"},
        BadInput{"UnitsSiWithoutAProfileBin",
                 in_units("si", streaming(kLayer + "compute C all chute/corr L dr 0.25 width 0.4\n"
                                                   "fix H all chute/h5 10 5 x.h5 corr C\n")),
                 "in units si give profile"},
        BadInput{"TwoFixesOnOneFile",
                 streaming(kLayer + "compute C all chute/corr L\nfix H all chute/h5 10 5 x.h5 "
                                    "corr C mode overwrite\nfix H2 all chute/h5 10 5 ./x.h5 corr "
                                    "C mode overwrite\n"),
                 "fix H writes ./x.h5 already: give each fix its own file"},
        BadInput{"TimestepChangedMidFile",
                 streaming(kLayer + "compute C all chute/corr L\nfix H all chute/h5 10 5 x.h5 "
                                    "corr C\nrun 20\ntimestep 0.02\n"),
                 "the timestep changed from 0.01 to 0.02"},
        // reset_timestep back between runs: the file's steps went back (4010 ... 5000, then
        // 10 ... 1000) and a block spanned the reset, exit 0
        BadInput{"TimestepResetBackMidFile",
                 streaming(kLayer + "compute C all chute/corr L\nfix H all chute/h5 10 5 x.h5 "
                                    "corr C\nrun 100\nreset_timestep 0\n"),
                 "the run starts at step 0, before step 100 already measured into x.h5"},
        // given twice, the first value was dropped without a word; an empty name failed in HDF5
        // an empty name wrote ".part" and failed at its rename, the .part left in the folder
        BadInput{
            "FileNameEmpty",
            streaming(kLayer + "compute C all chute/corr L\nfix H all chute/h5 10 5 '' corr C\n"),
            "Fix chute/h5: the file name is empty"},
        BadInput{"AttrGivenTwice", h5("attr kn 1e5 attr kn 2e5"), "attr kn is given twice"},
        BadInput{"AttrNameNotAWord", h5("attr ' ' 5"), "attr name must be a word"},
        BadInput{"AttrThetaOfTheScene",
                 scene_run("",
                           "compute L all chute/layer every 10 lags 10 bulk 2 1\n"
                           "compute C all chute/corr L\n"
                           "fix H all chute/h5 10 5 x.h5 corr C attr theta 99\nrun 10\n"),
                 "attr theta: the run file's theta is written from the scene"},
        // the scene removed between runs: the blocks after it (no gravity, a base no longer
        // frozen) went into the file under its theta; defined after the file: a file without
        // theta, its blocks with gravity
        BadInput{"SceneRemovedBetweenRuns",
                 scene_run("",
                           "compute L all chute/layer every 10 lags 10 bulk 2 1\n"
                           "compute C all chute/corr L\n"
                           "fix H all chute/h5 10 5 x.h5 corr C\nrun 20\nunfix s\nrun 20\n"),
                 "the scene's theta is gone (fix chute/base removed?) since x.h5 was opened"},
        BadInput{"SceneDefinedAfterTheFile",
                 chute_preamble(8, 8, 16) +
                     "timestep 1e-4\ncompute L all chute/layer every 10 lags 10 bulk 2 1\n"
                     "compute C all chute/corr L\nfix H all chute/h5 10 5 x.h5 corr C\n"
                     "fix s all chute/base " +
                     kBase +
                     "\npair_style gran/hertz/history 4.0e5 NULL 100.0 0.0 0.5 0\npair_coeff * "
                     "*\nfix i all nve/sphere\nrun 20\n",
                 "the scene's theta is new since x.h5 was opened"}),
    [](const ::testing::TestParamInfo<BadInput> &info) { return std::string(info.param.name); });

// commands chute/numbers and chute/choice (inputs/chute.in's check of its -var numbers and
// words): each failure names the variable; LAMMPS itself said "Variable evaluation before
// simulation box is defined" for a word where a number belongs
INSTANTIATE_TEST_SUITE_P(
    ChuteNumbers, HostileInput,
    ::testing::Values(
        BadInput{"NoName", "plugin load PLUGIN\nchute/numbers\n", "expected variable names"},
        BadInput{"Undefined", "plugin load PLUGIN\nchute/numbers h\n",
                 "chute/numbers: no variable h is defined"},
        BadInput{"AWord", "plugin load PLUGIN\nvariable h index nan\nchute/numbers h\n",
                 "chute/numbers: variable h is 'nan': not a number"},
        BadInput{"BeyondADouble", "plugin load PLUGIN\nvariable dt index 1e400\nchute/numbers dt\n",
                 "variable dt is '1e400': 1e400 is beyond the range of a double"},
        // each number finite, the arithmetic beyond a double: LAMMPS evaluated it to inf
        BadInput{"ArithmeticBeyondADouble",
                 "plugin load PLUGIN\nvariable h index 1e308*10\nchute/numbers h\n",
                 "variable h is '1e308*10': it evaluates to inf"},
        BadInput{"Empty", "plugin load PLUGIN\nvariable n string ''\nchute/numbers n\n",
                 "variable n is '': empty, not a number"},
        BadInput{"AtomStyle", "plugin load PLUGIN\nvariable q atom 1\nchute/numbers q\n",
                 "variable q holds no text to read as a number"},
        // arithmetic of numbers passes; a later name that holds a word still fails
        BadInput{"ArithmeticPassesThenAWordFails",
                 "plugin load PLUGIN\nvariable a index 2*10\nvariable b index 20d\n"
                 "chute/numbers a b\n",
                 "variable b is '20d': not a number"},
        // command chute/choice (chute.in's word variables): LAMMPS's if said "Invalid Boolean
        // syntax" of a number compared with a word
        BadInput{"ChoiceNoWords", "plugin load PLUGIN\nvariable c index a\nchute/choice c\n",
                 "expected a variable name and its words"},
        BadInput{"ChoiceUndefined", "plugin load PLUGIN\nchute/choice c a b\n",
                 "chute/choice: no variable c is defined"},
        BadInput{"ChoiceNoneOfItsWords",
                 "plugin load PLUGIN\nvariable c index 0\nchute/choice c typical stiff\n",
                 "chute/choice: variable c is '0': not one of typical, stiff"},
        BadInput{"ChoiceIsExact",
                 "plugin load PLUGIN\nvariable c index Stiff\nchute/choice c typical stiff\n",
                 "variable c is 'Stiff': not one of typical, stiff"}),
    [](const ::testing::TestParamInfo<BadInput> &info) { return std::string(info.param.name); });
