// inputs/chute.in, the user's script, end to end on tiny scenes: the scene and run file it makes,
// the mu(I) start, its refusals of bad numbers, continuations from data and restart files, what it
// never overwrites, the pile's flags, and a migrating measurement on two ranks.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <regex>

#include "lmp_runner.h"
#include "runfile.h"

// The user's script, inputs/chute.in, end to end on a tiny scene: a new scene whose fill counts
// the base (count all), a measured run, a run file with the blocks and layer asked for.
TEST(InputScript, ChuteInMakesASceneAndARunFile) {
  LmpRun r = run_lmp(
      "include SOURCE/inputs/chute.in\n"
      "print \"RESULT nflow $(count(flow))\"\n"
      "print \"RESULT nbase $(count(chute_base))\"\n",
      1,
      std::string("-var plugin ") + CHUTECORR_PLUGIN +
          " -var lx 6 -var ly 6 -var h 4 -var n 150 -var count all -var theta 25"
          " -var bagnold 1.0 -var run 1000 -var measure 1 -var zlayer 2.0"
          " -var lags \"50 100\" -var every 10 -var block 20 -var thermo 500"
          " -var out t");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GE(r.result("nbase"), 36);  // 1 per unit area on 6 x 6
  EXPECT_EQ(r.result("nflow") + r.result("nbase"), 150);
  chutecorr::RunFile rf = chutecorr::read_run_file(r.dir + "/t.h5");
  EXPECT_EQ(rf.blocks.size(), 5u);  // 1000 steps / (10 x 20)
  EXPECT_DOUBLE_EQ(rf.meta.number("layer_zcenter"), 2.0);
  EXPECT_EQ(rf.shape.nlags, 2);
}

namespace {
std::string tiny_chute_vars(const std::string &out, const std::string &extra = "",
                            const std::string &run = "1000") {
  return std::string("-var plugin ") + CHUTECORR_PLUGIN +
         " -var lx 6 -var ly 6 -var h 3 -var n 150 -var count all -var theta 25"
         " -var bagnold 1.0 -var run " +
         run +
         " -var measure 1 -var zlayer 2.0"
         " -var lags \"50 100\" -var every 10 -var block 20 -var thermo 500 -var out " +
         out + " " + extra;
}
}  // namespace

