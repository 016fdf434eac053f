// fitcorr's analyses across files and of other inputs: replicas and --lambda-at, the options' usage
// errors, L over lambda, hstop, and the text files import reads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "runfile.h"
#include "synthetic_run.h"

// --replicas --lambda-at: each component's lambda at that lag across replicas. Replicas whose
// C(r) is the known exponential give the synthetic lambda itself with no scatter; noisy ones give
// the mean and s/sqrt(n) of each file's own fit (fitcorr fit --format json). A lag the files
// lack is a usage error listing theirs.
TEST_F(FitcorrCli, LambdaAtGivesEveryComponentAcrossReplicas) {
  auto replicas = [&](double noise, const std::string &stem) {
    std::vector<std::string> files;
    for (int k = 0; k < 3; ++k) {
      SyntheticRun s;
      s.noise = noise;
      s.seed = 21 + k;
      s.bagnold_a = 0.3 + 0.01 * k;  // files that differ (in their profiles) even without noise
      files.push_back(dir + "/" + stem + std::to_string(k) + ".h5");
      s.write(files.back());
    }
    return files;
  };
  const SyntheticRun truth;
  const std::vector<std::string> exact = replicas(0, "exact");
  Result r = run("table " + exact[0] + " " + exact[1] + " " + exact[2] +
                 " --replicas --lambda-at 1 --format json");
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out)["quantities"];
  for (size_t c = 0; c < truth.comps.size(); ++c) {
    const auto &q = j["lambda_" + truth.comps[c] + "_at"];
    EXPECT_NEAR(q["mean"].get<double>(), truth.lambda(static_cast<int>(c), 2), 1e-6) << c;
    EXPECT_NEAR(q["se_replicas"].get<double>(), 0, 1e-9) << c;
  }
  const std::vector<std::string> noisy = replicas(0.02, "noisy");
  const std::string args = noisy[0] + " " + noisy[1] + " " + noisy[2];
  Result t = run("table " + args + " --replicas --lambda-at 0.3 --format json --seed 5");
  ASSERT_EQ(t.code, 0) << t.err;
  auto q = nlohmann::json::parse(t.out)["quantities"]["lambda_yy_at"];
  std::vector<double> v;
  for (const auto &f : noisy) {
    Result fit = run("fit " + f + " --format json --seed 5");
    ASSERT_EQ(fit.code, 0) << fit.err;
    const auto parsed = nlohmann::json::parse(fit.out);  // kept: the loop walks a part of it
    for (const auto &comp : parsed["lags"][1]["components"])
      if (comp["name"] == "yy") v.push_back(comp["lambda"]["value"].get<double>());
  }
  ASSERT_EQ(v.size(), 3u);
  const double mean = (v[0] + v[1] + v[2]) / 3;
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  EXPECT_NEAR(q["mean"].get<double>(), mean, 1e-12);
  EXPECT_NEAR(q["se_replicas"].get<double>(), std::sqrt(ss / 2 / 3), 1e-12);
  EXPECT_EQ(run("table " + args + " --replicas --lambda-at 0.3").code, 0);
  EXPECT_EQ(run("table " + args + " --replicas --lambda-at 0.3 --format csv").code, 0);
  Result none = run("table " + args + " --replicas --lambda-at 0.5");
  EXPECT_EQ(none.code, 1);
  EXPECT_NE(
      none.err.find("--lambda-at 0.5: the files have no lag at 0.5 tau0 (theirs: 0.1 0.3 1 3)"),
      std::string::npos)
      << none.err;
}

