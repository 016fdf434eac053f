// Damaged restart files (session 22): LAMMPS hands a fix's restart() the bytes of its record but
// not their number, so the record's own count word decided how far fix chute/base and the lag
// history read. A count of 1e12 was a segmentation fault, NaN or -1 an abort, 2000 a read of
// whatever lay beyond the record. The records are now sealed (core/restart_record.h): each case
// damages one value of a record written by this build and reads the file back; it must end in
// an ERROR naming the record, never a signal.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "lmp_runner.h"

namespace {

const std::string kSceneArgs =
    "25 btype 2 seed 4242 fill 120 steady 100 8 0.02 stationary 2500 0.01";
const std::string kLayerLine = "compute L flow chute/layer lags 10 30 every 10 bulk 3 1\n";
std::string rest_of_scene() {
  return "pair_style gran/hertz/history 4.0e5 NULL 100.0 0.0 0.5 0\npair_coeff * *\n"
         "neigh_modify exclude type 2 2\ntimestep 1.0e-4\nfix integrate flow nve/sphere\n";
}

// One restart file for every case, written by this build's plugin.
const LmpRun &written() {
  static const LmpRun run = run_lmp(
      chute_preamble(8, 8, 16) + "group flow type 1\n" + "fix scene flow chute/base " + kSceneArgs +
      "\n" + rest_of_scene() + kLayerLine + "run 3000\n" + "write_restart s.restart\n");
  return run;
}

std::string slurp(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// the byte offset of the first double of a global fix record: after the style's name and the
// record's size (Modify::write_restart: id, style, size, bytes)
size_t record_at(const std::string &file, const std::string &style) {
  const size_t at = file.find(style + '\0');
  return at == std::string::npos ? at : at + style.size() + 1 + sizeof(int);
}

double value(const std::string &file, size_t at, int k) {
  double v;
  std::memcpy(&v, file.data() + at + 8 * k, sizeof v);
  return v;
}

void set_value(std::string &file, size_t at, int k, double v) {
  std::memcpy(&file[at + 8 * k], &v, sizeof v);
}

struct Damage {
  const char *name;
  const char *style;         // whose record: chute/base or chute/history
  std::vector<int> indices;  // the values changed, each to `to`, or to itself + 1
  double to;
  const char *message;
  bool plus_one = false;
};
void PrintTo(const Damage &d, std::ostream *os) {
  *os << d.name;
}

LmpRun read_back(const std::string &restart) {
  return run_lmp("plugin load PLUGIN\nread_restart " + restart + "\ngroup flow type 1\n" +
                     "fix scene flow chute/base " + kSceneArgs + "\n" + rest_of_scene() +
                     kLayerLine + "run 100\n",
                 1, "", "timeout -s KILL 120");
}

}  // namespace

class RestartHostileInput : public ::testing::TestWithParam<Damage> {};

TEST_P(RestartHostileInput, ADamagedRecordEndsInAnErrorNamingIt) {
  const LmpRun &w = written();
  ASSERT_EQ(w.exit_code, 0) << w.output;
  std::string file = slurp(w.dir + "/s.restart");
  const size_t at = record_at(file, GetParam().style);
  ASSERT_NE(at, std::string::npos);
  for (int k : GetParam().indices) {
    const double to = GetParam().plus_one ? value(file, at, k) + 1 : GetParam().to;
    set_value(file, at, k, to);
  }
  const std::string damaged = w.dir + "/" + GetParam().name + ".restart";
  std::ofstream(damaged, std::ios::binary) << file;
  expect_lammps_error(read_back(damaged), GetParam().message);
}

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

INSTANTIATE_TEST_SUITE_P(
    DamagedRestart, RestartHostileInput,
    ::testing::Values(
        // values 0 and 2 of a sealed record are its count of values, 1 its mark
        Damage{"BaseCountHuge",
               "chute/base",
               {0},
               1e12,
               "Fix chute/base: the restart file's record of this fix is damaged: its count of "
               "values is not repeated"},
        Damage{"BaseCountNegative", "chute/base", {0}, -1, "its count of values is not repeated"},
        Damage{"BaseBothCountsHuge",
               "chute/base",
               {0, 2},
               1e12,
               "record of this fix is damaged: its count of values, 1000000000000, is not a "
               "whole number from 4 to"},
        Damage{"BaseBothCountsNaN",
               "chute/base",
               {0, 2},
               kNaN,
               "record of this fix is damaged: its count of values is not repeated (nan and nan)"},
        // (the window, 3000 steps sampled every 100: 26 samples and the scene)
        Damage{"BaseASampleChanged",
               "chute/base",
               {5},
               0,
               "record of this fix is damaged: its 110 values do not match their checksum",
               true},
        Damage{"HistoryCountHuge",
               "chute/history",
               {0},
               1e12,
               "Compute chute/layer: the restart file's record of its lag history is damaged: "
               "its count of values is not repeated"},
        Damage{"HistoryAStampChanged",
               "chute/history",
               {8},
               0,
               "record of its lag history is damaged: its 14 values do not match their "
               "checksum",
               true}),
    [](const ::testing::TestParamInfo<Damage> &info) { return std::string(info.param.name); });

// A record without the seal's mark is of an older chutecorr: read no further than its head, the
// verdict and the lag history start afresh with a warning, and the run goes on.
TEST(RestartHostileInputOlder, ARecordWithoutTheSealIsOfAnOlderLayoutAndStartsAfresh) {
  const LmpRun &w = written();
  ASSERT_EQ(w.exit_code, 0) << w.output;
  std::string file = slurp(w.dir + "/s.restart");
  set_value(file, record_at(file, "chute/base"), 1, 3e6);    // a window, where the mark was
  set_value(file, record_at(file, "chute/history"), 1, 10);  // an every, likewise
  const std::string older = w.dir + "/older.restart";
  std::ofstream(older, std::ios::binary) << file;
  const LmpRun r = read_back(older);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("record of this fix is from an older chutecorr: its stationarity "
                          "verdict starts afresh"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("lag history is from an older chutecorr; snapshots start anew"),
            std::string::npos)
      << r.output;
}
