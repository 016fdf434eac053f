// h_stop brackets from bench/hstop_driver.sh's results (issue #16, item 6), against brackets
// worked out by hand for the committed 25-degree runs and for made-up edge cases.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "hstop.h"

using namespace fitcorr;

namespace {

const char *kHeader = "base\th\tgrains\tsteps\ttau\tvx_end\tflow_state\tverdict\toutcome\n";

std::string write(const std::string &name, const std::string &rows) {
  std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << kHeader << rows;
  return path;
}

// read_pile_outcomes' message for these files ("" if it read them)
std::string refusal(const std::vector<std::string> &paths) {
  try {
    read_pile_outcomes(paths);
  } catch (const std::runtime_error &e) {
    return e.what();
  }
  return "";
}

PileOutcome pile(const std::string &base, double h, const std::string &outcome) {
  PileOutcome p;
  p.base = base;
  p.h = h;
  p.outcome = outcome;
  return p;
}

}  // namespace

TEST(Hstop, ALaterFileReplacesAPileAndTheBracketFollows) {
  // the 25-degree runs as committed: 200 tau0 first, then 3 d and 4 d continued
  auto first = write("first.tsv",
                     "authors\t4\t909\t1470000\t147\t0.30\t2\t1\tflows\n"
                     "generated\t4\t909\t2000000\t200\t0.18\t2\t2\tundecided\n"
                     "authors\t3\t682\t730000\t73\t0.20\t3\t1\tflows\n"
                     "generated\t3\t682\t980000\t98\t0.096\t1\t1\tflows\n");
  auto later = write("later.tsv",
                     "authors\t3\t682\t8000000\t873\t0.16\t2\t0\tundecided\n"
                     "generated\t3\t682\t580000\t156\t0.0096\t4\t0\tstopped\n"
                     "generated\t4\t909\t4610000\t661\t0.16\t3\t1\tflows\n");
  auto piles = read_pile_outcomes({first, later});
  ASSERT_EQ(piles.size(), 4u);
  auto b = hstop_brackets(piles);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].base, "authors");
  EXPECT_TRUE(std::isnan(b[0].stopped_max));
  EXPECT_EQ(b[0].flows_min, 4);
  EXPECT_EQ(b[0].undecided, std::vector<double>{3});
  EXPECT_EQ(b[0].text(), "h_stop <= 4");
  EXPECT_EQ(b[1].stopped_max, 3);
  EXPECT_EQ(b[1].flows_min, 4);
  EXPECT_TRUE(b[1].undecided.empty());
  EXPECT_EQ(b[1].text(), "3 < h_stop <= 4");
  // the first file alone: the 3 d pile of ours still flowed at 98 tau0
  auto early = hstop_brackets(read_pile_outcomes({first}));
  EXPECT_EQ(early[1].text(), "h_stop <= 3");
}

TEST(Hstop, EdgeCasesOfTheBracket) {
  EXPECT_EQ(hstop_brackets({pile("a", 5, "stopped"), pile("a", 3, "stopped")})[0].text(),
            "h_stop > 5");
  EXPECT_EQ(hstop_brackets({pile("a", 5, "undecided")})[0].text(), "no bracket");
  auto odd = hstop_brackets({pile("a", 6, "stopped"), pile("a", 4, "flows")})[0];
  EXPECT_FALSE(odd.consistent);  // a thicker pile stopped where a thinner one flows
  EXPECT_NE(odd.text().find("inconsistent"), std::string::npos);
  EXPECT_EQ(paper_hstop(25), 5.0);
  EXPECT_EQ(paper_hstop(20.5), 19.6);
  EXPECT_TRUE(std::isnan(paper_hstop(24)));
}

TEST(Hstop, BadFilesNameTheFileAndLine) {
  auto bad = write("bad.tsv", "authors\t4\t909\t1\t1\t0.3\t2\t1\tflows\nauthors\tx\n");
  EXPECT_NE(refusal({bad}).find("bad.tsv: line 3"), std::string::npos) << refusal({bad});
  auto other = write("other.tsv", "authors\t4\t909\t1\t1\t0.3\t2\t1\tmaybe\n");
  EXPECT_THROW(read_pile_outcomes({other}), std::runtime_error);
  std::string foreign = ::testing::TempDir() + "foreign.tsv";
  std::ofstream(foreign) << "step\tvx\n1\t2\n";
  EXPECT_THROW(read_pile_outcomes({foreign}), std::runtime_error);
  EXPECT_THROW(read_pile_outcomes({::testing::TempDir() + "missing.tsv"}), std::runtime_error);
}

TEST(Hstop, ARowWhoseOutcomeContradictsItsColumnsOrThatHasMoreIsRefused) {
  // flow state 4 is the driver's "stopped", whatever the row says; verdict 1 without it "flows"
  auto edited = write("edited.tsv", "authors\t8\t1818\t1\t399\t0.5\t4\t0\tflows\n");
  EXPECT_NE(refusal({edited}).find("edited.tsv: line 2 says flows, but its flow_state 4 and "
                                   "verdict 0 make it stopped"),
            std::string::npos)
      << refusal({edited});
  auto undecided = write("undecided.tsv", "authors\t8\t1818\t1\t399\t0.5\t2\t2\tflows\n");
  EXPECT_THROW(read_pile_outcomes({undecided}), std::runtime_error);
  auto longer = write("longer.tsv", "authors\t8\t1818\t1\t399\t0.5\t1\t1\tflows\t7\n");
  EXPECT_THROW(read_pile_outcomes({longer}), std::runtime_error);
  auto none = write("none.tsv", "");
  EXPECT_NE(refusal({none}).find("no pile in"), std::string::npos) << refusal({none});
}

TEST(Hstop, TheAngleComesFromTheDriversFileNamesAndMustAgreeWithTheta) {
  EXPECT_EQ(driver_file_theta("bench/results/t25.tsv"), 25);
  EXPECT_EQ(driver_file_theta("/x/t20.5_continued.tsv"), 20.5);
  EXPECT_EQ(driver_file_theta("t23_gammat25.tsv"), 23);
  EXPECT_TRUE(std::isnan(driver_file_theta("hstop_driver_t25.tsv")));  // archived: no angle read
  EXPECT_TRUE(std::isnan(driver_file_theta("piles.tsv")));
  EXPECT_EQ(hstop_theta({"a/t23.tsv", "a/t23_continued.tsv"}, NAN), 23);
  EXPECT_EQ(hstop_theta({"a/t23.tsv"}, 23), 23);
  EXPECT_EQ(hstop_theta({"piles.tsv"}, 21), 21);
  EXPECT_TRUE(std::isnan(hstop_theta({"piles.tsv"}, NAN)));
  EXPECT_THROW(hstop_theta({"a/t23.tsv"}, 17), std::invalid_argument);
  EXPECT_THROW(hstop_theta({"a/t23.tsv", "a/t25.tsv"}, NAN), std::invalid_argument);
}