// --replicas: the mean and standard error across files equal those computed from each file's own
// fit (fitcorr fit --format json, an independent path), and the bootstrap bar is sqrt(sum e^2)/n.
TEST_F(FitcorrCli, ReplicasGiveTheMeanAndTheStandardErrorAcrossFiles) {
  std::vector<std::string> files;
  std::string args;
  for (int k = 0; k < 3; ++k) {
    SyntheticRun s;
    s.noise = 0.02;
    s.seed = 11 + k;
    s.bagnold_a = 0.3 + 0.01 * k;  // replicas that differ: the profile's gdot changes
    files.push_back(dir + "/rep" + std::to_string(k) + ".h5");
    s.write(files.back());
    args += " " + files.back();
  }
  double sum = 0, boot2 = 0;
  std::vector<double> vx;
  for (const auto &f : files) {
    Result r = run("fit " + f + " --format json --seed 5");
    ASSERT_EQ(r.code, 0) << r.err;
    auto j = nlohmann::json::parse(r.out);
    vx.push_back(j["gammadot"]["value"].get<double>());
    boot2 += std::pow(j["gammadot"]["err"].get<double>(), 2);
    sum += vx.back();
  }
  const double mean = sum / 3;
  double ss = 0;
  for (double v : vx) ss += (v - mean) * (v - mean);
  Result r = run("table" + args + " --replicas --format json --seed 5");
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["n"], 3);
  const auto &q = j["quantities"]["gammadot"];
  EXPECT_NEAR(q["mean"].get<double>(), mean, 1e-12 * std::fabs(mean));
  EXPECT_NEAR(q["se_replicas"].get<double>(), std::sqrt(ss / 2 / 3), 1e-12);
  EXPECT_NEAR(q["se_bootstrap"].get<double>(), std::sqrt(boot2) / 3, 1e-12);
  // rising a from replica to replica: a positive drift of gdot
  EXPECT_GT(q["drift"].get<double>(), 0);
  EXPECT_EQ(q["values"].size(), 3u);
  // md and csv too; one file is a usage error; tex is not offered
  EXPECT_EQ(run("table" + args + " --replicas").code, 0);
  EXPECT_EQ(run("table" + args + " --replicas --format csv").code, 0);
  EXPECT_EQ(run("table " + files[0] + " --replicas").code, 1);
  EXPECT_EQ(run("table" + args + " --replicas --format tex").code, 1);
  // files of another state are not replicas: refused, naming what differs (they were averaged)
  SyntheticRun other;
  other.theta = 22;
  other.write(dir + "/other.h5");
  Result mixed = run("table" + args + " " + dir + "/other.h5 --replicas");
  EXPECT_EQ(mixed.code, 1);
  EXPECT_NE(mixed.err.find("are not replicas of one measurement: theta"), std::string::npos)
      << mixed.err;
  // nor under another contact law (another k_n, say: fix chute/h5 names the law by the pair
  // style and a hash of its coefficients); they were averaged, exit 0
  SyntheticRun softer;
  softer.contact_law = "gran/hertz/history 00000000deadbeef";
  softer.write(dir + "/softer.h5");
  Result law = run("table" + args + " " + dir + "/softer.h5 --replicas");
  EXPECT_EQ(law.code, 1);
  EXPECT_NE(law.err.find("are not replicas of one measurement: contact_law gran/hertz/history "
                         "0123456789abcdef against gran/hertz/history 00000000deadbeef"),
            std::string::npos)
      << law.err;
  // ... and where the two LAMMPS versions differ, the message says that a version may name the
  // same law otherwise (pair granular does: 29 Sep 2021 against 4 Feb 2025)
  auto written_by = [&](const std::string &law, const std::string &lammps, std::uint64_t seed) {
    SyntheticRun r;
    r.contact_law = law;
    r.lammps_version = lammps;
    r.noise = 0.01;
    r.seed = seed;
    const std::string path = dir + "/lammps" + std::to_string(seed) + ".h5";
    r.write(path);
    return path;
  };
  const std::string older = written_by(SyntheticRun().contact_law, "29 Sep 2021", 5);
  const std::string newer = written_by(softer.contact_law, "4 Feb 2025", 6);
  Result versions = run("table " + older + " " + newer + " --replicas");
  EXPECT_EQ(versions.code, 1);
  EXPECT_NE(versions.err.find("0123456789abcdef against gran/hertz/history 00000000deadbeef "
                              "(written by LAMMPS 29 Sep 2021 and 4 Feb 2025, which may record"),
            std::string::npos)
      << versions.err;
  EXPECT_EQ(law.err.find("written by LAMMPS"), std::string::npos) << law.err;
  // one file twice, or a copy of it: not independent (a zero scatter would shrink the bar)
  Result twice = run("table" + args + " " + files[0] + " --replicas");
  EXPECT_EQ(twice.code, 1);
  EXPECT_NE(twice.err.find("hold the same data"), std::string::npos) << twice.err;
  ASSERT_EQ(std::system(("cp " + files[1] + " " + dir + "/copy.h5").c_str()), 0);
  EXPECT_EQ(run("table " + files[0] + " " + files[1] + " " + dir + "/copy.h5 --replicas").code, 1);
  // the same where a value is NaN (a strain beyond the lags: no lambda_yy(eps), which compares
  // unequal): two copies were averaged, their scatter of 0 given as the replica bar
  Result nan_copies = run("table " + files[1] + " " + dir + "/copy.h5 --replicas --epsilon 1000");
  EXPECT_EQ(nan_copies.code, 1);
  EXPECT_NE(nan_copies.err.find("hold the same data"), std::string::npos) << nan_copies.err;
  // copies are refused before the analysis: a copy of a file no fit can be made of was reported
  // as that file's failure (exit 3) after every file was analysed
  SyntheticRun unfittable;
  unfittable.c0 = 0;
  unfittable.write(dir + "/flat.h5");
  ASSERT_EQ(std::system(("cp " + dir + "/flat.h5 " + dir + "/flat_copy.h5").c_str()), 0);
  Result flat_copies = run("table " + dir + "/flat.h5 " + dir + "/flat_copy.h5 --replicas");
  EXPECT_EQ(flat_copies.code, 1) << flat_copies.err;
  EXPECT_NE(flat_copies.err.find("hold the same data"), std::string::npos) << flat_copies.err;
  EXPECT_EQ(run("table " + dir + "/flat.h5 --replicas " + files[0]).code, 3);
  SyntheticRun bigger;  // another block size alone: still a replica
  bigger.samples_per_block = 80;
  bigger.write(dir + "/bigger.h5");
  EXPECT_EQ(run("table" + args + " " + dir + "/bigger.h5 --replicas").code, 0);
}

