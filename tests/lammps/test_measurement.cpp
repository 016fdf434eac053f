// compute chute/layer, compute chute/corr and fix chute/h5 in LAMMPS, on motions with known
// answers, across restarts, kills and rank counts, and with bad input (the user's script,
// inputs/chute.in, is test_input_script.cpp's).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <tuple>

#include "correlation.h"
#include "lmp_runner.h"
#include "runfile.h"

namespace {

// Free-streaming grains on a simple cubic lattice (no forces): every grain keeps its velocity,
// v_x = 40 + 0.5 z (a uniform translation plus a linear shear), v_y = 3. Box 4 x 4 x 10. At
// timestep 0.001 a grain moves about 0.1 box length in 10 steps: sampled every 10 steps, as most
// cases are, it is followed exactly (at 0.01 it moved 1.06 box lengths a sample, which the
// history cannot follow, and stops on).
std::string free_streaming(const std::string &extra_head = "") {
  return "plugin load PLUGIN\nunits lj\natom_style sphere\nboundary p p f\n" + extra_head +
         "lattice sc 1.0\nregion box block 0 4 0 4 0 10\ncreate_box 1 box\ncreate_atoms 1 box\n"
         "pair_style zero 1.0\npair_coeff * *\ncomm_modify vel yes\n"
         "neigh_modify delay 0 every 1 check yes\n"
         "variable vx atom 40.0+0.5*z\nvelocity all set v_vx 3.0 0.0\n"
         "timestep 0.001\nfix nve all nve\nthermo 10000\n";
}

double rel(double a, double b) {
  return std::fabs(a - b) / std::max(std::fabs(b), 1e-300);
}

}  // namespace

TEST(Layer, ExactVelocitiesAfterMoreThan512BoxTraversals) {
  // 60000 steps of dt 0.001 at v_x >= 40: 600 box lengths, past the 10-bit image flags.
  LmpRun r =
      run_lmp(free_streaming() +
              "compute L all chute/layer every 1 lags 1 100 1000 bulk 5 1.1\n"
              "compute T all chute/layer every 1 lags 1000 bulk 5 0.4\n"
              "thermo_style custom step c_L[3][2] c_T[1][2]\n"
              "run 60000\n"
              "print \"RESULT traversals $(40.0*time/4.0)\"\n"
              "print \"RESULT n $(c_L[3][1])\"\n"
              "print \"RESULT vx $(c_L[3][2]:%.15g)\"\nprint \"RESULT vy $(c_L[3][3]:%.15g)\"\n"
              "print \"RESULT u2x $(c_L[3][5]:%.15g)\"\nprint \"RESULT u2y $(c_L[3][6]:%.15g)\"\n"
              "print \"RESULT u2x_short $(c_L[1][5]:%.15g)\"\n"
              "print \"RESULT tn $(c_T[1][1])\"\nprint \"RESULT tvx $(c_T[1][2]:%.15g)\"\n"
              "print \"RESULT tu2x $(c_T[1][5]:%.15g)\"\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(r.result("traversals"), 512);
  // layer z in {4, 5, 6}: mean v_x = 40 + 0.5 * 5, <u_x^2> = 0.25 var(z) = 1/6
  EXPECT_EQ(r.result("n"), 48);
  EXPECT_LT(rel(r.result("vx"), 42.5), 1e-10);
  EXPECT_LT(rel(r.result("vy"), 3.0), 1e-10);
  EXPECT_LT(rel(r.result("u2x"), 1.0 / 6.0), 1e-9);
  EXPECT_LT(rel(r.result("u2x_short"), 1.0 / 6.0), 1e-9);
  EXPECT_LT(r.result("u2y"), 1e-16);
  // a layer with z = 5 only is a rigid translation: u = 0, vbar = the velocity
  EXPECT_EQ(r.result("tn"), 16);
  EXPECT_LT(rel(r.result("tvx"), 42.5), 1e-10);
  EXPECT_LT(r.result("tu2x"), 1e-16);
}

TEST(Layer, GrainsThatJoinTheGroupBetweenRunsGetExactLagVelocities) {
  // The group is redefined between runs. Grains that join it after 150 steps (1.6 box lengths
  // of travel unfollowed) and grains that leave it for 50 steps and come back must give
  // the exact lag velocities again once a lag has passed; the minimum-image step from where they
  // were last followed spans box lengths (before: "a grain moved more than a quarter box").
  LmpRun r = run_lmp(
      free_streaming() +
      "region left block 0 2 INF INF INF INF\ngroup g region left\n"
      "compute L g chute/layer every 1 lags 100 bulk 5 1.1\n"
      "thermo_style custom step c_L[1][1]\nthermo 10\n"
      "run 150\ngroup g clear\ngroup g type 1\nrun 50\n" +
      print_results({{"n_joined", "c_L[1][1]"}, {"vx_joined", "c_L[1][2]"}}) + "run 100\n" +
      print_results({{"n_all", "c_L[1][1]"}, {"vx_all", "c_L[1][2]"}, {"u2x_all", "c_L[1][5]"}}) +
      "group g clear\ngroup g id 1:80\nrun 50\ngroup g type 1\nrun 50\n" +
      print_results(
          {{"n_back", "c_L[1][1]"}, {"vx_back", "c_L[1][2]"}, {"u2x_back", "c_L[1][5]"}}));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // step 200: only the first members (x <= 2: 12 of each plane's 16) have a snapshot at step 100
  EXPECT_EQ(r.result("n_joined"), 36);
  EXPECT_LT(rel(r.result("vx_joined"), 42.5), 1e-10);
  // steps 300 and 400: the whole layer z in {4, 5, 6}, u_x = 0.5 (z - 5)
  for (const std::string when : {"all", "back"}) {
    EXPECT_EQ(r.result("n_" + when), 48) << when;
    EXPECT_LT(rel(r.result("vx_" + when), 42.5), 1e-10) << when;
    EXPECT_LT(rel(r.result("u2x_" + when), 1.0 / 6.0), 1e-9) << when;
  }
}

TEST(Layer, GrainsMovedBetweenRunsStartTheirLagsAfresh) {
  // displace_atoms between runs moved the grains without time passing: a lag spanning it held the
  // move (`move 0.3 0 0`: <v_x> = 45.5 for 42.5 at lag 0.1, exit 0). The moved grains (z <= 4:
  // 80 grains, of the layer its lowest plane) have no snapshots until a lag has passed; the others
  // keep theirs.
  const std::string measure =
      "region low block INF INF INF INF INF 4.5\ngroup low region low\n"
      "compute L all chute/layer every 1 lags 100 bulk 5 1.1\n"
      "thermo_style custom step c_L[1][1]\nthermo 10\n";
  LmpRun r =
      run_lmp(free_streaming() + measure + "run 150\ndisplace_atoms low move 0.3 0 0\nrun 50\n" +
              print_results({{"n_after", "c_L[1][1]"}, {"vx_after", "c_L[1][2]"}}) + "run 100\n" +
              print_results({{"n_later", "c_L[1][1]"}, {"vx_later", "c_L[1][2]"}}));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("80 grains moved between runs"), std::string::npos) << r.output;
  // step 200: the planes z = 5 and 6 only, v_x = 40 + 0.5 * 5.5
  EXPECT_EQ(r.result("n_after"), 32);
  EXPECT_LT(rel(r.result("vx_after"), 42.75), 1e-10);
  // step 300: all three planes again, exact
  EXPECT_EQ(r.result("n_later"), 48);
  EXPECT_LT(rel(r.result("vx_later"), 42.5), 1e-10);
  // `before`, a restart file written and read back into a new scene, the measurement again
  const auto through_restart = [&](const std::string &before) {
    return free_streaming() + measure + before +
           "write_restart s.restart\nclear\nplugin load PLUGIN\n"
           "read_restart s.restart\npair_style zero 1.0\npair_coeff * *\ncomm_modify vel yes\n"
           "timestep 0.001\nneigh_modify delay 0 every 1 check yes\nfix nve all nve\n" +
           measure;
  };
  // runs that follow each other, through a restart file too, move nothing: no alarm, all exact
  LmpRun plain = run_lmp(through_restart("run 150\nrun 37\nrun 13\n") + "run 50\n" +
                         print_results({{"n", "c_L[1][1]"}, {"vx", "c_L[1][2]"}}));
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  EXPECT_EQ(plain.output.find("moved between runs"), std::string::npos) << plain.output;
  EXPECT_EQ(plain.result("n"), 48);
  EXPECT_LT(rel(plain.result("vx"), 42.5), 1e-10);
  // moved after the restart file was read, before the run: caught from the file's positions
  LmpRun restarted = run_lmp(through_restart("run 150\n") + "set group low y 0.25\nrun 50\n" +
                             print_results({{"n", "c_L[1][1]"}, {"vy", "c_L[1][3]"}}));
  ASSERT_EQ(restarted.exit_code, 0) << restarted.output;
  EXPECT_EQ(restarted.result("n"), 32);
  EXPECT_LT(rel(restarted.result("vy"), 3.0), 1e-10);
  // a minimization moves grains without a time a lag could span: every snapshot starts afresh
  LmpRun minimized = run_lmp(free_streaming() + measure + "run 150\nminimize 0 0 10 10\nrun 50\n" +
                             print_results({{"n", "c_L[1][1]"}}));
  ASSERT_EQ(minimized.exit_code, 0) << minimized.output;
  EXPECT_NE(minimized.output.find("a minimization moved the grains"), std::string::npos);
  EXPECT_EQ(minimized.result("n"), 0);
  // LAMMPS's idiom before a first run (minimize, reset_timestep 0, run): nothing to forget, no
  // warning, exact lags
  LmpRun first = run_lmp(free_streaming() + measure + "minimize 0 0 10 10\nreset_timestep 0\n" +
                         "run 150\n" + print_results({{"n", "c_L[1][1]"}, {"vx", "c_L[1][2]"}}));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_EQ(first.output.find("start afresh"), std::string::npos) << first.output;
  EXPECT_EQ(first.result("n"), 48);
  EXPECT_LT(rel(first.result("vx"), 42.5), 1e-10);
}

