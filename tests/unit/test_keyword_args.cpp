// The argument helper and the models' keyword parsers, without LAMMPS: values read, bounds
// enforced, and every error naming its keyword.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "base_file.h"
#include "block.h"
#include "breathing.h"
#include "correlation.h"
#include "keyword_args.h"
#include "layer.h"
#include "number_word.h"
#include "packing.h"
#include "profile.h"
#include "stationarity.h"
#include "steady_state.h"

using namespace chutecorr;

namespace {
// Owns the argument strings of one command line.
struct Line {
  std::vector<std::string> words;
  std::vector<char *> argv;
  explicit Line(std::vector<std::string> w) : words(std::move(w)) {
    for (auto &s : words) argv.push_back(&s[0]);
  }
  KeywordArgs args() { return KeywordArgs(static_cast<int>(argv.size()), argv.data(), 0); }
};

std::string error_of(std::vector<std::string> words, bool (*parse)(KeywordArgs &)) {
  Line line(std::move(words));
  KeywordArgs a = line.args();
  try {
    while (a.next())
      if (!parse(a)) a.unknown();
  } catch (const ArgumentError &e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(KeywordArgs, WalksKeywordsAndTheirValues) {
  Line line({"dr", "0.5", "frames", "yes", "method", "fft"});
  KeywordArgs a = line.args();
  ASSERT_TRUE(a.next());
  EXPECT_FALSE(a.is("nr", 1));
  ASSERT_TRUE(a.is("dr", 1));
  EXPECT_EQ(a.number(1), 0.5);
  ASSERT_TRUE(a.next());
  ASSERT_TRUE(a.is("frames", 1));
  EXPECT_TRUE(a.yes_no(1));
  ASSERT_TRUE(a.next());
  ASSERT_TRUE(a.is("method", 1));
  EXPECT_EQ(a.choice(1, {"auto", "direct", "fft"}), 2);
  EXPECT_FALSE(a.next());
}

TEST(KeywordArgs, ErrorsNameTheKeyword) {
  auto error = [](std::vector<std::string> w, int n, int what) -> std::string {
    Line line(std::move(w));
    KeywordArgs a = line.args();
    try {
      a.next();
      a.is(a.keyword(), n);
      if (what == 0) a.number(1);
      if (what == 1) a.integer(1);
      if (what == 2) a.choice(1, {"yes", "no"});
      if (what == 3) a.unknown();
    } catch (const ArgumentError &e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error({"dr"}, 1, 0), "keyword dr needs 1 value(s)");
  EXPECT_EQ(error({"dr", "abc"}, 1, 0), "dr: Expected floating point parameter instead of 'abc'");
  EXPECT_EQ(error({"dr", "1.5x"}, 1, 0), "dr: Expected floating point parameter instead of '1.5x'");
  EXPECT_EQ(error({"dr", "nan"}, 1, 0), "dr: Expected floating point parameter instead of 'nan'");
  EXPECT_EQ(error({"dr", "-inf"}, 1, 0), "dr: Expected floating point parameter instead of '-inf'");
  EXPECT_EQ(error({"dr", "1e999"}, 1, 0),
            "dr: Expected floating point parameter instead of '1e999'");
  EXPECT_EQ(error({"nr", "2.5"}, 1, 1), "nr: Expected integer parameter instead of '2.5'");
  EXPECT_EQ(error({"nr", "99999999999999999999"}, 1, 1),
            "nr: 99999999999999999999 is out of range");
  EXPECT_EQ(error({"frames", "maybe"}, 1, 2), "frames must be yes or no, got maybe");
  EXPECT_EQ(error({"colour", "red"}, 1, 3), "unknown keyword colour");
  EXPECT_EQ(error({"", "red"}, 1, 3), "an empty word ('') where a keyword belongs");
}

// In a unit style other than lj, whose d = m = g = 1 the defaults are in, those keywords must be
// given: each entry by any one of its keywords, the error naming the entries not given.
// command chute/numbers' test of a script variable: what LAMMPS's formulas read as arithmetic of
// finite numbers passes, every word (LAMMPS would take it for a thermo keyword) and every number
// beyond a double's range (LAMMPS: inf, without a word) is refused with its reason.
TEST(NumberWord, ScriptVariablesMustBeArithmeticOfFiniteNumbers) {
  for (const char *good : {"20", "-5", "1.0e-4", ".5", "2*10", "(1e-4)/2", " 25 ", "1e308",
                           "2^3", "0", "-0.0", "1E-5"})
    EXPECT_EQ(why_not_arithmetic(good), "") << good;
  for (const char *bad : {"nan", "NaN", "inf", "-inf", "x", "20x", "2e", "PI", "h", "0x10",
                          "0x1p3", "1,5", "20 d", "v_h"})
    EXPECT_NE(why_not_arithmetic(bad).find("not a number"), std::string::npos) << bad;
  EXPECT_EQ(why_not_arithmetic("1e400"), "1e400 is beyond the range of a double");
  EXPECT_EQ(why_not_arithmetic("-1e400"), "1e400 is beyond the range of a double");
  EXPECT_EQ(why_not_arithmetic(""), "empty, not a number");
  EXPECT_EQ(why_not_arithmetic("  "), "empty, not a number");
  EXPECT_NE(why_not_arithmetic("()"), "");  // no number at all
}

TEST(KeywordArgs, UnitsOtherThanLjNeedTheKeywordsOfLengthAndMass) {
  auto walked = [](Line &line) {
    KeywordArgs a = line.args();
    while (a.next())
      if (!a.is("bulk", 2) && !a.is("surface", 1) && !a.is("dr", 1)) a.unknown();
    return a;
  };
  Line some({"surface", "400", "dr", "0.25"});
  const KeywordArgs a = walked(some);
  EXPECT_NO_THROW(a.require_unless_lj("lj", {{"width"}}));
  EXPECT_NO_THROW(a.require_unless_lj("si", {{"bulk", "surface"}, {"dr"}}));
  try {
    a.require_unless_lj("si", {{"bulk", "surface"}, {"width"}, {"g"}});
    FAIL() << "no error";
  } catch (const ArgumentError &e) {
    EXPECT_EQ(std::string(e.what()),
              "in units si give width, g (the defaults are in the paper's d = m = g = 1 of units "
              "lj)");
  }
  Line none({});
  EXPECT_THROW(walked(none).require_unless_lj("metal", {{"bulk", "surface"}}), ArgumentError);
}

TEST(KeywordParsers, LayerSpecReadsBulkAndSurface) {
  Line line({"bulk", "11.5", "0.5", "surface", "400"});
  KeywordArgs a = line.args();
  LayerSpec s;
  ASSERT_TRUE(a.next());
  ASSERT_TRUE(s.parse_keyword(a));
  EXPECT_EQ(s.kind, LayerSpec::Kind::bulk);
  EXPECT_EQ(s.zcenter, 11.5);
  EXPECT_EQ(s.half, 0.5);
  ASSERT_TRUE(a.next());
  ASSERT_TRUE(s.parse_keyword(a));
  EXPECT_EQ(s.kind, LayerSpec::Kind::surface);
  EXPECT_EQ(s.surface_count, 400);
  auto layer = [](KeywordArgs &k) {
    LayerSpec l;
    return l.parse_keyword(k);
  };
  EXPECT_NE(error_of({"bulk", "3", "0"}, layer).find("half-width must be positive"),
            std::string::npos);
  EXPECT_EQ(error_of({"surface", "-4"}, layer), "surface count must be positive");
}

TEST(KeywordParsers, CorrelationRequestSettlesTheGridFromTheBox) {
  const PeriodicPlane plane{0, 0, 20, 10};
  Line line({"components", "yy,xx", "dr", "0.5", "width", "0.3"});
  KeywordArgs a = line.args();
  CorrelationRequest r;
  while (a.next()) ASSERT_TRUE(r.parse_keyword(a));
  CorrelationSpec s = r.finish(plane);
  EXPECT_EQ(s.components.size(), 2u);
  EXPECT_EQ(s.nr, 11);  // 0 .. 5 (half the shorter edge) in steps of 0.5
  EXPECT_EQ(s.width, 0.3);
  CorrelationRequest both;
  both.rmax = 2;
  both.nr = 5;
  EXPECT_THROW(both.finish(plane), ArgumentError);
  CorrelationRequest far;
  far.rmax = 5.5;
  try {
    far.finish(plane);
    FAIL();
  } catch (const ArgumentError &e) {
    EXPECT_EQ(std::string(e.what()), "rmax 5.5 exceeds half the box (5)");
  }
  CorrelationRequest fine;
  fine.spec.dr = 1e-12;  // 5e12 points: refused before the int cast and any allocation
  try {
    fine.finish(plane);
    FAIL();
  } catch (const ArgumentError &e) {
    EXPECT_NE(std::string(e.what()).find("more than 1000000"), std::string::npos) << e.what();
  }
  CorrelationRequest coarse;
  coarse.spec.dr = 6;  // beyond the default rmax, half the box: r = 0 alone
  try {
    coarse.finish(plane);
    FAIL();
  } catch (const ArgumentError &e) {
    EXPECT_EQ(std::string(e.what()),
              "dr 6 exceeds half the box, the default rmax, 5: the r grid would hold r = 0 alone");
  }
  coarse.spec.dr = 5;  // r = 0 and 5
  EXPECT_EQ(coarse.finish(plane).nr, 2);
  coarse.spec.dr = 6;
  coarse.rmax = 0;  // r = 0 alone, asked for
  EXPECT_EQ(coarse.finish(plane).nr, 1);
  auto corr = [](KeywordArgs &k) {
    CorrelationRequest c;
    return c.parse_keyword(k);
  };
  EXPECT_EQ(error_of({"dr", "-1"}, corr), "dr must be positive, got -1");
  EXPECT_EQ(error_of({"nr", "0"}, corr), "nr must be at least 1");
  EXPECT_EQ(error_of({"nr", "5000000"}, corr), "the r grid has 5000000 points, more than 1000000");
  EXPECT_EQ(error_of({"tol", "0.5"}, corr), "tol must be in (0, 1e-3)");
}

TEST(KeywordParsers, SceneModelsReadTheirKeywords) {
  Line line({"bfile",      "data.chute", "2",      "btile",     "20",    "10",
             "bthick",     "1.5",        "fill",   "9089",      "count", "all",
             "bagnold",    "3",          "steady", "500",       "40",    "0.05",
             "stationary", "2e6",        "0.02",   "breathing", "0",     "5",
             "hist",       "30",         "4",      "profile",   "none"});
  KeywordArgs a = line.args();
  BaseFileOptions file;
  GeneratedBaseOptions generated;
  FillOptions fill;
  SteadyStateOptions steady;
  StationarityOptions stationary;
  BreathingOptions breathing;
  HistogramSpec hist;
  ProfileGrid profile;
  while (a.next())
    ASSERT_TRUE(file.parse_keyword(a) || generated.parse_keyword(a) || fill.parse_keyword(a) ||
                steady.parse_keyword(a) || stationary.parse_keyword(a) ||
                breathing.parse_keyword(a) || hist.parse_keyword(a) || profile.parse_keyword(a))
        << a.keyword();
  EXPECT_EQ(file.path, "data.chute");
  EXPECT_EQ(file.type, 2);
  EXPECT_EQ(file.tile_ly, 10);
  EXPECT_EQ(generated.thickness, 1.5);
  EXPECT_TRUE(generated.any_given());
  EXPECT_EQ(fill.count, 9089);
  EXPECT_TRUE(fill.counts_base);
  EXPECT_EQ(fill.bagnold, 3);
  EXPECT_EQ(steady.every, 500);
  EXPECT_EQ(steady.window, 40);
  EXPECT_EQ(stationary.window, 2e6);
  EXPECT_EQ(breathing.window, 0);
  EXPECT_EQ(hist.bins, 30);
  EXPECT_EQ(profile.bin, 0);
  generated.resolve(2.0);
  EXPECT_EQ(generated.diameter, 2.0);
  EXPECT_EQ(generated.coverage, 0.25);
  EXPECT_DOUBLE_EQ(generated.probe, 1.8);
}

TEST(KeywordParsers, SceneModelsRefuseBadValues) {
  auto scene = [](KeywordArgs &k) {
    BaseFileOptions f;
    GeneratedBaseOptions g;
    FillOptions fill;
    SteadyStateOptions s;
    StationarityOptions st;
    BreathingOptions b;
    HistogramSpec h;
    ProfileGrid p;
    return f.parse_keyword(k) || g.parse_keyword(k) || fill.parse_keyword(k) ||
           s.parse_keyword(k) || st.parse_keyword(k) || b.parse_keyword(k) || h.parse_keyword(k) ||
           p.parse_keyword(k);
  };
  EXPECT_EQ(error_of({"btile", "20", "0"}, scene),
            "btile needs two positive lengths (or 0 0), got 20 0");
  EXPECT_EQ(error_of({"bfile", "x.data", "0"}, scene),
            "bfile type must be a positive atom type, got 0");
  EXPECT_EQ(error_of({"bcover", "0"}, scene), "bcover must be positive and finite, got 0");
  EXPECT_EQ(error_of({"fill", "1000000000"}, scene),
            "fill must be in 0..100000000, got 1000000000");
  EXPECT_EQ(error_of({"count", "base"}, scene), "count must be flowing or all, got base");
  EXPECT_EQ(error_of({"packing", "0.8"}, scene), "packing must be in (0, 0.75), got 0.8");
  EXPECT_NE(error_of({"steady", "1000", "1", "0.02"}, scene).find("steady needs"),
            std::string::npos);
  EXPECT_NE(error_of({"stationary", "1e6", "1.5"}, scene).find("stationary needs"),
            std::string::npos);
  EXPECT_NE(error_of({"breathing", "16", "20"}, scene).find("breathing needs"), std::string::npos);
  EXPECT_NE(error_of({"hist", "200000", "5"}, scene).find("hist needs 0..100000 bins"),
            std::string::npos);
  EXPECT_NE(error_of({"profile", "1e-5"}, scene).find("profile bin must be at least 0.001"),
            std::string::npos);
  FillOptions both;
  both.count = 100;
  both.height = 20;
  EXPECT_THROW(both.resolve(400, 0.52), ArgumentError);
  FillOptions huge;
  huge.height = 1e9;
  EXPECT_THROW(huge.resolve(400, 0.52), ArgumentError);
  FillOptions h20;
  h20.height = 20;
  h20.resolve(400, M_PI / 6);
  EXPECT_EQ(h20.count, std::llround(20 * 400 * 0.595 / (M_PI / 6)));
}