// Hostile options (issue #14): every bad value of every analysis option is a usage error (exit 1)
// whose message names the option; none is accepted silently.
struct BadOption {
  const char *name, *args, *message;
};
class FitcorrBadOption : public FitcorrCli, public ::testing::WithParamInterface<BadOption> {};

TEST_P(FitcorrBadOption, IsAUsageErrorNamingTheOption) {
  std::string args = GetParam().args;
  for (size_t p = args.find("FILE"); p != std::string::npos; p = args.find("FILE"))
    args.replace(p, 4, file);
  Result r = run(args);
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Hostile, FitcorrBadOption,
    ::testing::Values(
        BadOption{"GdotWindowNaN", "fit FILE --gdot-window nan", "--gdot-window"},
        BadOption{"GdotWindowInf", "fit FILE --gdot-window inf", "--gdot-window"},
        BadOption{"GdotWindowZero", "fit FILE --gdot-window 0", "--gdot-window"},
        BadOption{"PhiWindowNaN", "fit FILE --phi-window nan", "--phi-window"},
        BadOption{"PhiWindowNegative", "fit FILE --phi-window -1", "--phi-window"},
        BadOption{"EpsilonNaN", "fit FILE --epsilon nan", "--epsilon"},
        BadOption{"EpsilonZero", "fit FILE --epsilon 0", "--epsilon"},
        BadOption{"EpsilonText", "fit FILE --epsilon small", "--epsilon"},
        BadOption{"SpacingNaN", "fit FILE --spacing nan", "--spacing"},
        BadOption{"SpacingNegative", "fit FILE --spacing -0.5", "--spacing"},
        BadOption{"RminNaN", "fit FILE --rmin nan", "--rmin"},
        BadOption{"RminNegative", "fit FILE --rmin -1", "--rmin"},
        BadOption{"RmaxNaN", "fit FILE --rmax nan", "--rmax"},
        BadOption{"RmaxZero", "fit FILE --rmax 0", "--rmax"},
        BadOption{"FractionNaN", "fit FILE --fraction nan", "--fraction"},
        BadOption{"FractionOne", "fit FILE --fraction 1", "--fraction"},
        BadOption{"PointsOne", "fit FILE --points 1", "--points"},
        BadOption{"PointsHuge", "fit FILE --points 2000000000", "--points"},
        BadOption{"PointsText", "fit FILE --points four", "--points"},
        BadOption{"BootstrapNegative", "fit FILE --bootstrap -1", "--bootstrap"},
        BadOption{"BootstrapHuge", "fit FILE --bootstrap 2000000000", "--bootstrap"},
        // a window that holds no r was blamed on the data ("no correlation function could be
        // fitted", exit 3)
        BadOption{"RminAboveRmax", "fit FILE --rmin 3 --rmax 1", "--rmin 3 must be below --rmax 1"},
        BadOption{"BootstrapBlockHuge", "fit FILE --bootstrap-block 2000000000",
                  "--bootstrap-block"},
        BadOption{"FirstBlocksNegative", "fit FILE --first-blocks -3", "--first-blocks"},
        BadOption{"SeedText", "fit FILE --seed abc", "--seed"},
        BadOption{"MeanUnknown", "fit FILE --mean global", "--mean"},
        BadOption{"UnknownOption", "fit FILE --lambda=3", "--lambda"},
        BadOption{"UnknownOptionSpaced", "fit FILE --lambda 3", "Run with --help"},
        BadOption{"TableFormat", "table FILE --format xml", "--format"},
        BadOption{"FitFormat", "fit FILE --format yaml", "--format"},
        BadOption{"TableReplicasTex", "table FILE FILE --replicas --format tex", "--replicas"},
        BadOption{"TableOneReplica", "table FILE --replicas", "--replicas"},
        BadOption{"LambdaAtWithoutReplicas", "table FILE --lambda-at 1", "--lambda-at needs"},
        BadOption{"LambdaAtNaN", "table FILE FILE --replicas --lambda-at nan", "--lambda-at"},
        BadOption{"LambdaAtZero", "table FILE FILE --replicas --lambda-at 0", "--lambda-at"},
        BadOption{"LambdaAtNegative", "table FILE FILE --replicas --lambda-at -1", "--lambda-at"},
        BadOption{"NoSubcommandFile", "FILE", "subcommand"},
        BadOption{"ImportLagNaN", "import FILE --lags nan -o x.h5", "--lags"},
        BadOption{"ImportLagNegative", "import FILE --lags 200,-5 -o x.h5", "--lags"},
        BadOption{"ImportLagFraction", "import FILE --lags 2.5 -o x.h5", "--lags"},
        BadOption{"ImportLagEmpty", "import FILE --lags 200,,300 -o x.h5", "--lags"},
        BadOption{"ImportDtNaN", "import FILE --lags 200 --dt nan -o x.h5", "--dt"},
        BadOption{"ImportAreaZero", "import FILE --lags 200 --area 0 -o x.h5", "--area"},
        BadOption{"ImportLagsOutOfOrder", "import FILE --lags 200,20 -o x.h5", "--lags"},
        BadOption{"ImportLagRepeated", "import FILE --lags 200,200 -o x.h5", "--lags"},
        BadOption{"ImportThetaNinety", "import FILE --lags 200 --theta 95 -o x.h5", "--theta"},
        // -o '' was the standard output (table, exit 0) or a folder named "" (plot)
        BadOption{"TableOutputEmpty", "table FILE -o ''", "--output: needs a name"},
        BadOption{"PlotOutputEmpty", "plot FILE -o ''", "--output: needs a name"},
        BadOption{"ImportOutputEmpty", "import FILE --lags 200 -o ''", "--output: needs a name"},
        BadOption{"ImportZLayerInf", "import FILE --lags 200 --z-layer inf -o x.h5", "--z-layer"},
        BadOption{"ImportBinNaN", "import FILE --lags 200 --bin nan -o x.h5", "--bin"},
        BadOption{"SeedNegative", "fit FILE --seed -1", "--seed"},
        BadOption{"SeedEmpty", "fit FILE --seed ''", "--seed"},
        BadOption{"SeedFraction", "table FILE --seed 2.5", "--seed"},
        // hexadecimal was read (std::stod and CLI11 both take it), which no LAMMPS input does
        BadOption{"PointsHex", "fit FILE --points 0x4", "--points"},
        BadOption{"FirstBlocksHex", "fit FILE --first-blocks 0x10", "--first-blocks"},
        BadOption{"SpacingHex", "fit FILE --spacing 0x1p-1", "--spacing"},
        BadOption{"EpsilonHex", "fit FILE --epsilon 0X1", "--epsilon"},
        BadOption{"ImportLagHex", "import FILE --lags 0x10 -o x.h5", "--lags"},
        BadOption{"ImportVxColumnHex", "import FILE --lags 200 --vx-column 0x5 -o x.h5",
                  "--vx-column"},
        // more digits than a 64-bit integer holds: said as such (it was "needs a whole number
        // in decimal digits", as for a word)
        BadOption{"SeedOfTwentyDigits", "fit FILE --seed 99999999999999999999",
                  "more than 18 digits"}),
    [](const ::testing::TestParamInfo<BadOption> &info) { return std::string(info.param.name); });