TEST(Layer, EmptyLayerGivesZeroCountsAndNoNaN) {
  LmpRun r = run_lmp(free_streaming() +
                     "compute L all chute/layer every 10 lags 10 bulk 50 0.5\n"
                     "compute C all chute/corr L dr 0.5\n"
                     "fix H all chute/h5 10 5 run.h5 corr C\n"
                     "thermo_style custom step c_L[1][1] c_L[1][2] c_C[1][2]\nthermo 10\n"
                     "run 100\n"
                     "print \"RESULT n $(c_L[1][1])\"\nprint \"RESULT v $(c_L[1][2])\"\n"
                     "print \"RESULT c $(c_C[1][2])\"\nprint \"RESULT valid $(c_L[1][8])\"\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.result("n"), 0);
  EXPECT_EQ(r.result("v"), 0);
  EXPECT_EQ(r.result("c"), 0);
  EXPECT_EQ(r.result("valid"), 1);
  EXPECT_EQ(r.output.find("nan"), std::string::npos) << r.output;
}

namespace {

const char *kMeasure =
    "compute L all chute/layer every 10 lags 10 200 bulk 5 1.1\n"
    "compute C all chute/corr L dr 0.25 components all\n";

chutecorr::Block total_of(const std::string &path) {
  return chutecorr::read_run_file(path).total();
}

void expect_same_sums(const chutecorr::Block &a, const chutecorr::Block &b, double tol) {
  ASSERT_EQ(a.corr_numerator.size(), b.corr_numerator.size());
  EXPECT_EQ(a.samples, b.samples);
  double scale = 0;
  for (double v : b.corr_denominator) scale = std::max(scale, std::fabs(v));
  for (size_t i = 0; i < a.corr_numerator.size(); ++i)
    EXPECT_NEAR(a.corr_numerator[i], b.corr_numerator[i], tol * scale) << "numerator " << i;
  for (size_t i = 0; i < a.corr_denominator.size(); ++i)
    EXPECT_NEAR(a.corr_denominator[i], b.corr_denominator[i], tol * scale) << "denominator " << i;
  for (size_t i = 0; i < a.layer_u2.size(); ++i)
    EXPECT_NEAR(a.layer_u2[i], b.layer_u2[i], tol * 1e3);
  for (size_t i = 0; i < a.layer_count.size(); ++i) EXPECT_EQ(a.layer_count[i], b.layer_count[i]);
  EXPECT_GT(a.corr_frames[1], 0);
}

}  // namespace

TEST(RunFileFromLammps, RestartGivesTheSameSumsAsAStraightRun) {
  LmpRun straight = run_lmp(free_streaming() + kMeasure +
                            "fix H all chute/h5 10 7 straight.h5 corr C\nrun 2000\n");
  ASSERT_EQ(straight.exit_code, 0) << straight.output;
  // the same 2000 steps as 1000 + write_restart + read_restart + 1000; lag 200 spans the cut
  LmpRun split =
      run_lmp(free_streaming() + kMeasure +
              "fix H all chute/h5 10 7 split.h5 corr C\nrun 1000\n"
              "write_restart state.restart\nclear\n"
              "plugin load PLUGIN\nread_restart state.restart\n"
              "pair_style zero 1.0\npair_coeff * *\ncomm_modify vel yes\ntimestep 0.001\n"
              "neigh_modify delay 0 every 1 check yes\n"
              "fix nve all nve\n" +
              kMeasure + "fix H all chute/h5 10 7 split.h5 corr C mode append\nrun 1000\n");
  ASSERT_EQ(split.exit_code, 0) << split.output;
  expect_same_sums(total_of(split.dir + "/split.h5"), total_of(straight.dir + "/straight.h5"),
                   1e-12);
}

// `run N pre no post no` skips the fixes' init and setup between runs (LAMMPS's way to go on
// cheaply); the lags, snapshots and blocks go on as in one run, and a run in pieces of other
// lengths (`every`-aligned or not) gives the straight run's sums.
TEST(RunFileFromLammps, RunsInPiecesWithPreNoGiveTheSameSumsAsAStraightRun) {
  LmpRun straight = run_lmp(free_streaming() + kMeasure +
                            "fix H all chute/h5 10 7 straight.h5 corr C\nrun 2000\n");
  ASSERT_EQ(straight.exit_code, 0) << straight.output;
  for (const char *pieces : {"run 1000\nrun 1000 pre no post no\n",
                             "run 555\nrun 700 pre no\nrun 745 pre no post no\n"}) {
    LmpRun split =
        run_lmp(free_streaming() + kMeasure + "fix H all chute/h5 10 7 split.h5 corr C\n" + pieces);
    ASSERT_EQ(split.exit_code, 0) << split.output;
    SCOPED_TRACE(pieces);
    expect_same_sums(total_of(split.dir + "/split.h5"), total_of(straight.dir + "/straight.h5"),
                     1e-12);
  }
}

namespace {
// A granular trajectory, dumped at full precision (replayed with rerun by replay_input).
LmpRun granular_trajectory() {
  return run_lmp(
      chute_preamble(8, 8, 12) +
      "group flow type 1\nfix scene flow chute/base 25 btype 2 seed 5 fill 250 bagnold 2\n"
      "pair_style gran/hertz/history 4.0e5 NULL 100.0 0.0 0.5 0\npair_coeff * *\n"
      "neigh_modify exclude type 2 2\ntimestep 1.0e-4\nfix nve flow nve/sphere\nrun 3000\n"
      "write_data start.data nocoeff\n"
      "dump d all custom 100 traj.dump id type x y z ix iy iz vx vy vz\n"
      "dump_modify d format float %20.15g\nrun 3000\n");
}

// The trajectory replayed with `measure` (computes L and C, fix H) in between.
std::string replay_input(const LmpRun &traj, const std::string &measure) {
  return "plugin load PLUGIN\nunits lj\natom_style sphere\nboundary p p fm\nnewton off\n"
         "comm_modify vel yes\nprocessors * * 1\nread_data " +
         traj.dir +
         "/start.data\n"
         "group flow type 1\n"
         "pair_style gran/hertz/history 4.0e5 NULL 100.0 0.0 0.5 0\npair_coeff * *\n"
         "timestep 1.0e-4\n" +
         measure + "rerun " + traj.dir + "/traj.dump dump x y z ix iy iz vx vy vz\n";
}
}  // namespace

// Bit for bit: each lag's sums come from one rank, and the lags are dealt out per sample (with
// 2 snapshots, lag 300 is ready every 3rd sample and 500 every 5th, so the deal changes from
// sample to sample, and with it how many lags share one fft call); on 3 and 4 ranks some ranks
// get no lag at some samples, and the layer's grains are spread over more subdomains.
TEST(RunFileFromLammps, OneToFourRanksGiveTheSameSumsOnAReplayedTrajectory) {
  LmpRun traj = granular_trajectory();
  ASSERT_EQ(traj.exit_code, 0) << traj.output;
  std::string replay =
      replay_input(traj,
                   "compute L flow chute/layer every 100 lags 100 300 500 snapshots 2 bulk 3 0.5\n"
                   "compute C flow chute/corr L dr 0.25 METHOD\n"
                   "fix H flow chute/h5 100 4 run.h5 corr C\n");
  for (const char *method : {"method direct", "method fft"}) {
    std::string in = replay;
    in.replace(in.find("METHOD"), 6, method);
    LmpRun one = run_lmp(in, 1);
    ASSERT_EQ(one.exit_code, 0) << one.output;
    auto a = total_of(one.dir + "/run.h5");
    EXPECT_GT(a.corr_frames[2], 0);
    EXPECT_LT(a.corr_frames[2], a.corr_frames[0]) << "lag 500 should be ready only sometimes";
    ASSERT_FALSE(a.profile_volume.empty());
    EXPECT_GT(*std::max_element(a.profile_count.begin(), a.profile_count.end()), 0);
    for (int ranks : {2, 3, 4}) {
      LmpRun more = run_lmp(in, ranks);
      ASSERT_EQ(more.exit_code, 0) << more.output;
      auto b = total_of(more.dir + "/run.h5");
      SCOPED_TRACE(std::string(method) + " on " + std::to_string(ranks) + " ranks");
      expect_same_sums(b, a, 0.0);
      // the profiles too, bit for bit (exact fixed-point sums)
      EXPECT_EQ(a.profile_volume, b.profile_volume);
      EXPECT_EQ(a.profile_count, b.profile_count);
      EXPECT_EQ(a.profile_vx, b.profile_vx);
      EXPECT_EQ(a.profile_v2, b.profile_v2);
    }
  }
}

// mean time: the run file's sums give C(r) with the time-averaged layer mean subtracted, exactly
// as a brute-force sum over the raw frames does (the layer keeps raw velocities: mean none), on
// 1 rank (direct kernel) and 2 ranks (fft), on a granular flow whose layer mean fluctuates.
TEST(RunFileFromLammps, TimeAveragedMeanMatchesABruteForceSumOverTheRawFrames) {
  LmpRun traj = granular_trajectory();
  ASSERT_EQ(traj.exit_code, 0) << traj.output;
  for (auto [method, ranks, tol] : {std::tuple{"direct", 1, 1e-9}, {"fft", 2, 1e-6}}) {
    LmpRun r = run_lmp(
        replay_input(traj, std::string("compute L flow chute/layer every 100 lags 100 500 bulk 3 "
                                       "0.5 mean none\ncompute C flow chute/corr L dr 0.25 "
                                       "mean time method ") +
                               method + "\nfix H flow chute/h5 100 4 run.h5 corr C frames yes\n"),
        ranks);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const chutecorr::RunFile rf = chutecorr::read_run_file(r.dir + "/run.h5");
    ASSERT_TRUE(rf.shape.time_mean);
    EXPECT_EQ(rf.meta.string("mean"), "time");
    const chutecorr::Block total = rf.total();
    const auto frames = chutecorr::read_layer_frames(r.dir + "/run.h5");
    chutecorr::CorrelationSpec spec;
    spec.plane = {0, 0, 8, 8};
    spec.dr = 0.25;
    spec.nr = rf.shape.nr;
    spec.components = chutecorr::parse_components("all");
    auto brute = chutecorr::make_correlator(spec, chutecorr::Kernel::brute_force);
    double largest_change = 0;
    for (int l = 0; l < rf.shape.nlags; ++l) {
      // the time average of the layer's mean velocity over this lag's frames
      chutecorr::Vec3 vbar{0, 0, 0};
      int n = 0;
      for (const auto &f : frames)
        if (f.lag == l && !f.ux.empty()) {
          const double g = static_cast<double>(f.ux.size());
          for (size_t i = 0; i < f.ux.size(); ++i) {
            vbar[0] += f.ux[i] / g;
            vbar[1] += f.uy[i] / g;
            vbar[2] += f.uz[i] / g;
          }
          ++n;
        }
      ASSERT_GT(n, 3);
      ASSERT_EQ(n, total.layer_samples[l]);
      for (auto &v : vbar) v /= n;
      chutecorr::CorrelationSums reference;
      reference.reset(spec);
      for (const auto &f : frames) {
        if (f.lag != l) continue;
        chutecorr::LayerFrame lf{f.x, f.y, {}};
        for (size_t i = 0; i < f.ux.size(); ++i)
          lf.u.push_back({f.ux[i] - vbar[0], f.uy[i] - vbar[1], f.uz[i] - vbar[2]});
        brute->accumulate(lf, reference);
      }
      for (int c = 0; c < 6; ++c)
        for (int k = 0; k < spec.nr; ++k) {
          const int alpha = spec.components[c].alpha, beta = spec.components[c].beta;
          const double expected = reference.correlation(spec, c, k);
          const double instant = total.correlation(l, c, alpha, k);
          EXPECT_NEAR(total.time_mean_correlation(l, c, alpha, beta, k), expected,
                      tol * (std::fabs(expected) + std::fabs(instant) + 1e-3))
              << method << " lag " << l << " " << spec.components[c].name() << " k " << k;
          largest_change =
              std::max(largest_change, std::fabs(expected - instant) / (std::fabs(instant) + 1e-3));
        }
    }
    EXPECT_GT(largest_change, 1e-3) << "the layer mean should fluctuate in this flow";
    // fitcorr fit --mean time says that the moments it prints are still the instantaneous mean's
    const std::string fit = std::string(CHUTECORR_FITCORR) + " fit " + r.dir +
                            "/run.h5 --mean time > " + r.dir + "/fit.txt 2>&1";
    ASSERT_EQ(std::system(fit.c_str()), 0) << fit;
    std::ifstream in(r.dir + "/fit.txt");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("time-averaged mean (--mean time)"), std::string::npos) << text;
    EXPECT_NE(text.find("both: the instantaneous mean subtracted"), std::string::npos) << text;
  }
}