// The mu(I) start (-var rheology 1): the Bagnold start's speed is the law's
// V = (2/3) I0 (tan theta - mus) / (mu2 - tan theta) sqrt(cos theta) h^1.5 for the constants given,
// and an angle outside the law's range stops the script with a message naming it.
TEST(InputScript, RheologyStartTakesTheMuIPredictedSpeed) {
  const std::string law =
      " -var rheology 1 -var mus 0.35 -var mu2 0.67 -var I0 0.33 -var measure 0";
  LmpRun r = run_lmp("include SOURCE/inputs/chute.in\nprint \"RESULT V ${bagnold}\"\n", 1,
                     tiny_chute_vars("t", law, "10"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double t = std::tan(25.0 * M_PI / 180.0);
  const double v = 2.0 / 3.0 * 0.33 * (t - 0.35) / (0.67 - t) *
                   std::sqrt(std::cos(25.0 * M_PI / 180.0)) * std::pow(3.0, 1.5);  // h = 3
  EXPECT_NEAR(r.result("V"), v, 1e-9 * v);
  std::string steep_vars = tiny_chute_vars("t", law, "10");
  steep_vars.replace(steep_vars.find("-var theta 25"), 13, "-var theta 35");
  LmpRun steep = run_lmp("include SOURCE/inputs/chute.in\n", 1, steep_vars);
  EXPECT_NE(steep.exit_code, 0);
  EXPECT_NE(steep.output.find("rheology 1 needs"), std::string::npos) << steep.output;
  // bad constants: named, before any grain is made
  for (auto [bad, named] : {std::pair{" -var I0 -1", "needs I0 > 0"},
                            {" -var mu2 0.3", "mus < mu2"},
                            {" -var mus abc", "variable mus is 'abc': not a number"}}) {
    LmpRun r2 = run_lmp("include SOURCE/inputs/chute.in\n", 1,
                        tiny_chute_vars("t", std::string(bad) + law, "10"));
    EXPECT_NE(r2.exit_code, 0) << bad;
    EXPECT_NE(r2.output.find(named), std::string::npos) << bad << "\n" << r2.output;
  }
}

// -var gammat: the tangential damping goes to gran/hertz/history with the same x 2/d as gamman
// (Silbert et al. 2003's gamman/2 = 25 -> 50), and the scene runs with it.
TEST(InputScript, TangentialDampingTakesTheContactLawsFactor) {
  LmpRun r = run_lmp("include SOURCE/inputs/chute.in\nprint \"RESULT Gt ${Gt}\"\n", 1,
                     tiny_chute_vars("t", "-var gammat 25 -var measure 0", "10"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_DOUBLE_EQ(r.result("Gt"), 50.0);
  // a negative damping would feed energy into every contact: refused, named
  LmpRun bad = run_lmp("include SOURCE/inputs/chute.in\n", 1,
                       tiny_chute_vars("t", "-var gammat -5 -var measure 0", "10"));
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("gammat must not be negative"), std::string::npos) << bad.output;
}

// The script's own numbers: LAMMPS runs a negative timestep backwards and a zero one not at all,
// silently; chute.in stops first, naming the variable.
TEST(InputScript, ChuteInRefusesItsBadNumbersNamingThem) {
  for (auto [bad, named] :
       {std::pair{"-var dt -1e-4", "dt must be positive"},
        {"-var dt 0", "dt must be positive"},
        {"-var fast -1", "fast and warm must not be negative"},
        {"-var warm -5", "fast and warm must not be negative"},
        {"-var replicate 1.5", "replicate must be a whole number"},
        {"-var replicate 2", "replicate 2 needs -var start"},
        {"-var lx 0", "lx and ly must be positive"},
        {"-var n -5", "n must be a whole number >= 0"},
        {"-var h -5 -var n 0", "h must be positive"},
        {"-var kn 0", "kn must be positive"},
        {"-var mu -1", "gamman and mu must not be negative"},
        {"-var restartevery -5", "restartevery must be a whole number"},
        {"-var layer sideways", "variable layer is 'sideways': not one of bulk, surface"},
        // an empty prefix wrote the hidden files .h5 and .data, exit 0
        {"-var out ''", "out must not be empty"},
        // a typo was the typical contact law; 2 was on for some switches
        {"-var contact stif", "variable contact is 'stif': not one of typical, stiff, soft"},
        // a number: LAMMPS's "Invalid Boolean syntax in if command"
        {"-var contact 0", "variable contact is '0': not one of typical"},
        {"-var h5mode 1", "variable h5mode is '1': not one of auto, create"},
        {"-var rheology 2", "are switches, 0 or 1: got measure"},
        {"-var measure 1 -var surface 2", "are switches, 0 or 1"},
        // a word: LAMMPS's "Variable evaluation before simulation box is defined", naming its
        // helper h_value; 1e400 ran as inf
        {"-var h nan", "variable h is 'nan': not a number"},
        {"-var theta steep", "variable theta is 'steep': not a number"},
        {"-var dt 1e400", "variable dt is '1e400': 1e400 is beyond"},
        {"-var rheology 1 -var I0 big", "variable I0 is 'big': not a number"},
        {"-var measure 1 -var zlayer top", "variable zlayer is 'top'"},
        // counts of steps: LAMMPS's "Expected integer parameter instead of '0.5'" named the
        // value, not the -var
        {"-var run 0.5", "run, warm and thermo must be whole numbers of steps"},
        {"-var thermo -1", "run, warm and thermo must be whole numbers of steps"},
        {"-var warm 1e300", "run, warm and thermo must be whole numbers of steps"},
        // fast is a time at 4 dt: LAMMPS's "Invalid run command N value" (1e9) and "Expected
        // integer parameter" (1e300), after the scene was made, named neither
        {"-var fast 1e9", "fast 1e9 (tau0, run at 4 dt, dt 1.0e-4) is more than 2147483647 steps"},
        {"-var fast 1e300", "fast 1e300 (tau0, run at 4 dt, dt 1.0e-4) is more than"},
        {"-var restartevery 1e10",
         "restartevery must be a whole number from 0 (no restart files) to 2147483647"}}) {
    LmpRun r = run_lmp("include SOURCE/inputs/chute.in\n", 1,
                       std::string(bad) + " " + tiny_chute_vars("t", "-var measure 0", "10"));
    EXPECT_NE(r.exit_code, 0) << bad;
    EXPECT_NE(r.output.find(named), std::string::npos) << bad << "\n" << r.output;
  }
}

// Counts of steps written as floating-point numbers (-var run 1e6) are whole numbers all the
// same: LAMMPS's run and thermo refused them ("Expected integer parameter instead of '1e6'").
TEST(InputScript, StepCountsWrittenAsFloatingPointNumbersRun) {
  LmpRun r = run_lmp("include SOURCE/inputs/chute.in\n", 1,
                     "-var warm 1e1 -var restartevery 2.0e2 " +
                         tiny_chute_vars("t", "-var measure 0 -var thermo 1e2", "3e2"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Loop time of"), std::string::npos) << r.output;
  // thermo every 100 steps of the 300-step run: its last line at step 310 (after warm's 10)
  // (the column's width differs between LAMMPS versions)
  EXPECT_TRUE(std::regex_search(r.output, std::regex("\n +310 +150 "))) << r.output;
}

// -var fast T runs the first T tau0 at 4 dt, then the run at dt: 0.04 tau0 at 4e-4 is 100 steps
// before the run's 10 (the count written out as a whole number, as run and warm are), and
// the timestep is dt again after it.
TEST(InputScript, TheFastStartRunsItsTimeAtFourTimesTheTimestep) {
  LmpRun r = run_lmp(
      "include SOURCE/inputs/chute.in\nprint \"RESULT step $(step)\"\nprint \"RESULT dt $(dt)\"\n",
      1, "-var fast 0.04 " + tiny_chute_vars("t", "-var measure 0", "10"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_DOUBLE_EQ(r.result("step"), 110.0);
  EXPECT_DOUBLE_EQ(r.result("dt"), 1.0e-4);
  EXPECT_NE(r.output.find(" for 100 steps with "), std::string::npos) << r.output;
}

// A continued state keeps its grains, so -var h is then only the run file's attribute h, from
// which fitcorr picks the paper's column: a 40 d state continued without -var h 40 was recorded
// as h = 20 (the default), exit 0. The flowing count must give about the h asked for.
TEST(InputScript, AContinuedStateIsRecordedAtItsOwnHeight) {
  LmpRun first = run_lmp("include SOURCE/inputs/chute.in\n", 1,
                         tiny_chute_vars("first", "-var measure 0", "10"));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string start = "-var start " + first.dir + "/first.data ";
  // 150 grains with the base on 6 d x 6 d: about 110 flowing, h = 2.7 at the fill's packing
  LmpRun wrong = run_lmp("include SOURCE/inputs/chute.in\n", 1,
                         start + "-var h 6 " + tiny_chute_vars("wrong", "-var measure 0", "10"));
  EXPECT_NE(wrong.exit_code, 0);
  EXPECT_NE(wrong.output.find("flowing grains, a pile of about h = 2."), std::string::npos)
      << wrong.output;
  EXPECT_NE(wrong.output.find("not h = 6: give -var h"), std::string::npos) << wrong.output;
  LmpRun right =
      run_lmp("include SOURCE/inputs/chute.in\n", 1, start + tiny_chute_vars("right", "", "100"));
  ASSERT_EQ(right.exit_code, 0) << right.output;
  EXPECT_DOUBLE_EQ(chutecorr::read_run_file(right.dir + "/right.h5").meta.number("h"), 3.0);
}

// An output path that cannot be written: before, the whole run went by and its end state was
// lost at the final write_data (an MPI_Abort, whose message a pipe lost). Now the script writes
// a file beside ${out}.data first and stops there, before any step; the line it prints before
// that survives the abort (fix chute/base flushes the output at every init).
TEST(InputScript, AnOutputPathThatCannotBeWrittenStopsBeforeTheRun) {
  LmpRun r = run_lmp("include SOURCE/inputs/chute.in\n", 1,
                     tiny_chute_vars("no/such/folder/t", "-var measure 0", "1000000"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("chute.in: checking that no/such/folder/t.data can be written"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("Loop time"), std::string::npos) << r.output;
}

// The end state replaces its file whole, never in place: write_data and write_restart wrote into
// ${out}.data and ${out}.restart, so a kill in that write (or a full disk) cut them, and with
// -var start ${out}.data that was the state the run started from. A hard link to the old file
// tells the two apart: a rename leaves it as it was, a write in place changes it too.
TEST(InputScript, TheEndStateReplacesItsFileWholeNeverInPlace) {
  const std::string state = "-var measure 0 -var restartevery 5";
  LmpRun first = run_lmp("include SOURCE/inputs/chute.in\n", 1, tiny_chute_vars("s", state, "10"));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string s = first.dir + "/s";
  auto bytes = [](const std::string &path) {
    std::ifstream f(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  };
  for (const char *kind : {".data", ".restart"})
    ASSERT_EQ(link((s + kind).c_str(), (s + ".old" + kind).c_str()), 0) << kind;
  const std::string data_before = bytes(s + ".data"), restart_before = bytes(s + ".restart");
  // continued under its own name, on 2 ranks
  LmpRun again =
      run_lmp("include SOURCE/inputs/chute.in\n", 2,
              "-var start " + s + ".data -var h5mode overwrite " + tiny_chute_vars(s, state, "10"));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(again.output.find("WARNING: Shell command"), std::string::npos) << again.output;
  EXPECT_EQ(bytes(s + ".old.data"), data_before);
  EXPECT_EQ(bytes(s + ".old.restart"), restart_before);
  EXPECT_NE(bytes(s + ".data"), data_before);  // the new state, whole: a third run reads it
  EXPECT_NE(bytes(s + ".restart"), restart_before);
  std::ifstream part(s + ".data.part");
  EXPECT_FALSE(part.good());
  LmpRun third =
      run_lmp("include SOURCE/inputs/chute.in\n", 1,
              "-var restart " + s + ".restart " + tiny_chute_vars(s, state + " -var upto 1", "30"));
  EXPECT_EQ(third.exit_code, 0) << third.output;
}

// LAMMPS's own error->one ends in MPI_Abort without flushing (29 Sep 2021 built with exceptions):
// a blown-up run (-var dt 1e300) printed only Open MPI's "MPI_ABORT was invoked" to a pipe (and
// nothing to its log file). Its message now comes through both.
namespace {
// a failed run whose message reached both its output (a pipe) and its log file
void expect_said_through_pipe_and_log(const LmpRun &r, const std::string &message) {
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  std::ifstream log(r.dir + "/log.lammps");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(message), std::string::npos) << text;
}
}  // namespace

TEST(InputScript, LammpsOwnErrorOnOneRankIsSaidThroughAPipeAndTheLog) {
  LmpRun r =
      run_lmp("include SOURCE/inputs/chute.in\n", 1, tiny_chute_vars("t", "-var dt 1e300", "300"));
  expect_said_through_pipe_and_log(r, "Non-numeric atom coords");
}

// The same before fix chute/base exists: LAMMPS's read_restart of a missing file is an
// error->one, and through a pipe (and in the log) only Open MPI's "MPI_ABORT was invoked"
// remained of it; chute/numbers, chute.in's first plugin command, keeps the lines (session 27).
TEST(InputScript, AMissingRestartFileIsSaidThroughAPipeAndTheLog) {
  LmpRun r = run_lmp("include SOURCE/inputs/chute.in\n", 1,
                     tiny_chute_vars("t", "-var restart no_such.restart -var measure 0", "10"));
  expect_said_through_pipe_and_log(r, "Cannot open restart file no_such.restart");
}

// -var replicate is size-like: N x N copies of the state, bounded (10^8 grains, fix chute/base's
// bound on a fill) before LAMMPS's replicate allocates them. replicate 1000 of this 150-grain
// state is 1.5e8 grains: it ended in "Failed to reallocate" (here, under a 2 GB address-space
// limit that keeps a failing test from taking the machine's memory), its message lost in a pipe.
TEST(InputScript, AReplicateBeyondTheGrainBoundIsRefusedBeforeItIsMade) {
  LmpRun first = run_lmp("include SOURCE/inputs/chute.in\n", 1,
                         tiny_chute_vars("first", "-var measure 0", "10"));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string start = "-var start " + first.dir + "/first.data ";
  LmpRun big =
      run_lmp("include SOURCE/inputs/chute.in\n", 1,
              start + "-var replicate 1000 " + tiny_chute_vars("big", "-var measure 0", "10"),
              // (not under AddressSanitizer, whose shadow memory alone is beyond it)
              std::string(CHUTECORR_ASAN_RUNTIME).empty() ? "prlimit --as=2000000000" : "");
  EXPECT_NE(big.exit_code, 0);
  EXPECT_NE(big.output.find("ERROR: chute.in: replicate 1000 tiles"), std::string::npos)
      << big.output;
  EXPECT_NE(big.output.find("more than 10^8"), std::string::npos) << big.output;
  EXPECT_EQ(big.output.find("Replicating atoms"), std::string::npos) << big.output;
  // within the bound it tiles: 2 x 2 copies, four times the grains (on four times the area)
  LmpRun two = run_lmp("include SOURCE/inputs/chute.in\n", 1,
                       start + "-var replicate 2 " + tiny_chute_vars("two", "-var measure 0", "0"));
  ASSERT_EQ(two.exit_code, 0) << two.output;
  std::smatch read, tiled;
  ASSERT_TRUE(std::regex_search(first.output, read, std::regex("with (\\d+) atoms")))
      << first.output;
  ASSERT_TRUE(std::regex_search(two.output, tiled, std::regex("with (\\d+) atoms"))) << two.output;
  EXPECT_EQ(std::stol(tiled[1]), 4 * std::stol(read[1]));
}

// A prefix that looks like an option (-var out -1) was read by mv as one: the end state stayed
// as -1.data.part with a warning, exit 0 (the chute.in mutation probe, session 19).
TEST(InputScript, AnOutputPrefixLikeAnOptionStillGetsItsEndState) {
  LmpRun r = run_lmp("include SOURCE/inputs/chute.in\n", 1,
                     tiny_chute_vars("-1", "-var measure 0 -var restartevery 5", "10"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("WARNING: Shell command"), std::string::npos) << r.output;
  for (const char *kind : {"-1.data", "-1.restart"})
    EXPECT_TRUE(std::ifstream(r.dir + "/" + kind).good()) << kind;
  for (const char *kind : {"-1.data.part", "-1.restart.part"})
    EXPECT_FALSE(std::ifstream(r.dir + "/" + kind).good()) << kind;
}

// No silent data loss: a second run with the same -var out refuses to replace the run file (and
// names the variable that would allow it), and leaves the first file as it was.
TEST(InputScript, ChuteInNeverReplacesARunFileUnasked) {
  LmpRun first = run_lmp("include SOURCE/inputs/chute.in\n", 1, tiny_chute_vars("t"));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string out = first.dir + "/t";
  const auto before = chutecorr::read_run_file(out + ".h5");
  LmpRun again = run_lmp("include SOURCE/inputs/chute.in\n", 1, tiny_chute_vars(out));
  expect_lammps_error(again, "exists");
  const auto after = chutecorr::read_run_file(out + ".h5");
  ASSERT_EQ(after.blocks.size(), before.blocks.size());
  EXPECT_EQ(after.total().corr_numerator, before.total().corr_numerator);
  // asked to: -var h5mode overwrite replaces it
  LmpRun asked = run_lmp("include SOURCE/inputs/chute.in\n", 1,
                         tiny_chute_vars(out, "-var h5mode overwrite -var seed 777"));
  ASSERT_EQ(asked.exit_code, 0) << asked.output;
  EXPECT_NE(chutecorr::read_run_file(out + ".h5").total().corr_numerator,
            before.total().corr_numerator);
}

// A -var restart continuation appends its blocks to the same run file; the earlier blocks stay
// exactly as they were.
TEST(InputScript, RestartContinuationAppendsToTheRunFile) {
  LmpRun first = run_lmp("include SOURCE/inputs/chute.in\n", 1,
                         tiny_chute_vars("t", "-var restartevery 1000"));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string out = first.dir + "/t";
  const auto before = chutecorr::read_run_file(out + ".h5");
  ASSERT_EQ(before.blocks.size(), 5u);
  LmpRun next = run_lmp("include SOURCE/inputs/chute.in\n", 1,
                        tiny_chute_vars(out, "-var restart " + out + ".restart"));
  ASSERT_EQ(next.exit_code, 0) << next.output;
  const auto after = chutecorr::read_run_file(out + ".h5");
  ASSERT_EQ(after.blocks.size(), 10u);
  for (size_t b = 0; b < before.blocks.size(); ++b) {
    EXPECT_EQ(after.blocks[b].step_first, before.blocks[b].step_first);
    EXPECT_EQ(after.blocks[b].corr_numerator, before.blocks[b].corr_numerator);
    EXPECT_EQ(after.blocks[b].layer_u2, before.blocks[b].layer_u2);
  }
  // the continuation's blocks follow on in time
  EXPECT_EQ(after.blocks[5].step_first, before.blocks[4].step_last + 10);
}

// The recovery path after a kill: going on from the older of the two restart files. Its blocks
// were appended after those the file already held for the same steps (2010 .. 2810 twice in the
// step list), exit 0. Now append refuses it, naming both steps and mode rewind, and leaves the
// file as it was; -var h5mode rewind drops the blocks after the restart's step and goes on.
TEST(InputScript, AContinuationFromAnOlderRestartFileIsRefusedOrRewound) {
  LmpRun first = run_lmp("include SOURCE/inputs/chute.in\n", 1,
                         tiny_chute_vars("t", "-var restartevery 1000", "3000"));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string out = first.dir + "/t";
  const auto before = chutecorr::read_run_file(out + ".h5");
  ASSERT_EQ(before.blocks.size(), 15u);
  ASSERT_EQ(before.blocks.back().step_last, 3000);
  // restart 1000 t.restart.a t.restart.b: a at 1000 and 3000, b at 2000
  const std::string older = "-var restart " + out + ".restart.b";
  LmpRun refused = run_lmp("include SOURCE/inputs/chute.in\n", 1, tiny_chute_vars(out, older));
  expect_lammps_error(refused, "holds blocks up to step 3000, but this run goes on from step 2000");
  expect_lammps_error(refused, "mode rewind");
  const auto kept = chutecorr::read_run_file(out + ".h5");
  ASSERT_EQ(kept.blocks.size(), 15u);
  EXPECT_EQ(kept.total().corr_numerator, before.total().corr_numerator);
  LmpRun rewound = run_lmp("include SOURCE/inputs/chute.in\n", 1,
                           tiny_chute_vars(out, older + " -var h5mode rewind"));
  ASSERT_EQ(rewound.exit_code, 0) << rewound.output;
  EXPECT_NE(rewound.output.find("the 5 blocks of"), std::string::npos) << rewound.output;
  const auto after = chutecorr::read_run_file(out + ".h5");
  ASSERT_EQ(after.blocks.size(), 15u);  // 10 kept (to step 2000), 5 from 2010 to 3000
  for (size_t b = 0; b < 10; ++b)
    EXPECT_EQ(after.blocks[b].corr_numerator, before.blocks[b].corr_numerator) << b;
  for (size_t b = 1; b < after.blocks.size(); ++b)
    EXPECT_EQ(after.blocks[b].step_first, after.blocks[b - 1].step_last + 10) << b;
  EXPECT_EQ(after.blocks.back().step_last, 3000);
}

namespace {
// A 6 d x 6 d pile of 60 grains on fix chute/base, measured into run.h5 (a block every 5
// samples); `grains` come after the fill, before the flow group is made, `fixes` after the
// integrator.
std::string small_measured_scene(const std::string &grains = "", const std::string &fixes = "") {
  return chute_preamble(6, 6, 12) + "fix s all chute/base 25 btype 2 seed 3 fill 60\n" + grains +
         "group flow type 1\n"
         "pair_style gran/hertz/history 4.0e5 NULL 100.0 0.0 0.5 0\n"
         "pair_coeff * *\nneigh_modify exclude type 2 2\ntimestep 1e-4\n"
         "fix i flow nve/sphere\n" +
         fixes +
         "compute L flow chute/layer every 10 lags 10 bulk 2 0.5\n"
         "compute C flow chute/corr L\n"
         "fix H flow chute/h5 10 5 run.h5 corr C\n";
}

// A run that ended well but saw something wrong with its pile is flagged three times: LAMMPS's
// warning, the run file's attribute (at least one grain), and fitcorr fit's warning.
void expect_flagged(const LmpRun &r, const std::string &warning, const std::string &attribute,
                    const std::string &fitcorr_warning) {
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(warning), std::string::npos) << r.output;
  EXPECT_GE(chutecorr::read_run_file(r.dir + "/run.h5").meta.number(attribute), 1);
  const std::string out = r.dir + "/fit.txt";
  const std::string cmd =
      std::string(CHUTECORR_FITCORR) + " fit " + r.dir + "/run.h5 > " + out + " 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream f(out);
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(fitcorr_warning), std::string::npos) << text;
}
}  // namespace

// A leaking base (a grain below the lowest base grain) is flagged: a warning, the run file's
// grains_below_base_max, and fitcorr's warning.
TEST(InputScript, ALeakingBaseIsFlaggedInTheRunFileAndByFitcorr) {
  LmpRun r = run_lmp(small_measured_scene("create_atoms 1 single 3.0 3.0 -2.5\n",  // under the base
                                          "fix s2 all setforce NULL NULL NULL\n") +
                         "run 2000\n",
                     1);
  expect_flagged(r, "below the lowest base grain", "grains_below_base_max",
                 "below the base during the run");
}

// A grain thrown above the profiles' top (the box top when fix chute/h5 was defined) is in no
// profile bin: it was left out without a word. Now a warning, the run file's
// grains_above_profiles_max, and fitcorr's warning; a run without one records 0.
TEST(InputScript, GrainsAboveTheProfilesAreFlaggedInTheRunFileAndByFitcorr) {
  const std::string scene = small_measured_scene();
  // one grain at z = 8, thrown up at 50 sqrt(g d) through the fill's falling grains: it, or one
  // it knocks up, passes the top (z = 12) within the run. Blocks of 1000 samples: the file's only
  // block is the partial one written at the end, whose attributes were those of the file's start
  std::string partial = scene;
  partial.replace(partial.find("10 5 run.h5"), 11, "10 1000 run.h5");
  LmpRun r = run_lmp(partial +
                         "group old type 1 2\ncreate_atoms 1 single 3.0 3.0 8.0\n"
                         "group thrown subtract all old\n"
                         "set group thrown density 1.90985931710274\n"
                         "velocity thrown set 0 0 50\ngroup flow type 1\nrun 2000\n",
                     1);
  expect_flagged(r, "grains above the profiles' top at step", "grains_above_profiles_max",
                 "above the profiles' top");
  LmpRun calm = run_lmp(scene + "run 200\n", 1);
  ASSERT_EQ(calm.exit_code, 0) << calm.output;
  EXPECT_EQ(chutecorr::read_run_file(calm.dir + "/run.h5").meta.number("grains_above_profiles_max"),
            0);
}

// The crash: 2 ranks, grains migrating with a long history (many lags), a surface layer
// and several bulk layers at once. Before maxexchange was declared this aborted in
// CommBrick::exchange ("realloc(): invalid next size") or silently corrupted memory.
TEST(Migration, TwoRanksWithManyLagsSurfaceAndBulkLayers) {
  // the command on a tiny scene: chute.in with a surface layer and bench/zscan.inc's four
  // bulk layers, lags up to 1000 steps with 40 snapshots each (hundreds of values per grain)
  LmpRun r =
      run_lmp("include SOURCE/inputs/chute.in\nprint \"RESULT natoms $(atoms)\"\n", 2,
              tiny_chute_vars("t",
                              std::string("-var surface 1 -var surfacelags \"10 100 1000\" ") +
                                  "-var nsurface 40 -var extra " CHUTECORR_SOURCE_DIR
                                  "/bench/zscan.inc -var zscan \"1.5 2.0 2.5 3.0\" "
                                  "-var zlags \"10 20 50 100 200 500 1000\" -var bagnold 6",
                              "20000"));
  ASSERT_FALSE(r.crashed()) << r.output;
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.result("natoms"), 150);
  for (int k = 1; k <= 4; ++k) {
    auto rf = chutecorr::read_run_file(r.dir + "/t.z" + std::to_string(k) + ".h5");
    EXPECT_EQ(rf.blocks.size(), 100u);  // 20000 steps / (10 x 20)
  }
  EXPECT_EQ(chutecorr::read_run_file(r.dir + "/t.surface.h5").blocks.size(), 100u);
}