// L / lambda (issue #16): an exactly exponential C(r) gives ln(1/0.07) = 2.66, and the fit's own
// intercept accounts for all of it (no tail beyond the fit window).
TEST_F(FitcorrCli, LOverLambdaOfAnExponentialIsLnOfOneOverTheFraction) {
  SyntheticRun s;  // noise 0: C(r) = c0 exp(-r / lambda) exactly
  const std::string exact = dir + "/exact.h5";
  s.write(exact);
  Result r = run("fit " + exact + " --format json --bootstrap 0");
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  int checked = 0;
  for (const auto &l : j["lags"])
    for (const auto &c : l["components"]) {
      if (c["L_over_lambda"].is_null()) continue;
      ++checked;
      // L is interpolated linearly between r points 0.25 d apart: within 1 %
      EXPECT_NEAR(c["L_over_lambda"].get<double>(), std::log(1 / 0.07), 0.03) << c["name"];
      EXPECT_NEAR(c["L_over_lambda_exponential"].get<double>(), std::log(1 / 0.07), 1e-9);
    }
  EXPECT_GT(checked, 0);
}

// fitcorr hstop: the bracket per base in text and JSON, the paper's value for the angle; a file
// that is not the driver's is a bad file (exit 2) naming itself.
TEST_F(FitcorrCli, HstopGivesTheBracketPerBase) {
  const std::string tsv = dir + "/t25.tsv";
  std::ofstream(tsv) << "base\th\tgrains\tsteps\ttau\tvx_end\tflow_state\tverdict\toutcome\n"
                        "generated\t3\t682\t580000\t156\t0.0096\t4\t0\tstopped\n"
                        "generated\t4\t909\t4610000\t661\t0.16\t3\t1\tflows\n";
  Result t = run("hstop " + tsv + " --theta 25");
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.out.find("| generated | 3 | 4 | – | 3 < h_stop <= 4 |"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("Silbert et al. 2003): 5"), std::string::npos) << t.out;
  Result j = run("hstop " + tsv + " --theta 25 --format json");
  ASSERT_EQ(j.code, 0) << j.err;
  auto js = nlohmann::json::parse(j.out);
  EXPECT_EQ(js["paper_hstop"], 5.0);
  EXPECT_EQ(js["bases"][0]["stopped_max"], 3.0);
  EXPECT_EQ(js["bases"][0]["flows_min"], 4.0);
  Result bad = run("hstop " + dir + "/nope.tsv");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("nope.tsv"), std::string::npos) << bad.err;
  EXPECT_EQ(run("hstop " + tsv + " --theta 95").code, 1);
}