// compute chute/corr map: the 2-D map of a granular run is the same on 1 and 2 ranks, its centre
// is the 1-d sums at r = 0, and fitcorr plot draws it as heat maps.
TEST(RunFileFromLammps, TwoDimensionalMapOnOneAndTwoRanksAndItsHeatMaps) {
  LmpRun traj = granular_trajectory();
  ASSERT_EQ(traj.exit_code, 0) << traj.output;
  const std::string in =
      replay_input(traj,
                   "compute L flow chute/layer every 100 lags 100 500 bulk 3 0.5\n"
                   "compute C flow chute/corr L dr 0.25 components xx,yy,yz map 2\n"
                   "fix H flow chute/h5 100 4 run.h5 corr C\n");
  LmpRun one = run_lmp(in, 1), two = run_lmp(in, 2);
  ASSERT_EQ(one.exit_code, 0) << one.output;
  ASSERT_EQ(two.exit_code, 0) << two.output;
  const chutecorr::RunFile a = chutecorr::read_run_file(one.dir + "/run.h5");
  const chutecorr::RunFile b = chutecorr::read_run_file(two.dir + "/run.h5");
  ASSERT_GT(a.shape.map_nx, 9);
  ASSERT_TRUE(a.shape == b.shape);
  EXPECT_EQ(a.meta.string("method"), "fft");  // the map is the fft kernel's
  const chutecorr::Block ta = a.total(), tb = b.total();
  double scale = 0;
  for (double v : ta.corr_map_denominator) scale = std::max(scale, std::fabs(v));
  for (size_t i = 0; i < ta.corr_map_numerator.size(); ++i)
    EXPECT_NEAR(ta.corr_map_numerator[i], tb.corr_map_numerator[i], 1e-12 * scale) << i;
  const int cx = (a.shape.map_nx - 1) / 2, cy = (a.shape.map_ny - 1) / 2;
  for (int l = 0; l < a.shape.nlags; ++l) {
    // xx: component 0 (alpha x), velocity x; yz: component 2 (alpha y), velocity z
    EXPECT_NEAR(ta.map_numerator(l, 0, cx, cy), ta.numerator(l, 0, 0), 1e-9 * scale);
    EXPECT_NEAR(ta.map_numerator(l, 2, cx, cy), ta.numerator(l, 2, 0), 1e-9 * scale);
    EXPECT_NEAR(ta.map_denominator(l, cx, cy), ta.denominator(l, 0, 0), 1e-9 * scale);
    EXPECT_GT(ta.map_denominator(l, cx, cy), 0);
  }
  const std::string plot = std::string(CHUTECORR_FITCORR) + " plot " + one.dir + "/run.h5 -o " +
                           one.dir + "/fig > /dev/null";
  ASSERT_EQ(std::system(plot.c_str()), 0);
  for (const char *f : {"/fig/map_lag0_x.svg", "/fig/map_lag1_z.csv", "/fig/map_lag1_y.svg"})
    EXPECT_TRUE(std::ifstream(one.dir + f).good()) << f;
  std::ifstream csv(one.dir + "/fig/map_lag0_x.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find("dx / d"), std::string::npos) << header;
}

namespace {
// The free-streaming run measured into run.h5 (a block every `per_block` samples, a sample every
// 10 steps), SIGKILLed (or sent `signal`, `delay` s later) once `blocks` blocks are written: at
// fix print's line of the step just after them (the fix defined after step 0, at which it would
// print too), not after a time (a fixed 8 s found no block written on a machine 3x slower, under
// load).
LmpRun killed_after_blocks(int per_block, int blocks, const std::string &signal = "KILL",
                           double delay = 0) {
  const std::string at = std::to_string(10 * per_block * blocks + 10);
  const std::string in = free_streaming() + kMeasure + "fix H all chute/h5 10 " +
                         std::to_string(per_block) + " run.h5 corr C\nrun 10\n" +
                         "fix mark all print " + at +
                         " \"blocks written\" file marker.txt screen no\nrun 100000000\n";
  return run_lmp(in, 1, "",
                 "KILL_SIGNAL=" + signal + " KILL_DELAY=" + std::to_string(delay) + " bash " +
                     CHUTECORR_SOURCE_DIR +
                     "/tests/lammps/kill_after_line.sh marker.txt 'blocks written' 300");
}
}  // namespace

// A kill lands between blocks in all but the few milliseconds a block takes to be written
// (docs/run-file.md): blocks of 500 samples (~0.4 s of this run apart, ~4 ms to write) keep the
// chance of killing a write below 1 %, as in a real run (a block every ~10 s).
TEST(RunFileFromLammps, AKilledRunLeavesEveryFinishedBlock) {
  // 500 samples per block every 10 steps; SIGKILL of a long run once five blocks are written
  LmpRun r = killed_after_blocks(500, 5);
  EXPECT_EQ(r.exit_code, 128 + 9) << r.output;
  chutecorr::RunFile rf = chutecorr::read_run_file(r.dir + "/run.h5");
  ASSERT_GE(rf.blocks.size(), 5u);
  for (const auto &b : rf.blocks) EXPECT_EQ(b.samples, 500);
  EXPECT_EQ(rf.meta.string("components"), "xx,xy,xz,yx,yy,yz");
}

// A run that stops with an ERROR (here a fix style that does not exist, after a measured run)
// ends by exit() without deleting its fixes: the finished blocks are in the file, and the lock
// file beside it is removed all the same (it was left behind, empty).
TEST(RunFileFromLammps, AnErrorExitKeepsTheBlocksAndLeavesNoLockFile) {
  LmpRun r =
      run_lmp(free_streaming() + kMeasure +
                  "fix H all chute/h5 10 5 run.h5 corr C\nrun 100\nfix bad all no/such/fix\n",
              1);
  ASSERT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("ERROR"), std::string::npos) << r.output;
  EXPECT_EQ(chutecorr::read_run_file(r.dir + "/run.h5").blocks.size(), 2u);
  EXPECT_FALSE(std::ifstream(r.dir + "/run.h5.writer-lock").good()) << "the lock file is left";
}

