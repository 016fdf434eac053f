// fix chute/base in LAMMPS: the scene, its physics over short runs, MPI, and bad input.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "lmp_runner.h"

namespace {

// A small scene: 8 x 8 base, 200 flowing grains, the paper's contact law (see inputs/chute.in).
std::string small_scene(double theta, const std::string &extra = "", double zhi = 16) {
  return chute_preamble(8, 8, zhi) +
         "group flow type 1\n"
         "fix scene flow chute/base " +
         std::to_string(theta) + " btype 2 seed 4242 fill 200 steady 500 8 0.02 " + extra +
         "\n"
         "pair_style gran/hertz/history 4.0e5 NULL 100.0 0.0 0.5 0\npair_coeff * *\n"
         "neighbor 0.2 bin\nneigh_modify delay 0 every 1 check yes exclude type 2 2\n"
         "timestep 1.0e-4\nfix integrate flow nve/sphere\n"
         "thermo_modify lost error\n"
         "variable nflow equal count(flow)\nvariable nbase equal count(chute_base)\n";
}

}  // namespace

TEST(ChuteBase, SceneHasTheRequestedCounts) {
  LmpRun r = run_lmp(small_scene(25) +
                     "print \"RESULT nflow ${nflow}\"\nprint \"RESULT nbase ${nbase}\"\n"
                     "print \"RESULT natoms $(atoms)\"\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.result("nflow"), 200);
  EXPECT_GE(r.result("nbase"), 64);  // default coverage 1 per unit area on 8 x 8
  EXPECT_EQ(r.result("natoms"), r.result("nflow") + r.result("nbase"));
}

TEST(ChuteBase, CountAllMakesTheFillCountIncludeTheBase) {
  LmpRun r = run_lmp(small_scene(25, "count all") +
                     "print \"RESULT nflow ${nflow}\"\nprint \"RESULT nbase ${nbase}\"\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GE(r.result("nbase"), 64);
  EXPECT_EQ(r.result("nflow") + r.result("nbase"), 200);
}

TEST(ChuteBase, HeightKeywordFillsFromPackingFraction) {
  // N = h * A * packing / (pi d^3 / 6) = 5 * 64 * 0.5 / 0.5236 = 305.6 -> 306
  LmpRun r = run_lmp(chute_preamble(8, 8, 20) +
                     "fix s all chute/base 25 btype 2 seed 3 height 5 packing 0.5\n"
                     "variable n equal count(all)-count(chute_base)\nprint \"RESULT n ${n}\"\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.result("n"), std::lround(5 * 64 * 0.5 / (M_PI / 6)));
}

TEST(ChuteBase, FromRestTheFlowMovesDownslopeSpeedsUpAndTheBaseStaysPut) {
  LmpRun r = run_lmp(small_scene(25) +
                     "compute bd chute_base displace/atom\n"
                     "compute bmax chute_base reduce max c_bd[4]\n"
                     "thermo_style custom step f_scene[3] c_bmax\n"
                     "run 2000\nprint \"RESULT vx1 $(f_scene[3])\"\n"
                     "run 2000\nprint \"RESULT vx2 $(f_scene[3])\"\n"
                     "print \"RESULT vy2 $(vcm(flow,y))\"\n"
                     "print \"RESULT base_moved $(c_bmax)\"\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(r.result("vx1"), 0.0);
  EXPECT_GT(r.result("vx2"), r.result("vx1"));
  // free fall along the slope bounds the speed: g sin(theta) t
  EXPECT_LT(r.result("vx2"), std::sin(25 * M_PI / 180) * 0.4 + 1e-9);
  EXPECT_LT(std::fabs(r.result("vy2")), 0.1 * r.result("vx2"));
  EXPECT_EQ(r.result("base_moved"), 0.0);
}

namespace {
// 2e4 steps of a settled pile: no atom lost, none through the base.
void check_no_loss(int nprocs) {
  LmpRun r = run_lmp(small_scene(24) +
                         "variable zmin equal bound(flow,zmin)\n"
                         "variable natoms0 equal $(atoms)\n"
                         "run 20000\n"
                         "print \"RESULT lost $(v_natoms0-atoms)\"\n"
                         "print \"RESULT zmin ${zmin}\"\n"
                         "print \"RESULT vx $(f_scene[3])\"\n",
                     nprocs);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.result("lost"), 0);
  EXPECT_GT(r.result("zmin"), 0.0);  // every flowing grain above the base's top centres
  EXPECT_GT(r.result("vx"), 0.0);
}
}  // namespace

TEST(ChuteBase, NoAtomLostOver20000StepsSerial) {
  check_no_loss(1);
}
TEST(ChuteBase, NoAtomLostOver20000StepsTwoRanks) {
  check_no_loss(2);
}

TEST(ChuteBase, SameSceneOnOneAndTwoRanks) {
  // The scene is generated identically on every rank, whatever the decomposition.
  std::string in = small_scene(25) +
                   "variable sx equal xcm(all,x)\nvariable sz equal xcm(all,z)\n"
                   "print \"RESULT n $(atoms)\"\nprint \"RESULT xcm ${sx}\"\n"
                   "print \"RESULT zcm ${sz}\"\n";
  LmpRun a = run_lmp(in, 1), b = run_lmp(in, 2);
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_EQ(a.result("n"), b.result("n"));
  EXPECT_NEAR(a.result("xcm"), b.result("xcm"), 1e-9);
  EXPECT_NEAR(a.result("zcm"), b.result("zcm"), 1e-9);
}

TEST(ChuteBase, NotCreatedAgainFromADataFile) {
  LmpRun r = run_lmp(small_scene(25) + "write_data scene.data nocoeff\nclear\n" +
                     "plugin load PLUGIN\natom_style sphere\nboundary p p fm\nnewton off\n"
                     "comm_modify vel yes\nread_data scene.data\n"
                     "fix scene all chute/base 25 btype 2 seed 99 fill 200\n"
                     "print \"RESULT n $(atoms)\"\nprint \"RESULT nb $(count(chute_base))\"\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.result("n"), 200 + r.result("nb"));
  EXPECT_GE(r.result("nb"), 64);
}

// A pile made to dilate periodically (fix move wiggle of every flowing grain in z, amplitude A,
// period T): the breathing detector reports T and the height's amplitude 2 A (the height is twice
// the mean grain height); the same scene flowing freely reports none.
TEST(ChuteBase, BreathingDetectorFindsAForcedDilationAndNothingInAFreeFlow) {
  const double amplitude = 0.3, period = 0.16;  // 16 samples of 100 steps
  std::string scene = chute_preamble(8, 8, 16) +
                      "group flow type 1\n"
                      "fix scene flow chute/base 25 btype 2 seed 4242 fill 200 steady 100 8 0.02 "
                      "breathing 128 20\n"
                      "pair_style gran/hertz/history 4.0e5 NULL 100.0 0.0 0.5 0\npair_coeff * *\n"
                      "neighbor 0.2 bin\nneigh_modify delay 0 every 1 check yes exclude type 2 2\n"
                      "timestep 1.0e-4\nthermo_modify lost error\n";
  LmpRun forced = run_lmp(scene + "run 3000\nfix osc flow move wiggle NULL NULL " +
                          std::to_string(amplitude) + " " + std::to_string(period) +
                          "\nrun 14000\n"
                          "print \"RESULT period $(f_scene[9])\"\n"
                          "print \"RESULT amplitude $(f_scene[10])\"\n");
  ASSERT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_NEAR(forced.result("period"), period, 0.03 * period);
  EXPECT_NEAR(forced.result("amplitude"), 2 * amplitude, 0.2 * 2 * amplitude);
  EXPECT_NE(forced.output.find("breathing mode"), std::string::npos);
  LmpRun free = run_lmp(scene +
                        "fix integrate flow nve/sphere\nrun 17000\n"
                        "print \"RESULT period $(f_scene[9])\"\n");
  ASSERT_EQ(free.exit_code, 0) << free.output;
  EXPECT_EQ(free.result("period"), 0.0);
  EXPECT_EQ(free.output.find("breathing mode"), std::string::npos);
}

TEST(ChuteBase, StoppedBelowReposeAndSteadyIndicatorReportsIt) {
  // At 5 degrees a pile on a rough base cannot flow: the state must become "stopped" (4).
  LmpRun r = run_lmp(small_scene(5, "", 9) +
                     "thermo 5000\nthermo_style custom step f_scene[3] f_scene[8]\n"
                     "run 150000\nprint \"RESULT state $(f_scene[8])\"\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.result("state"), 4);
}

// --- bad input: a LAMMPS ERROR naming the problem, never a crash ---------------------------

class ChuteBaseBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(ChuteBaseBadInput, EndsInAnErrorThatNamesTheProblem) {
  expect_lammps_error(run_lmp(GetParam().input), GetParam().message);
}

namespace {
std::string fix_line(const std::string &args) {
  return chute_preamble(8, 8, 16) + "fix s all chute/base " + args + "\n";
}
}  // namespace

INSTANTIATE_TEST_SUITE_P(
    Malformed, ChuteBaseBadInput,
    ::testing::Values(
        BadInput{"MissingTheta", fix_line(""), "expected the angle theta"},
        BadInput{"ThetaNotANumber", fix_line("steep btype 2 seed 1"), "Expected floating point"},
        BadInput{"Theta90", fix_line("90 btype 2 seed 1"), "theta must be in [0, 90)"},
        BadInput{"NegativeTheta", fix_line("-5 btype 2 seed 1"), "theta must be in [0, 90)"},
        BadInput{"BreathingWindowTooShort", fix_line("25 btype 2 seed 1 breathing 8 20"),
                 "breathing needs Nwindow = 0 (off) or >= 32"},
        BadInput{"BreathingThresholdBelowOne", fix_line("25 btype 2 seed 1 breathing 64 0.5"),
                 "breathing needs Nwindow = 0 (off) or >= 32"},
        BadInput{"BreathingMissingValue", fix_line("25 btype 2 seed 1 breathing 64"),
                 "keyword breathing needs 2 value(s)"},
        BadInput{"UnknownKeyword", fix_line("25 btype 2 seed 1 colour red"),
                 "unknown keyword colour"},
        BadInput{"MissingValue", fix_line("25 btype 2 seed"), "keyword seed needs 1 value"},
        BadInput{"NegativeDiameter", fix_line("25 btype 2 seed 1 diameter -1"),
                 "diameter must be positive"},
        BadInput{"ZeroCoverage", fix_line("25 btype 2 seed 1 bcover 0"), "bcover must be positive"},
        BadInput{"ZeroGravity", fix_line("25 btype 2 seed 1 g 0"), "g must be positive"},
        BadInput{"BadType", fix_line("25 btype 7 seed 1"), "btype 7 is not an atom type"},
        BadInput{"SameTypes", fix_line("25 btype 1 seed 1"), "type and btype must differ"},
        BadInput{"FillAndHeight", fix_line("25 btype 2 seed 1 fill 10 height 3"),
                 "either fill or height"},
        BadInput{"NoSeed", fix_line("25 btype 2"), "seed is required"},
        BadInput{"CountNeitherFlowingNorAll", fix_line("25 btype 2 seed 1 fill 100 count base"),
                 "count must be flowing or all, got base"},
        BadInput{"CountAllLeavesNoFlowingGrains", fix_line("25 btype 2 seed 1 fill 50 count all"),
                 "leaves no flowing grains"},
        BadInput{"TooManyGrains", fix_line("25 btype 2 seed 1 fill 5000"), "need a box up to z"},
        BadInput{"BaseBelowBox",
                 "plugin load PLUGIN\natom_style sphere\nboundary p p fm\n"
                 "region box block 0 8 0 8 -0.5 10\ncreate_box 2 box\n"
                 "fix s all chute/base 25 btype 2 seed 1\n",
                 "box zlo"},
        BadInput{"WrongAtomStyle",
                 "plugin load PLUGIN\natom_style atomic\nboundary p p fm\n"
                 "region box block 0 8 0 8 -3 10\ncreate_box 2 box\n"
                 "fix s all chute/base 25 btype 2 seed 1\n",
                 "requires atom_style sphere"},
        BadInput{"NonPeriodicX",
                 "plugin load PLUGIN\natom_style sphere\nboundary f p fm\n"
                 "region box block 0 8 0 8 -3 10\ncreate_box 2 box\n"
                 "fix s all chute/base 25 btype 2 seed 1\n",
                 "periodic boundaries in x and y"},
        BadInput{"PeriodicZ",
                 "plugin load PLUGIN\natom_style sphere\nboundary p p p\n"
                 "region box block 0 8 0 8 -3 10\ncreate_box 2 box\n"
                 "fix s all chute/base 25 btype 2 seed 1\n",
                 "non-periodic z boundary"},
        BadInput{"SecondFreezeFix",
                 chute_preamble(8, 8, 16) +
                     "group g type 1\nfix f g freeze\n"
                     "fix s all chute/base 25 btype 2 seed 1 fill 10\n"
                     "pair_style gran/hertz/history 4.0e5 NULL 100.0 0.0 0.5 0\npair_coeff * *\n"
                     "run 0\n",
                 // ours (29 Sep 2021), or the granular pair style's own check (2023 on)
                 "another fix freeze || Only one fix freeze"}),
    [](const ::testing::TestParamInfo<BadInput> &info) { return std::string(info.param.name); });

TEST(ChuteBase, AnUnstableTimestepStopsWithAClearError) {
  // dt = 1e-2 is 100 x the paper's for k_n = 2e5: contacts are not resolved and grains fly off
  std::string in = small_scene(25);
  in.replace(in.find("timestep 1.0e-4"), 15, "timestep 1.0e-2");
  expect_lammps_error(run_lmp(in + "run 20000\n"), "the integration is unstable");
}

TEST(ChuteBase, FarAboveReposeTheIndicatorSaysAccelerating) {
  // At 40 degrees no steady flow exists: the state must read "accelerating" (2).
  LmpRun r = run_lmp(small_scene(40, "", 9) +
                     "run 60000\nprint \"RESULT state $(f_scene[8])\"\n"
                     "print \"RESULT drift $(f_scene[7])\"\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.result("state"), 2);
  EXPECT_GT(r.result("drift"), 0.02);
}

// The authors' base (bfile): LAMMPS bench/data.chute's type-2 grains, tiled 1 x 2 onto the paper's
// 20 d x 20 d in the file's z frame; the totals count it (count all). Checked against the file
// itself: 912 grains on 40 x 20 are 456 per 20 x 20, centres in [0, 1.18]; the flowing grains
// start above the base and none of them overlaps it (brute force over the written data file).
TEST(ChuteBase, AuthorsBaseFromTheBenchmarkDataFile) {
  LmpRun r = run_lmp(
      chute_preamble(20, 20, 30) +
      "fix s all chute/base 25 btype 2 seed 4 fill 1500 count all bfile " CHUTECORR_DATA_CHUTE
      " 2 btile 20 10\n"
      "group b type 2\ngroup f type 1\n"
      "variable zmin equal bound(b,zmin)\nvariable zmax equal bound(b,zmax)\n"
      "variable fmin equal bound(f,zmin)\n"
      "print \"RESULT nbase $(count(b))\"\nprint \"RESULT nflow $(count(f))\"\n"
      "print \"RESULT zmin ${zmin}\"\nprint \"RESULT zmax ${zmax}\"\n"
      "print \"RESULT fmin ${fmin}\"\nwrite_data scene.data\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.result("nbase"), 456);
  EXPECT_EQ(r.result("nbase") + r.result("nflow"), 1500);
  EXPECT_NEAR(r.result("zmin"), 0.0, 1e-4);
  EXPECT_NEAR(r.result("zmax"), 1.18034, 1e-4);
  EXPECT_GE(r.result("fmin"), r.result("zmax") + 0.5 - 1e-9);
  // no flowing grain overlaps a base grain, across the periodic seams too
  std::ifstream in(r.dir + "/scene.data");
  std::string line;
  std::vector<std::array<double, 4>> base, flow;
  bool atoms = false;
  while (std::getline(in, line)) {
    if (line.rfind("Atoms", 0) == 0) {
      atoms = true;
      continue;
    }
    if (line.rfind("Velocities", 0) == 0) break;
    std::istringstream w(line);
    double id, type, d, rho, x, y, z;
    if (atoms && (w >> id >> type >> d >> rho >> x >> y >> z))
      (type == 2 ? base : flow).push_back({x, y, z, d});
  }
  ASSERT_EQ(base.size(), 456u);
  auto mi = [](double d) { return d - 20.0 * std::nearbyint(d / 20.0); };
  for (const auto &f : flow)
    for (const auto &b : base) {
      double dx = mi(f[0] - b[0]), dy = mi(f[1] - b[1]), dz = f[2] - b[2];
      ASSERT_GE(dx * dx + dy * dy + dz * dz, 0.25 * (f[3] + b[3]) * (f[3] + b[3]) - 1e-9);
    }
}

// The stationarity verdict (vector element 13) and its drifts: known once the window is full, and
// kept through a restart file (a chunked run does not start its window anew). A pile falling from
// rest onto the base accelerates over these 0.3 tau0: "relaxing", with <v_x> drifting upward.
TEST(ChuteBase, StationarityVerdictAfterAFullWindowAndAcrossARestart) {
  LmpRun r = run_lmp(small_scene(25, "steady 100 8 0.02 stationary 2500 0.01") +
                     "thermo_style custom step f_scene[13] f_scene[14]\nthermo 500\n"
                     "run 1000\nprint \"RESULT early $(f_scene[13])\"\n"
                     "run 2000\nprint \"RESULT verdict $(f_scene[13])\"\n"
                     "print \"RESULT vxdrift $(f_scene[14])\"\n"
                     "print \"RESULT vxerr $(f_scene[15])\"\nwrite_restart s.restart\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.result("early"), 0);    // window not full: unknown
  EXPECT_EQ(r.result("verdict"), 2);  // relaxing
  EXPECT_GT(r.result("vxdrift"), 0);
  EXPECT_GT(r.result("vxdrift"), 2 * r.result("vxerr"));
  // from the restart file: the window is there at once (100 more steps, one new sample)
  LmpRun next =
      run_lmp("plugin load PLUGIN\nread_restart " + r.dir +
              "/s.restart\ngroup flow type 1\n"
              "fix scene flow chute/base 25 btype 2 steady 100 8 0.02 stationary 2500 0.01\n"
              "pair_style gran/hertz/history 4.0e5 NULL 100.0 0.0 0.5 0\npair_coeff * *\n"
              "neigh_modify exclude type 2 2\ntimestep 1.0e-4\nfix integrate flow nve/sphere\n"
              "run 100\nprint \"RESULT verdict $(f_scene[13])\"\n");
  ASSERT_EQ(next.exit_code, 0) << next.output;
  EXPECT_NE(next.result("verdict"), 0);
}

// Base grains deleted between runs open the seal checked when the scene was made; the leak that
// follows was blamed on soft contacts. The fix now says the base lost grains, at the next run.
TEST(ChuteBase, BaseGrainsDeletedBetweenRunsAreSaid) {
  LmpRun r = run_lmp(small_scene(25) +
                     "run 100\nrun 100\nregion half block 0 4 INF INF INF INF\n"
                     "group gone region half\ngroup gonebase intersect gone chute_base\n"
                     "print \"RESULT deleted $(count(gonebase))\"\n"
                     "delete_atoms group gonebase\nrun 100\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double deleted = r.result("deleted");
  ASSERT_GT(deleted, 0);
  const std::string said =
      std::to_string(static_cast<long>(deleted)) + " fewer than at the first run";
  const size_t at = r.output.find(said);
  ASSERT_NE(at, std::string::npos) << r.output;
  // said once, at the run after the deletion (the second run, same base, said nothing)
  const size_t first = r.output.find("fewer than at the first run");
  EXPECT_EQ(r.output.find("fewer than at the first run", first + 1), std::string::npos);
  EXPECT_GT(at, r.output.find("RESULT deleted"));
}

// A window from the pile's height shorter than 19 of steady's intervals never holds the verdict's
// 20 samples: it said "unknown" for ever without a word. Now a warning, once; an explicit window
// that short is an error (HostileInput StationaryWindowTooFewSamples).
TEST(ChuteBase, AWindowFromHTooShortForAVerdictIsSaidOnce) {
  LmpRun r = run_lmp(small_scene(25, "steady 20000 2 0.02") +
                     "thermo_style custom step f_scene[1] f_scene[13]\nthermo 20000\n"
                     "run 80000\nprint \"RESULT verdict $(f_scene[13])\"\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string said = "never holds the 20 samples the verdict needs";
  const size_t first = r.output.find(said);
  ASSERT_NE(first, std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(said, first + 1), std::string::npos) << r.output;
  EXPECT_EQ(r.result("verdict"), 0);
  // the default sampling (every 1000 steps at h of a few d: 20 samples span 1.9e4 steps) says
  // nothing (the test of the verdict above: steady 100)
  LmpRun quiet = run_lmp(small_scene(25, "steady 1000 8 0.02") + "run 20000\n");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.output;
  EXPECT_EQ(quiet.output.find(said), std::string::npos) << quiet.output;
}

// A state continued from a restart file at another angle (or timestep, or contact law) is a pile
// that relaxes: the restored window, of the old scene, said "stationary" (or "relaxing") of it
// until it slid past. The window now starts afresh, with a warning; the same scene keeps it (test
// above).
TEST(ChuteBase, ARestartInAnotherSceneStartsTheVerdictAfresh) {
  LmpRun r = run_lmp(small_scene(25, "steady 100 8 0.02 stationary 2500 0.01") +
                     "thermo 500\nrun 3000\nprint \"RESULT verdict $(f_scene[13])\"\n"
                     "write_restart s.restart\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_NE(r.result("verdict"), 0);
  auto continued = [&](const char *theta, const char *dt,
                       const char *contact = "4.0e5 NULL 100.0 0.0 0.5 0") {
    return run_lmp("plugin load PLUGIN\nread_restart " + r.dir +
                   "/s.restart\ngroup flow type 1\n"
                   "fix scene flow chute/base " +
                   theta +
                   " btype 2 steady 100 8 0.02 stationary 2500 0.01\n"
                   "pair_style gran/hertz/history " +
                   contact +
                   "\npair_coeff * *\n"
                   "neigh_modify exclude type 2 2\ntimestep " +
                   dt + "\nfix integrate flow nve/sphere\nrun 100\n" +
                   print_results({{"verdict", "f_scene[13]"}}));
  };
  LmpRun tilted = continued("24", "1.0e-4");
  ASSERT_EQ(tilted.exit_code, 0) << tilted.output;
  EXPECT_NE(tilted.output.find("ran at theta 25 and g 1, this scene's are 24 and 1"),
            std::string::npos)
      << tilted.output;
  EXPECT_EQ(tilted.result("verdict"), 0);
  LmpRun faster = continued("25", "2.0e-4");
  ASSERT_EQ(faster.exit_code, 0) << faster.output;
  EXPECT_NE(faster.output.find("ran at timestep 0.0001, this run's is 0.0002"), std::string::npos)
      << faster.output;
  EXPECT_EQ(faster.result("verdict"), 0);
  // a softer contact (the stiffness study's kn / 10) or another friction: another state
  for (const char *contact : {"4.0e4 NULL 100.0 0.0 0.5 0", "4.0e5 NULL 100.0 0.0 0.3 0"}) {
    LmpRun softer = continued("25", "1.0e-4", contact);
    ASSERT_EQ(softer.exit_code, 0) << softer.output;
    EXPECT_NE(softer.output.find("ran under another contact law (pair style gran/hertz/history"),
              std::string::npos)
        << softer.output;
    EXPECT_EQ(softer.result("verdict"), 0) << contact;
  }
  LmpRun same = continued("25", "1.0e-4");
  ASSERT_EQ(same.exit_code, 0) << same.output;
  EXPECT_EQ(same.output.find("verdict starts afresh"), std::string::npos) << same.output;
  EXPECT_NE(same.result("verdict"), 0);
}

// reset_timestep between runs: the verdict's window held samples of the old time line, and a
// drift across the jump would be meaningless; the windows start afresh, with a warning.
TEST(ChuteBase, AResetTimestepStartsTheVerdictAfresh) {
  LmpRun r = run_lmp(small_scene(25, "steady 100 8 0.02 stationary 2500 0.01") +
                     "thermo 500\nrun 3000\nprint \"RESULT before $(f_scene[13])\"\n"
                     "reset_timestep 0\nrun 1000\nprint \"RESULT after $(f_scene[13])\"\n"
                     "run 2000\nprint \"RESULT later $(f_scene[13])\"\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.result("before"), 2);  // relaxing, as in the test above
  EXPECT_EQ(r.result("after"), 0);   // 1000 steps of the new time line: the window not full
  EXPECT_NE(r.result("later"), 0);   // 3000: full again
  EXPECT_NE(r.output.find("step 100 follows step 3000 (the timestep was reset)"), std::string::npos)
      << r.output;
}

// A new fill starts loose (its height about three times the settled one): the verdict's window
// follows the settling pile's h instead of keeping the first height's, ~10x too long.
TEST(ChuteBase, AFreshFillGetsAVerdictWithinTheSettledPilesWindow) {
  // 200 grains on 8 d x 8 d settle to h ~ 3 d: window 200 tau0 (3/20)^2 = 4.5 tau0; the loose
  // fill's h ~ 15 d would give 110 tau0
  LmpRun r = run_lmp(small_scene(25) +
                     "thermo_style custom step f_scene[1] f_scene[13]\n"
                     "thermo 10000\nrun 150000\n"
                     "print \"RESULT h $(f_scene[1])\"\n"
                     "print \"RESULT verdict $(f_scene[13])\"\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_LT(r.result("h"), 6);
  EXPECT_NE(r.result("verdict"), 0)
      << "no verdict after 15 tau0: the window kept the loose fill's h";
}