// fix ave/time and fix ave/chunk text that fitcorr import wrote into a run file which the reader
// then refused, or read at other distances (found by mutating each line and word of LAMMPS's own
// output, session 18): a negative step, an r column that is not compute chute/corr's grid
// 0, dr, 2 dr, ..., a negative grain count. The unchanged text is the control.
TEST_F(FitcorrCli, ImportRefusesTextTheRunFileCouldNotHold) {
  // one lag, all six components: 1 + 6 numerators + 2 denominators after the row index
  auto corr = [](const std::string &head, const std::string &r1) {
    return "# fix ave/time\n" + head + "\n1 0 1 1 1 1 1 1 1 1\n2 " + r1 +
           " 0.5 0.5 0.5 0.5 0.5 0.5 0.5 0.5\n3 0.5 0.2 0.2 0.2 0.2 0.2 0.2 0.2 0.2\n";
  };
  const std::string profile = "# chunk\n10 2 5\n1 0.5 3 1.0\n2 1.5 2 2.0\n";
  auto import = [&](const std::string &c, const std::string &p) {
    std::ofstream(dir + "/c.txt") << c;
    std::ofstream(dir + "/p.txt") << p;
    return run("import " + dir + "/c.txt --lags 10 --profile " + dir +
               "/p.txt --vx-column 4 --area 16 --z-layer 1 --overwrite -o " + dir + "/i.h5");
  };
  Result control = import(corr("10 3", "0.25"), profile);
  ASSERT_EQ(control.code, 0) << control.err;
  EXPECT_NE(run("fit " + dir + "/i.h5").code, 2) << "the control's run file is readable";
  Result negative_step = import(corr("-1 3", "0.25"), profile);
  EXPECT_EQ(negative_step.code, 2);
  EXPECT_NE(negative_step.err.find("a step of 0 or more"), std::string::npos) << negative_step.err;
  Result off_grid = import(corr("10 3", "-1"), profile);  // dr was taken as 1.25
  EXPECT_EQ(off_grid.code, 2);
  EXPECT_NE(off_grid.err.find("row 1: its r is not 0 x dr"), std::string::npos) << off_grid.err;
  Result negative_count =
      import(corr("10 3", "0.25"), "# chunk\n10 2 5\n1 0.5 -3 1.0\n2 1.5 2 2.0\n");
  EXPECT_EQ(negative_count.code, 2);
  EXPECT_NE(negative_count.err.find("a chunk row counts -3 grains"), std::string::npos)
      << negative_count.err;
}