// reset_timestep between runs: a snapshot of the old time line must not serve the new one (a
// lag-20 velocity at the new step 20 was taken from the old step 0, 30 steps back: 1.5x the true
// velocity). The history starts afresh, says so, and each lag is ready one lag after the jump.
// rerun calls the computes only at its dump's frames: with a dump every 100 steps, a lag of 10
// never has its earlier snapshot. Before, its counts stayed 0 without a word (exit 0); now a
// warning says so, and the lag of 100 steps is exact. v_x = 40 + 0.5 z over 100 steps of 1e-4
// moves a grain 0.43 d, within the quarter box that the history can unwrap.
TEST(Layer, ARerunOfASparseDumpSaysWhichLagsItCannotMeasure) {
  LmpRun traj = run_lmp(free_streaming() +
                        "timestep 0.0001\ndump d all custom 100 traj.dump id type x y z ix iy iz "
                        "vx vy vz\ndump_modify d format float %20.15g\nrun 1000\n");
  ASSERT_EQ(traj.exit_code, 0) << traj.output;
  LmpRun r =
      run_lmp(free_streaming() +
              "timestep 0.0001\ncompute L all chute/layer every 10 lags 10 100 bulk 5 1.1\n"
              "thermo_style custom step c_L[1][8] c_L[2][8] c_L[2][2]\nthermo 100\n"
              "rerun " +
              traj.dir + "/traj.dump dump x y z ix iy iz vx vy vz\n" +
              "print \"RESULT valid10 $(c_L[1][8])\"\nprint \"RESULT valid100 $(c_L[2][8])\"\n"
              "print \"RESULT vx100 $(c_L[2][2]:%.15g)\"\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("WARNING: Compute chute/layer samples every 10 steps, but step 100 "
                          "follows step 0 (a rerun of a dump written every 100 steps?)"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.result("valid10"), 0);
  EXPECT_EQ(r.result("valid100"), 1);
  EXPECT_LT(rel(r.result("vx100"), 42.5), 1e-9);
}