// Windows narrower than the profile's bins: phi_bulk, or the shear rate and I, are null and the
// report says why (both were null without a word, exit 0).
TEST_F(FitcorrCli, WindowsThatHoldTooFewBinsAreSaid) {
  Result normal = run("fit " + file + " --bootstrap 20");
  ASSERT_EQ(normal.code, 0) << normal.err;
  EXPECT_EQ(normal.out.find("window ("), std::string::npos) << normal.out;
  Result narrow = run("fit " + file + " --bootstrap 20 --phi-window 1e-300 --gdot-window 1e-300");
  ASSERT_EQ(narrow.code, 0) << narrow.err;
  EXPECT_NE(narrow.out.find("holds no bin centre of the profile"), std::string::npos) << narrow.out;
  EXPECT_NE(narrow.out.find("profile bins with grains, its fit needs 2: no gdot or I "
                            "(--gdot-window)"),
            std::string::npos)
      << narrow.out;
}

// An imported profile's depths are the file's own: its bin and bottom from the chunks' centres
// (Coord1), a --bin or a layer that contradicts them refused. The bin was --bin's (0.9 unless
// given) and the bottom z = 0, whatever the file said: on a profile of bin 1 (tests/fuzz's
// text_output.in) the default gave phi_bulk 0.551 and a shear rate of 0 where the file's own bin
// gives 0.502 and 0.036, --bin 0.5 gave 0.958, all with exit 0; --vx-column 3 took the grain count
// (Ncount) as v_x, and a missing --z-layer took the shear rate at z = 0.
TEST_F(FitcorrCli, ImportedProfilesKeepTheFilesOwnBins) {
  std::ofstream(dir + "/c.txt") << "# fix ave/time\n10 3\n1 0 1 1 1 1 1 1 1 1\n2 0.25 0.5 0.5 0.5 "
                                   "0.5 0.5 0.5 0.5 0.5\n3 0.5 0.2 0.2 0.2 0.2 0.2 0.2 0.2 0.2\n";
  auto import = [&](const std::string &profile, const std::string &options) {
    std::ofstream(dir + "/p.txt") << profile;
    return run("import " + dir + "/c.txt --lags 10 --profile " + dir + "/p.txt --area 16 " +
               options + " --overwrite -o " + dir + "/i.h5");
  };
  auto bins = [&]() {
    const chutecorr::RunDescription d =
        chutecorr::RunDescription::from_metadata(chutecorr::read_run_file(dir + "/i.h5").meta);
    return std::make_pair(d.profile_bin, d.profile_zlo);
  };
  // bin/1d z lower 0.5 from an origin at z = 1 (bins 1-1.5, 1.5-2, 2-2.5), two outputs
  const std::string half =
      "# chunk\n10 3 6\n1 1.25 2 1.0\n2 1.75 2 2.0\n3 2.25 2 3.0\n"
      "20 3 6\n1 1.25 2 1.0\n2 1.75 2 2.0\n3 2.25 2 3.0\n";
  Result own = import(half, "--z-layer 1.75");
  ASSERT_EQ(own.code, 0) << own.err;
  EXPECT_DOUBLE_EQ(bins().first, 0.5);
  EXPECT_DOUBLE_EQ(bins().second, 1.0);
  Result same = import(half, "--z-layer 1.75 --bin 0.5");
  EXPECT_EQ(same.code, 0) << same.err;
  Result other_bin = import(half, "--z-layer 1.75 --bin 0.9");
  EXPECT_EQ(other_bin.code, 2);
  EXPECT_NE(other_bin.err.find("--bin 0.9 is not the profile's bin: its chunk centres (Coord1) "
                               "are 0.5 apart"),
            std::string::npos)
      << other_bin.err;
  Result outside = import(half, "--z-layer 5");
  EXPECT_EQ(outside.code, 2);
  EXPECT_NE(outside.err.find("--z-layer 5 is outside the profile (its bins span z = 1 to 2.5)"),
            std::string::npos)
      << outside.err;
  Result no_layer = import(half, "");
  EXPECT_EQ(no_layer.code, 1);
  EXPECT_NE(no_layer.err.find("--profile needs --z-layer"), std::string::npos) << no_layer.err;
  Result count_as_vx = import(half, "--z-layer 1.75 --vx-column 3");
  EXPECT_EQ(count_as_vx.code, 1);
  EXPECT_NE(count_as_vx.err.find("--vx-column"), std::string::npos) << count_as_vx.err;
  Result moved = import(
      "# chunk\n10 2 4\n1 1.25 2 1.0\n2 1.75 2 2.0\n"
      "20 2 4\n1 1.5 2 1.0\n2 2.0 2 2.0\n",
      "--z-layer 1.75");
  EXPECT_EQ(moved.code, 2);
  EXPECT_NE(moved.err.find("chunk 1 is centred at 1.5, an earlier output's at 1.25"),
            std::string::npos)
      << moved.err;
  Result uneven =
      import("# chunk\n10 3 6\n1 0.5 2 1.0\n2 1.5 2 2.0\n3 3.5 2 3.0\n", "--z-layer 1.5");
  EXPECT_EQ(uneven.code, 2);
  EXPECT_NE(uneven.err.find("not evenly spaced upwards (chunk 2 at 1.5)"), std::string::npos)
      << uneven.err;
  Result one_chunk = import("# chunk\n10 1 2\n1 0.5 2 1.0\n", "--z-layer 0.5");
  EXPECT_EQ(one_chunk.code, 2);
  EXPECT_NE(one_chunk.err.find("a profile of one chunk: give its bin size (--bin)"),
            std::string::npos)
      << one_chunk.err;
  EXPECT_EQ(import("# chunk\n10 1 2\n1 0.5 2 1.0\n", "--z-layer 0.5 --bin 1").code, 0);
  EXPECT_DOUBLE_EQ(bins().second, 0.0);
  EXPECT_EQ(
      run("import " + dir + "/c.txt --lags 10 --profile '' --z-layer 1 -o " + dir + "/e.h5").code,
      1);
}