TEST(RunFileFromLammps, ALagVelocityNeverSpansTwoTimeLines) {
  LmpRun r = run_lmp(free_streaming() + kMeasure +
                     "compute L2 all chute/layer every 10 lags 10 20 bulk 5 1.1\n"
                     "variable lag10 equal c_L2[1][2]\nvariable lag20 equal c_L2[2][2]\n"
                     "variable valid20 equal c_L2[2][8]\n"
                     "thermo_style custom step v_lag10 v_lag20 v_valid20\nthermo 10\n"
                     "run 20\nreset_timestep 10\nrun 10\n"
                     "print \"RESULT valid20 $(v_valid20)\"\nrun 10\n"
                     "print \"RESULT valid30 $(v_valid20)\"\nprint \"RESULT lag10 $(v_lag10)\"\n"
                     "print \"RESULT lag20 $(v_lag20)\"\n"
                     // forward by one sampling interval: the step-30 snapshot was taken 0
                     // steps before step 40, not 10 (its "velocity" would be 0)
                     "variable valid10 equal c_L2[1][8]\n"
                     "thermo_style custom step v_lag10 v_valid10\n"
                     "reset_timestep 40\nrun 0\nprint \"RESULT forward $(v_valid10)\"\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.result("valid20"), 0);  // its snapshot would be of the old time line
  EXPECT_EQ(r.result("valid30"), 1);
  // free streaming at constant velocity: every lag's layer velocity is the same
  EXPECT_NEAR(r.result("lag20"), r.result("lag10"), 1e-9 * r.result("lag10"));
  EXPECT_EQ(r.result("forward"), 0);
  // a new timestep between runs: a lag spanning the change would not be lag x dt long
  LmpRun dt = run_lmp(free_streaming() +
                      "compute L2 all chute/layer every 10 lags 10 20 bulk 5 1.1\n"
                      "variable valid20 equal c_L2[2][8]\nthermo_style custom step v_valid20\n"
                      "thermo 10\nrun 30\ntimestep 0.002\nrun 10\n"
                      "print \"RESULT valid $(v_valid20)\"\n");
  ASSERT_EQ(dt.exit_code, 0) << dt.output;
  EXPECT_EQ(dt.result("valid"), 0);
  EXPECT_NE(dt.output.find("the timestep changed from 0.001 to 0.002"), std::string::npos)
      << dt.output;
  EXPECT_NE(r.output.find("does not follow step 20 of its history (the timestep was reset)"),
            std::string::npos)
      << r.output;
}

// The last, partial block is written when the fix goes (end of input or unfix); if the file is
// gone by then the loss is said, not swallowed; an empty layer is said when its block is written.
TEST(RunFileFromLammps, APartialBlockThatCannotBeWrittenAndAnEmptyLayerAreSaid) {
  LmpRun r = run_lmp(free_streaming() + kMeasure +
                     "fix H all chute/h5 10 5 run.h5 corr C\nrun 260\nshell rm run.h5\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(
      r.output.find("the last, partial block (1 of 5 samples) could not be written to run.h5"),
      std::string::npos)
      << r.output;
  LmpRun e = run_lmp(free_streaming() +
                     "compute L all chute/layer every 10 lags 10 200 bulk 500 1.1\n"
                     "compute C all chute/corr L\nfix H all chute/h5 10 5 run.h5 corr C\n"
                     "run 300\n");
  ASSERT_EQ(e.exit_code, 0) << e.output;
  EXPECT_NE(e.output.find("the layer held no grain in the block ending at step"), std::string::npos)
      << e.output;
}

// An empty layer and a run too short for its lags leave the same zero layer counts, and were
// told apart by neither: a layer above the pile measured only into the last, partial block was
// not warned of, and fitcorr, with one lag longer than the run, blamed "C(0) <= 0"; a run shorter
// than every lag had its (full) layer warned of as empty. The layer's instantaneous statistics,
// which need no lag, now decide.
TEST(RunFileFromLammps, ALayerAboveThePileAndARunShorterThanItsLagsAreToldApart) {
  auto fit = [](const LmpRun &r) {
    const std::string cmd = std::string(CHUTECORR_FITCORR) + " fit " + r.dir + "/run.h5 2> " +
                            r.dir + "/fit.txt > /dev/null";
    const int status = std::system(cmd.c_str());
    std::ifstream f(r.dir + "/fit.txt");
    return std::make_pair(WEXITSTATUS(status), std::string((std::istreambuf_iterator<char>(f)),
                                                           std::istreambuf_iterator<char>()));
  };
  // above the pile, one block of 100 samples left partial at the end, the lag of 1000 never ready
  LmpRun above = run_lmp(free_streaming() +
                         "compute L all chute/layer every 10 lags 10 200 1000 bulk 500 1.1\n"
                         "compute C all chute/corr L\nfix H all chute/h5 10 100 run.h5 corr C\n"
                         "run 300\n");
  ASSERT_EQ(above.exit_code, 0) << above.output;
  EXPECT_NE(above.output.find("the layer held no grain in the block ending at step 300"),
            std::string::npos)
      << above.output;
  const auto [above_code, above_said] = fit(above);
  EXPECT_EQ(above_code, 3);
  EXPECT_NE(above_said.find("the layer held no grain in any sample"), std::string::npos)
      << above_said;
  // a layer full of grains, a run of 150 steps with lags of 200 and 400
  LmpRun short_run = run_lmp(free_streaming() +
                             "compute L all chute/layer every 10 lags 200 400 bulk 5 1.1\n"
                             "compute C all chute/corr L\nfix H all chute/h5 10 5 run.h5 corr C\n"
                             "run 150\n");
  ASSERT_EQ(short_run.exit_code, 0) << short_run.output;
  EXPECT_EQ(short_run.output.find("held no grain"), std::string::npos) << short_run.output;
  const auto [short_code, short_said] = fit(short_run);
  EXPECT_EQ(short_code, 3);
  EXPECT_NE(short_said.find("no lag was reached: the run sampled steps 10 to 150, and its "
                            "smallest lag is 200 steps"),
            std::string::npos)
      << short_said;
  // a layer compute of an empty group is said to be one, not a layer outside the pile
  LmpRun no_group = run_lmp(free_streaming() +
                            "group none empty\n"
                            "compute L none chute/layer every 10 lags 10 bulk 5 1.1\n"
                            "compute C all chute/corr L\nfix H all chute/h5 10 5 run.h5 corr C\n"
                            "run 50\n");
  ASSERT_EQ(no_group.exit_code, 0) << no_group.output;
  EXPECT_NE(no_group.output.find("the group of compute L (none) holds no atom"), std::string::npos)
      << no_group.output;
}

TEST(RunFileFromLammps, FixAveTimeTextImportedByFitcorrGivesTheSameCorrelations) {
  // the same sums through fix ave/time (averages, text) and through fix chute/h5 (sums, HDF5);
  // the shear flow gives non-trivial C(r)
  LmpRun r = run_lmp(free_streaming() + kMeasure +
                     "fix A all ave/time 10 5 50 c_C[*] mode vector file corr.txt\n"
                     "fix H all chute/h5 10 5 run.h5 corr C\nrun 1000\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::string imp = std::string(CHUTECORR_FITCORR) + " import " + r.dir +
                    "/corr.txt --lags 10,200 -o " + r.dir + "/imported.h5 --area 16 > /dev/null";
  ASSERT_EQ(std::system(imp.c_str()), 0);
  // without --area the file has no area (it had an area of 0, which the reader refuses)
  const std::string no_area = std::string(CHUTECORR_FITCORR) + " import " + r.dir +
                              "/corr.txt --lags 10,200 -o " + r.dir + "/no_area.h5 > /dev/null";
  ASSERT_EQ(std::system(no_area.c_str()), 0);
  EXPECT_NO_THROW(chutecorr::read_run_file(r.dir + "/no_area.h5"));
  // and its lack of layer statistics is not taken for an empty layer
  const std::string fit = std::string(CHUTECORR_FITCORR) + " fit " + r.dir + "/no_area.h5 2>&1";
  std::string said;
  if (FILE *p = popen(fit.c_str(), "r")) {
    char buf[4096];
    while (size_t n = fread(buf, 1, sizeof buf, p)) said.append(buf, n);
    pclose(p);
  }
  EXPECT_EQ(said.find("held no grain"), std::string::npos) << said;
  // an import onto an existing file (here a copy of fix chute/h5's run file) is refused unless
  // asked, and leaves the file as it was
  ASSERT_EQ(std::system(("cp " + r.dir + "/run.h5 " + r.dir + "/kept.h5").c_str()), 0);
  const std::string onto = std::string(CHUTECORR_FITCORR) + " import " + r.dir +
                           "/corr.txt --lags 10,200 --area 16 -o " + r.dir + "/kept.h5";
  EXPECT_NE(std::system((onto + " > /dev/null 2>&1").c_str()), 0);
  EXPECT_EQ(chutecorr::read_run_file(r.dir + "/kept.h5").total().corr_numerator,
            chutecorr::read_run_file(r.dir + "/run.h5").total().corr_numerator);
  {
    // nor with --overwrite while a writer holds the file (a running fix chute/h5's lock)
    const chutecorr::RunFileLock running(r.dir + "/kept.h5");
    EXPECT_EQ(std::system((onto + " --overwrite > /dev/null 2>&1").c_str()), 2 << 8);
    EXPECT_EQ(chutecorr::read_run_file(r.dir + "/kept.h5").total().corr_numerator,
              chutecorr::read_run_file(r.dir + "/run.h5").total().corr_numerator);
  }
  EXPECT_EQ(std::system((onto + " --overwrite > /dev/null 2>&1").c_str()), 0);
  // the columns in another order than the compute's: text names no column, but at r = 0 the
  // components of one velocity component hold the same sum (Eq. (8)), and this order pairs xx
  // with the compute's xy (a swap within one velocity component, xy with yy, stays unnoticed)
  const std::string reordered = std::string(CHUTECORR_FITCORR) + " import " + r.dir +
                                "/corr.txt --lags 10,200 --components xx,yx,xy,yy,xz,yz -o " +
                                r.dir + "/reordered.h5 2>&1";
  std::string refused;
  int status = -1;
  if (FILE *p = popen(reordered.c_str(), "r")) {
    char buf[4096];
    while (size_t n = fread(buf, 1, sizeof buf, p)) refused.append(buf, n);
    status = pclose(p);
  }
  EXPECT_EQ(WEXITSTATUS(status), 2) << refused;
  EXPECT_NE(refused.find("components xx and yx share a velocity component, so Eq. (8) gives them "
                         "the same value at r = 0"),
            std::string::npos)
      << refused;
  EXPECT_FALSE(std::filesystem::exists(r.dir + "/reordered.h5"));
  chutecorr::RunFile a = chutecorr::read_run_file(r.dir + "/run.h5");
  chutecorr::RunFile b = chutecorr::read_run_file(r.dir + "/imported.h5");
  chutecorr::Block ta = a.total(), tb = b.total();
  ASSERT_EQ(a.shape.nr, b.shape.nr);
  int nr = a.shape.nr, nc = a.shape.ncomp;
  for (int l = 0; l < 2; ++l)
    for (int c = 0; c < nc; ++c) {
      int alpha = c / 3;  // all: xx xy xz yx yy yz
      for (int k = 0; k < nr; ++k) {
        double ca = ta.correlation(l, c, alpha, k), cb = tb.correlation(l, c, alpha, k);
        // fix ave/time writes 6 significant digits and averages frames in which a lag is not yet
        // valid (zeros) into its outputs: the ratios still agree
        EXPECT_NEAR(ca, cb, 1e-5 * (std::fabs(ca) + 1e-3))
            << "lag " << l << " comp " << c << " k " << k;
      }
    }
}

// --- bad input ------------------------------------------------------------------------------

class MeasurementBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(MeasurementBadInput, EndsInAnErrorNamingTheKeyword) {
  expect_lammps_error(run_lmp(free_streaming() + GetParam().input + "run 20\n"),
                      GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    Malformed, MeasurementBadInput,
    ::testing::Values(
        BadInput{"LayerNoLags", "compute L all chute/layer every 10 bulk 5 1\n",
                 "lags is required"},
        BadInput{"LayerLagNotMultiple", "compute L all chute/layer every 10 lags 15 bulk 5 1\n",
                 "multiple of every"},
        BadInput{"LayerUnknownKeyword", "compute L all chute/layer every 10 lags 10 depth 3\n",
                 "unknown keyword depth"},
        BadInput{"LayerZeroHalf", "compute L all chute/layer every 10 lags 10 bulk 5 0\n",
                 "half-width must be positive"},
        BadInput{"LayerBadMean", "compute L all chute/layer every 10 lags 10 mean global\n",
                 "mean must be instant or none"},
        BadInput{"LayerMissingValue", "compute L all chute/layer every 10 lags 10 surface\n",
                 "surface needs 1 value"},
        BadInput{"LayerWrongStep",
                 "compute L all chute/layer every 7 lags 7\nthermo_style custom step "
                 "c_L[1][1]\nthermo 5\n",
                 "not a multiple of every"},
        BadInput{"CorrNoLayer", "compute C all chute/corr nothere\n", "no compute with ID nothere"},
        BadInput{"CorrNotALayer", "compute K all ke\ncompute C all chute/corr K\n",
                 "not of style chute/layer"},
        BadInput{"CorrBadComponent",
                 "compute L all chute/layer every 10 lags 10\ncompute C all chute/corr L "
                 "components zz\n",
                 "component 'zz'"},
        BadInput{"CorrRmaxTooLarge",
                 "compute L all chute/layer every 10 lags 10\ncompute C all chute/corr L rmax 3\n",
                 "exceeds half the box"},
        BadInput{"CorrNegativeDr",
                 "compute L all chute/layer every 10 lags 10\ncompute C all chute/corr L dr -1\n",
                 "dr must be positive"},
        BadInput{
            "CorrBadMethod",
            "compute L all chute/layer every 10 lags 10\ncompute C all chute/corr L method magic\n",
            "method must be auto, direct or fft"},
        BadInput{"H5TooFewArgs", "fix H all chute/h5 10 5 x.h5\n", "expected N M file corr ID"},
        BadInput{"H5MissingCorrKeyword", "fix H all chute/h5 10 5 x.h5 profile 1 hist 10 3\n",
                 "keyword corr"},
        BadInput{"H5BadEvery",
                 "compute L all chute/layer every 10 lags 10\ncompute C all chute/corr L\nfix H "
                 "all chute/h5 15 5 x.h5 corr C\n",
                 "multiple of the layer compute"},
        BadInput{"H5ExistingFile",
                 "compute L all chute/layer every 10 lags 10\ncompute C all chute/corr L\nfix H "
                 "all chute/h5 10 5 x.h5 corr C\nunfix H\nfix H2 all chute/h5 10 5 x.h5 corr C\n",
                 "exists"},
        BadInput{"H5UnwritablePath",
                 "compute L all chute/layer every 10 lags 10\ncompute C all chute/corr L\nfix H "
                 "all chute/h5 10 5 /nonexistent/dir/x.h5 corr C\n",
                 "cannot create run file"},
        BadInput{"H5BadMode",
                 "compute L all chute/layer every 10 lags 10\ncompute C all chute/corr L\nfix H "
                 "all chute/h5 10 5 x.h5 corr C mode keep\n",
                 "mode must be create, append, overwrite or rewind"}),
    [](const ::testing::TestParamInfo<BadInput> &info) { return std::string(info.param.name); });

// fitcorr import --profile: fix ave/chunk over bin/1d z of the free-streaming lattice (16 grains
// in each plane z = k, v_x = 40 + 0.5 k) gives each bin its 16 grains and their v_x sum, and
// phi_bulk = pi/6 (a grain's volume per unit cube). Chunks that a later output adds (a pile that
// grew under a moving box top) are kept, averaged as empty where an output lacks them; they were
// dropped with their grains.
TEST(RunFileFromLammps, FixAveChunkProfilesImportedByFitcorrAreTheLatticesOwn) {
  LmpRun r = run_lmp(free_streaming() + kMeasure +
                     "fix A all ave/time 10 5 50 c_C[*] mode vector file corr.txt\n"
                     "compute bins all chunk/atom bin/1d z lower 1.0 units box\n"
                     "fix P all ave/chunk 10 5 50 bins vx file prof.txt\nrun 1000\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string import = std::string(CHUTECORR_FITCORR) + " import " + r.dir +
                             "/corr.txt --lags 10,200 --dt 0.001 --area 16 --bin 1 ";
  ASSERT_EQ(std::system((import + "--z-layer 5 --profile " + r.dir + "/prof.txt -o " + r.dir +
                         "/lattice.h5 > /dev/null")
                            .c_str()),
            0);
  const chutecorr::Block lattice = chutecorr::read_run_file(r.dir + "/lattice.h5").blocks.front();
  ASSERT_EQ(lattice.profile_count.size(), 10u);
  for (int k = 0; k < 10; ++k) {
    EXPECT_DOUBLE_EQ(lattice.profile_count[k], 16) << k;
    EXPECT_NEAR(lattice.profile_vx[k], 16 * (40 + 0.5 * k), 1e-9) << k;
  }
  {
    std::ofstream grown(r.dir + "/grown.txt");
    grown << "# Timestep Number-of-chunks Total-count\n100 2 32\n 1 0.5 16 40\n 2 1.5 16 40.5\n"
             "200 3 48\n 1 0.5 16 40\n 2 1.5 16 40.5\n 3 2.5 16 41\n";
  }
  ASSERT_EQ(std::system((import + "--z-layer 1.5 --profile " + r.dir + "/grown.txt -o " + r.dir +
                         "/grown.h5 > /dev/null")
                            .c_str()),
            0);
  const chutecorr::Block grown = chutecorr::read_run_file(r.dir + "/grown.h5").blocks.front();
  ASSERT_EQ(grown.profile_count.size(), 3u);
  EXPECT_DOUBLE_EQ(grown.profile_count[2], 8);
  EXPECT_DOUBLE_EQ(grown.profile_vx[2], 16 * 41 / 2.0);
  // phi_bulk and the shear rate of the lattice's profile: a grain per unit cube, dv_x/dz
  std::string said;
  if (FILE *p = popen((std::string(CHUTECORR_FITCORR) + " fit " + r.dir +
                       "/lattice.h5 --format json 2>/dev/null")
                          .c_str(),
                      "r")) {
    char buf[4096];
    while (size_t n = fread(buf, 1, sizeof buf, p)) said.append(buf, n);
    pclose(p);
  }
  auto value_of = [&said](const std::string &key) {
    const size_t at = said.find("\"" + key + "\"");
    const size_t value = at == std::string::npos ? at : said.find("\"value\":", at);
    return value == std::string::npos ? NAN : std::stod(said.substr(value + 8));
  };
  EXPECT_NEAR(value_of("phi_bulk"), M_PI / 6, 1e-9) << said;
  EXPECT_NEAR(value_of("gammadot"), 0.5, 1e-9) << said;  // v_x = 40 + 0.5 z
}

// Raw frames of a block of many samples are written once they are many (16 MiB), not all kept in
// memory until the block's end: after 5000 samples of 2 lags of a 48-grain layer (23 MB of
// frames) in a block of 100 000, a copy of the file taken mid-block holds most of them, and the
// file at the end every one (before, the copy held none).
TEST(RunFileFromLammps, FramesOfALongBlockAreWrittenBeforeItsEnd) {
  LmpRun r = run_lmp(free_streaming() +
                     "compute L all chute/layer every 1 lags 1 2 bulk 5 1.1\n"
                     "compute C all chute/corr L dr 0.25\n"
                     "fix H all chute/h5 1 100000 run.h5 corr C frames yes\nrun 5000\n"
                     "shell cp run.h5 mid.h5\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto mid = chutecorr::read_layer_frames(r.dir + "/mid.h5");
  const auto end = chutecorr::read_layer_frames(r.dir + "/run.h5");
  EXPECT_EQ(end.size(), 5000u + 4999u);  // lag 1 from step 1, lag 2 from step 2
  EXPECT_GT(mid.size(), 7000u);
  EXPECT_LT(mid.size(), end.size());
  for (const auto &f : mid) ASSERT_EQ(f.ids.size(), 48u);
}

TEST(RunFileFromLammps, RawLayerFramesHoldTheKnownVelocities) {
  // frames yes: every valid lag's layer is written as (id, x, y, u); in the free-streaming shear
  // u_x = 0.5 (z - 5) exactly for the layer z in {4, 5, 6}, u_y = u_z = 0
  LmpRun r = run_lmp(free_streaming() + kMeasure +
                     "fix H all chute/h5 10 5 run.h5 corr C frames yes\nrun 300\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto frames = chutecorr::read_layer_frames(r.dir + "/run.h5");
  // lag 10 valid from step 10 (30 samples), lag 200 from step 200 (11 samples)
  int lag0 = 0, lag1 = 0;
  for (const auto &f : frames) {
    (f.lag == 0 ? lag0 : lag1)++;
    ASSERT_EQ(f.ids.size(), 48u);
    EXPECT_TRUE(std::is_sorted(f.ids.begin(), f.ids.end()));
    for (size_t i = 0; i < f.ids.size(); ++i) {
      EXPECT_NEAR(std::fabs(f.ux[i]), 0.5 * std::round(std::fabs(f.ux[i]) / 0.5), 1e-9);
      EXPECT_LE(std::fabs(f.ux[i]), 0.5 + 1e-9);
      EXPECT_NEAR(f.uy[i], 0.0, 1e-9);
      EXPECT_NEAR(f.uz[i], 0.0, 1e-9);
    }
  }
  EXPECT_EQ(lag0, 30);
  EXPECT_EQ(lag1, 11);
}

TEST(Layer, PerAtomVelocitiesOnlyWhenAskedForAndThenExact) {
  // peratom yes: u of the first lag for grains of the layer (z in {4, 5, 6}: u_x = 0.5 (z - 5)),
  // zero elsewhere; without it the compute has no per-atom output at all
  LmpRun r = run_lmp(free_streaming() +
                     "compute L all chute/layer every 10 lags 10 bulk 5 1.1 peratom yes\n"
                     "compute hi all reduce max c_L[1]\ncompute lo all reduce min c_L[1]\n"
                     "compute uy all reduce max c_L[2]\n"
                     "thermo_style custom step c_hi c_lo c_uy\nthermo 10\nrun 100\n"
                     "print \"RESULT hi $(c_hi:%.15g)\"\nprint \"RESULT lo $(c_lo:%.15g)\"\n"
                     "print \"RESULT uy $(c_uy:%.15g)\"\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NEAR(r.result("hi"), 0.5, 1e-9);
  EXPECT_NEAR(r.result("lo"), -0.5, 1e-9);
  EXPECT_NEAR(r.result("uy"), 0.0, 1e-9);
  LmpRun n = run_lmp(free_streaming() +
                     "compute L all chute/layer every 10 lags 10 bulk 5 1.1\n"
                     "compute hi all reduce max c_L[1]\nrun 20\n");
  EXPECT_NE(n.exit_code, 0);
  EXPECT_NE(n.output.find("ERROR"), std::string::npos) << n.output;
}

// <(u^inst)^2> from the grains' velocities: on the free-streaming lattice the layer z in {4, 5, 6}
// has u_x = 0.5 (z - 5), so <u_x^2> = 1/6 exactly from the first sample on (no lag needed),
// u_y = u_z = 0; a surface layer (the top 16 grains, z = 10... one plane) is a rigid translation.
TEST(RunFileFromLammps, InstantaneousFluctuationsOfTheLayerAreExact) {
  LmpRun r = run_lmp(free_streaming() +
                     "compute L all chute/layer every 10 lags 200 bulk 5 1.1\n"
                     "compute C all chute/corr L dr 0.25 components yy\n"
                     "fix H all chute/h5 10 5 run.h5 corr C profile none\n"
                     "compute S all chute/layer every 10 lags 200 surface 16\n"
                     "compute CS all chute/corr S dr 0.25 components yy\n"
                     "fix HS all chute/h5 10 5 surface.h5 corr CS profile none\n"
                     "run 100\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  chutecorr::Block b = total_of(r.dir + "/run.h5");
  ASSERT_EQ(b.layer_u2_inst.size(), 4u);
  EXPECT_EQ(b.layer_u2_inst[3], 10);  // samples at steps 10, ..., 100, before any lag is ready
  EXPECT_EQ(b.layer_samples[0], 0);
  EXPECT_LT(rel(b.layer_u2_inst[0] / b.layer_u2_inst[3], 1.0 / 6.0), 1e-12);
  EXPECT_LT(b.layer_u2_inst[1] / b.layer_u2_inst[3], 1e-20);
  EXPECT_LT(b.layer_u2_inst[2] / b.layer_u2_inst[3], 1e-20);
  chutecorr::Block s = total_of(r.dir + "/surface.h5");
  EXPECT_EQ(s.layer_u2_inst[3], 10);
  EXPECT_LT(s.layer_u2_inst[0] / s.layer_u2_inst[3], 1e-20);
}

// A killed run's file opens with the standard tools as it is (no h5clear).
TEST(RunFileFromLammps, AKilledRunsFileOpensInH5dump) {
  // a block every 5 10^4 steps; killed just after the first, between two writes (a kill inside
  // a write, a few ms of each block, may leave the file inconsistent, as docs/run-file.md says)
  LmpRun r = killed_after_blocks(5000, 1);
  ASSERT_EQ(r.exit_code, 128 + 9) << r.output;
  ASSERT_GE(chutecorr::read_run_file(r.dir + "/run.h5").blocks.size(), 1u);
  std::string cmd = "h5dump -H '" + r.dir + "/run.h5' > '" + r.dir + "/dump.txt' 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "h5dump refused the killed run's file";
  cmd = "h5dump -d /blocks/samples '" + r.dir + "/run.h5' > /dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

// SIGTERM (kill, timeout, mpirun passing it on), SIGINT and SIGHUP are held while a block is
// written and end the run once the file is closed. Here a block is written at every sample, so
// the writer is almost always inside a write: before, about every second SIGTERM left a file
// whose data h5dump and h5py could not read (5 of 10 by hand); now every one of 8 must be whole.
TEST(RunFileFromLammps, ASigtermInsideABlocksWriteWaitsForTheFileToClose) {
  for (int k = 0; k < 8; ++k) {
    // once two blocks are written (not after a fixed time: a slow machine had none by then), at
    // points 0.13 s apart
    const double after = 0.13 * k;
    LmpRun r = killed_after_blocks(1, 2, "TERM", after);
    ASSERT_EQ(r.exit_code, 128 + 15) << r.output;
    chutecorr::RunFile f;
    ASSERT_NO_THROW(f = chutecorr::read_run_file(r.dir + "/run.h5")) << "killed after " << after;
    EXPECT_GE(f.blocks.size(), 2u);
    // every dataset read whole, as h5py and h5dump read (fitcorr's SWMR-capable reader reads
    // past the end the superblock records, so it passed over files that both refused)
    const std::string cmd = "h5dump '" + r.dir + "/run.h5' > /dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << "h5dump refused the file killed after " << after;
  }
}