// Text inputs that are no text, or numbers that are none: each said as what it is. A folder was "a
// file without a header" (hstop) or one "with no output of fix ave/time" (import); an angle in a
// driver file's name beyond 90 degrees was printed as the piles' angle; a 'nan' in a row was a row
// "of too few columns".
TEST_F(FitcorrCli, TextInputsThatAreNoTextAreSaidAsSuch) {
  // an angle in the file's name beyond 90 degrees (it was printed as the piles' angle), and a
  // folder (it was called a file without a header)
  std::ofstream(dir + "/t95.tsv") << "base\th\tgrains\tsteps\ttau\tvx_end\tflow_state\tverdict\t"
                                     "outcome\ngenerated\t3\t682\t580000\t156\t0.0096\t4\t0\t"
                                     "stopped\n";
  Result steep = run("hstop " + dir + "/t95.tsv");
  EXPECT_NE(steep.code, 0);
  EXPECT_NE(steep.err.find("is not an incline angle in [0, 90)"), std::string::npos) << steep.err;
  Result folder = run("hstop " + dir);
  EXPECT_EQ(folder.code, 2);
  EXPECT_NE(folder.err.find("it is a folder"), std::string::npos) << folder.err;
  Result imported = run("import " + dir + " --lags 10 -o " + dir + "/imported.h5");
  EXPECT_EQ(imported.code, 2);
  EXPECT_NE(imported.err.find("it is a folder"), std::string::npos) << imported.err;
  // a 'nan' or an out-of-range number in fix ave/time's rows (LAMMPS prints non-finite values so)
  // is said as one; the row was said to have too few columns
  for (const std::string value : {"nan", "1e400", "x"}) {
    std::ofstream(dir + "/odd.txt") << "# fix ave/time\n10 1\n1 0 " << value << " 1 1 1 1 1 1 1\n";
    Result odd = run("import " + dir + "/odd.txt --lags 10 --overwrite -o " + dir + "/odd.h5");
    EXPECT_EQ(odd.code, 2) << value;
    EXPECT_NE(odd.err.find("odd.txt:3: column 3 is '" + value + "', not a finite number"),
              std::string::npos)
        << odd.err;
  }
}
