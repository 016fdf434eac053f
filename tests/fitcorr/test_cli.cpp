// fitcorr as a user runs it: every output format parses, bad files end in a message and a
// non-zero exit, and nothing half-written is left.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "runfile.h"
#include "synthetic_run.h"

namespace {

struct Result {
  int code;
  std::string out, err;
};

// fitcorr with `args`; `wrapper` goes before it (a timeout: a hang is a failure, exit 137)
Result run(const std::string &args, const std::string &wrapper = "") {
  std::string errfile = ::testing::TempDir() + "fitcorr-err-" + std::to_string(getpid());
  std::string cmd = wrapper + std::string(FITCORR) + " " + args + " 2>" + errfile;
  FILE *p = popen(cmd.c_str(), "r");
  Result r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  std::ifstream e(errfile);
  std::stringstream ss;
  ss << e.rdbuf();
  r.err = ss.str();
  std::remove(errfile.c_str());
  return r;
}

class FitcorrCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = ::testing::TempDir() + "fitcorr-cli-" + std::to_string(getpid());
    std::string cmd = "mkdir -p " + dir;
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    file = dir + "/run.h5";
    SyntheticRun s;
    s.noise = 0.01;
    s.write(file);
  }
  void TearDown() override {
    std::string cmd = "rm -rf " + dir;
    if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "could not remove %s\n", dir.c_str());
  }
  std::string dir, file;
};

}  // namespace

TEST_F(FitcorrCli, VersionAndHelp) {
  EXPECT_EQ(run("--version").code, 0);
  Result h = run("--help");
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.out.find("table"), std::string::npos);
}

TEST_F(FitcorrCli, FitJsonParsesWithStableKeys) {
  Result r = run("fit " + file + " --format json --bootstrap 20");
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  for (const char *key :
       {"theta", "phi_bulk", "vx", "gammadot", "I", "u2", "lambda_yy", "lags", "profile", "r"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["lags"].size(), 4u);
  EXPECT_EQ(j["lags"][0]["components"].size(), 6u);
  EXPECT_TRUE(j["lambda_yy"]["value"].is_number());
  EXPECT_TRUE(j["lambda_yy"]["err"].is_number());
}

// --first-blocks asks what a shorter run would have given: asked beyond the file's blocks, it
// used them all without a word
TEST_F(FitcorrCli, FirstBlocksBeyondTheFileIsSaid) {
  Result r = run("fit " + file + " --first-blocks 1000 --bootstrap 0");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE((r.out + r.err).find("--first-blocks 1000: the file holds"), std::string::npos)
      << r.out << r.err;
  Result fewer = run("fit " + file + " --first-blocks 2 --bootstrap 0");
  ASSERT_EQ(fewer.code, 0) << fewer.err;
  EXPECT_EQ((fewer.out + fewer.err).find("--first-blocks"), std::string::npos) << fewer.out;
}

// A whole number is read in decimal: CLI11 2.1 read 010 as octal (8) and 0x10 as 16, so that
// --first-blocks 010 used 8 of the file's 20 blocks, exit 0; and a seed 012 was the seed 10
TEST_F(FitcorrCli, AWholeNumberWithLeadingZerosIsDecimal) {
  // (the zeros dropped before the length is judged: 25 digits of which 23 are leading zeros)
  for (const char *given : {"010", "0010", "0000000000000000000000010"}) {
    Result r = run("fit " + file + " --first-blocks " + given + " --bootstrap 0 --format json");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["blocks"], 10) << given;
  }
  Result leading = run("fit " + file + " --seed 012 --bootstrap 20 --format json");
  Result twelve = run("fit " + file + " --seed 12 --bootstrap 20 --format json");
  Result ten = run("fit " + file + " --seed 10 --bootstrap 20 --format json");
  ASSERT_EQ(leading.code, 0) << leading.err;
  EXPECT_EQ(leading.out, twelve.out);
  EXPECT_NE(leading.out, ten.out);  // the seed matters, so the comparison above could fail
}

// The analysis's warnings reach the user of table and plot too (on standard error, the table
// on standard output unchanged): they printed a Table I column or figures without them, as here
// a lambda_yy asked at a strain beyond every lag ("-" without a word)
TEST_F(FitcorrCli, TableAndPlotSayTheAnalysisWarnings) {
  const std::string beyond = "the requested strain (--epsilon 1000) lies more than one lag";
  Result quiet = run("table " + file + " --bootstrap 10");
  ASSERT_EQ(quiet.code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find(beyond), std::string::npos) << quiet.err;
  Result t = run("table " + file + " --bootstrap 10 --epsilon 1000");
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.err.find("fitcorr: " + file + ": warning: " + beyond), std::string::npos) << t.err;
  EXPECT_EQ(t.out.find("warning"), std::string::npos) << t.out;
  Result first = run("table " + file + " --bootstrap 10 --first-blocks 1000 --format json");
  ASSERT_EQ(first.code, 0) << first.err;
  EXPECT_NE(first.err.find("--first-blocks 1000: the file holds"), std::string::npos) << first.err;
  EXPECT_NO_THROW({
    const auto parsed = nlohmann::json::parse(first.out);  // gcc warns of a (void) cast
    (void)parsed;
  });
  Result p = run("plot " + file + " -o " + dir + "/warned --bootstrap 10 --epsilon 1000");
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_NE(p.err.find(beyond), std::string::npos) << p.err;
}

TEST_F(FitcorrCli, TableInEveryFormat) {
  Result md = run("table " + file + " " + file + " --bootstrap 10");
  ASSERT_EQ(md.code, 0) << md.err;
  EXPECT_NE(md.out.find("| phi_bulk |"), std::string::npos);
  Result csv = run("table " + file + " " + file + " --format csv --bootstrap 10");
  ASSERT_EQ(csv.code, 0) << csv.err;
  std::istringstream lines(csv.out);
  std::string line;
  int rows = 0;
  while (std::getline(lines, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 2) << line;  // quantity + two runs
    ++rows;
  }
  EXPECT_GT(rows, 10);
  Result tex = run("table " + file + " --format tex --bootstrap 10");
  ASSERT_EQ(tex.code, 0);
  EXPECT_NE(tex.out.find("\\begin{tabular}"), std::string::npos);
  EXPECT_NE(tex.out.find("\\end{tabular}"), std::string::npos);
  Result js = run("table " + file + " " + file + " --format json --bootstrap 10");
  ASSERT_EQ(js.code, 0);
  auto j = nlohmann::json::parse(js.out);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["u2"].size(), 3u);
  EXPECT_TRUE(j[0]["lambda_yy_err"].is_number());
}

TEST_F(FitcorrCli, PlotWritesSvgFiles) {
  Result r = run("plot " + file + " -o " + dir + "/fig --format json --bootstrap 0");
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  ASSERT_GE(j["figures"].size(), 7u);
  int svgs = 0, csvs = 0;
  for (const auto &f : j["figures"]) {
    const std::string path = f.get<std::string>();
    std::ifstream in(path);
    std::string head;
    std::getline(in, head);
    if (path.size() > 4 && path.substr(path.size() - 4) == ".svg") {
      ++svgs;
      EXPECT_EQ(head.rfind("<svg", 0), 0u) << f;
      // every figure has the numbers it draws next to it, with a header naming the columns
      std::ifstream csv(path.substr(0, path.size() - 4) + ".csv");
      std::string h;
      ASSERT_TRUE(std::getline(csv, h)) << "no CSV beside " << path;
      EXPECT_EQ(h.rfind("series,x: ", 0), 0u) << h;
    } else {
      ++csvs;
    }
  }
  EXPECT_EQ(svgs, csvs);
}

// The CSV of lambda_yy against strain holds fitcorr's own lambda_yy and its bootstrap bar per lag,
// and the paper's Table I value at eps = 0.1 for this run's column (theta 25, h 20).
TEST_F(FitcorrCli, FigureCsvHoldsTheFittedNumbersAndThePapersValue) {
  Result fit = run("fit " + file + " --format json --seed 3");
  ASSERT_EQ(fit.code, 0) << fit.err;
  auto j = nlohmann::json::parse(fit.out);
  ASSERT_EQ(run("plot " + file + " -o " + dir + "/fig --seed 3").code, 0);
  std::ifstream csv(dir + "/fig/lambda_yy_vs_strain.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_NE(line.find("strain"), std::string::npos);
  size_t lag = 0;
  bool paper = false;
  while (std::getline(csv, line)) {
    std::stringstream w(line);
    std::string label, x, y, e;
    std::getline(w, label, ',');
    std::getline(w, x, ',');
    std::getline(w, y, ',');
    std::getline(w, e, ',');
    if (label == "\"paper (Table I)\"") {
      paper = true;
      EXPECT_DOUBLE_EQ(std::stod(x), 0.1);
      EXPECT_DOUBLE_EQ(std::stod(y), 1.02);
      continue;
    }
    ASSERT_LT(lag, j["lags"].size());
    for (const auto &c : j["lags"][lag]["components"])
      if (c["name"] == "yy") {
        EXPECT_NEAR(std::stod(y), c["lambda"]["value"].get<double>(), 1e-8);
        EXPECT_NEAR(std::stod(e), c["lambda"]["err"].get<double>(), 1e-8);
      }
    EXPECT_NEAR(std::stod(x), j["lags"][lag]["strain"].get<double>(), 1e-8);
    ++lag;
  }
  EXPECT_EQ(lag, j["lags"].size());
  EXPECT_TRUE(paper);
}

// Several run files: one lambda_yy series per run on the comparison figures, with error bars.
TEST_F(FitcorrCli, PlotOfSeveralRunsComparesTheirLambda) {
  std::string second = dir + "/second.h5";
  SyntheticRun s;
  s.noise = 0.01;
  s.theta = 21;
  s.write(second);
  Result r =
      run("plot " + file + " " + second + " -o " + dir + "/cmp --format json --bootstrap 20");
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["figures"].size(), 4u);  // two SVGs and their CSVs
  std::ifstream in(dir + "/cmp/compare_lambda_yy_vs_dt.svg");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string svg = ss.str();
  EXPECT_NE(svg.find("theta 21.0"), std::string::npos);
  EXPECT_NE(svg.find("theta " + std::to_string(SyntheticRun{}.theta).substr(0, 4)),
            std::string::npos);
  EXPECT_NE(svg.find("(log scale)"), std::string::npos);
  EXPECT_NE(svg.find("<line x1"), std::string::npos);  // error bars and ticks
}

// --first-blocks N is what the first N blocks alone give: the sample count says so, and it equals
// the analysis of a file holding only those blocks (written here independently).
TEST_F(FitcorrCli, FirstBlocksIsTheShorterRun) {
  Result all = run("fit " + file + " --format json --bootstrap 0");
  Result part = run("fit " + file + " --format json --bootstrap 0 --first-blocks 3");
  ASSERT_EQ(part.code, 0) << part.err;
  auto ja = nlohmann::json::parse(all.out), jp = nlohmann::json::parse(part.out);
  EXPECT_EQ(jp["blocks"], 3);
  EXPECT_LT(jp["samples"].get<double>(), ja["samples"].get<double>());
  chutecorr::RunFile rf = chutecorr::read_run_file(file);
  std::string short_file = dir + "/short.h5";
  {
    chutecorr::RunFileWriter w(short_file, chutecorr::RunFileWriter::Mode::overwrite, rf.shape,
                               rf.meta);
    for (int b = 0; b < 3; ++b) w.append(rf.blocks[b]);
  }
  Result ref = run("fit " + short_file + " --format json --bootstrap 0");
  auto jr = nlohmann::json::parse(ref.out);
  EXPECT_EQ(jp["lambda_yy"]["value"], jr["lambda_yy"]["value"]);
  EXPECT_EQ(jp["vx"]["value"], jr["vx"]["value"]);
}

// Outputs and inputs that are not regular files. A finished output is renamed onto its path:
// onto a device (`-o /dev/null`) that replaced the device with a file, for the whole machine when
// run as root; onto a symbolic link it replaced the link; a FIFO hung every reader (the open
// blocks until something writes into it). Text goes into a device or FIFO as a shell's > would,
// a run file is refused there, links are followed, and an input FIFO is refused at once.
TEST_F(FitcorrCli, PathsThatAreNotRegularFilesAreNeverReplacedNorHang) {
  namespace fs = std::filesystem;
  const std::string fifo = dir + "/pipe";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
  // the table into a FIFO that another program reads
  ASSERT_EQ(std::system(("timeout 30 cat '" + fifo + "' > '" + dir + "/read.md' &").c_str()), 0);
  Result into_fifo = run("table " + file + " -o " + fifo);
  EXPECT_EQ(into_fifo.code, 0) << into_fifo.err;
  for (int i = 0; i < 100 && !std::ifstream(dir + "/read.md").good(); ++i) ::usleep(50000);
  ::usleep(200000);
  std::stringstream got;
  got << std::ifstream(dir + "/read.md").rdbuf();
  EXPECT_NE(got.str().find("| quantity |"), std::string::npos) << got.str();
  EXPECT_TRUE(fs::is_fifo(fifo));
  // a run file is refused on a FIFO, a device or a folder, each left as it was
  for (const std::string &bad : {fifo, std::string("/dev/null"), dir}) {
    Result r = run("import " + dir + "/none.txt --lags 10 --overwrite -o " + bad);
    EXPECT_EQ(r.code, 1) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("cannot write a run file to " + bad), std::string::npos) << r.err;
  }
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  // an input FIFO: a message at once, not a hang (ctest's timeout would end one)
  Result in = run("fit " + fifo);
  EXPECT_EQ(in.code, 2);
  EXPECT_NE(in.err.find("is a FIFO, not a run file"), std::string::npos) << in.err;
  // a symbolic link (to a file not there yet): its target is written, the link stays
  fs::create_symlink("table-target.md", dir + "/link.md");
  Result through = run("table " + file + " -o " + dir + "/link.md");
  EXPECT_EQ(through.code, 0) << through.err;
  EXPECT_TRUE(fs::is_symlink(dir + "/link.md"));
  EXPECT_TRUE(fs::is_regular_file(dir + "/table-target.md"));
}

// fix chute/h5 writes profiles of up to 10^6 bins (a tall box); fitcorr computed the profile's
// I(z) with a sum over every bin at every bin, and a file of 10^5 bins took minutes (10^6: hours).
// Here 3 10^5 bins, analysed within 60 s (the hang was minutes), against the slab's own numbers:
// phi = 0.58 in the bins whose centres lie below h = 20 (up to 22 bins of 0.9: 19.8), so
// P(z) = g cos(theta) phi (19.8 - z), and v_x Bagnold's (its shear rate from the local fit).
TEST_F(FitcorrCli, ProfilesOfManyBinsAreAnalysedInOnePass) {
  SyntheticRun tall;
  tall.nz = 300000;
  tall.blocks = 2;
  tall.write(dir + "/tall.h5");
  Result r = run("fit " + dir + "/tall.h5 --format json --bootstrap 0", "timeout -s KILL 60 ");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["h_effective"].get<double>(), 19.8, 1e-9);
  const auto &z = j["profile"]["z"], &inertial = j["profile"]["I"];
  ASSERT_EQ(z.size(), 300000u);
  const double g_cos = std::cos(tall.theta * M_PI / 180);
  int checked = 0;
  for (size_t i = 0; i < z.size(); ++i) {
    const double zi = z[i].get<double>();
    if (zi < 3 || zi > 15) continue;
    const double expected = tall.gammadot(zi) / std::sqrt(g_cos * tall.phi * (19.8 - zi));
    EXPECT_NEAR(inertial[i].get<double>(), expected, 0.01 * expected) << "z = " << zi;
    ++checked;
  }
  EXPECT_EQ(checked, 14);
  EXPECT_TRUE(inertial[299999].is_null());  // no pressure above the pile
}

// fitcorr measures lengths in grain diameters (the paper's units lj): a run of grains of another
// diameter (units si, say) had its I and sigma^2 off by that factor and its windows in the wrong
// unit, exit 0 (refused: BadFilesEndInAMessageAndANonZeroExit). A file of unit diameter reads as
// one without the attribute.
TEST_F(FitcorrCli, AFileOfUnitDiameterReadsAsOneWithoutTheAttribute) {
  SyntheticRun unit;  // the fixture's run, with the attribute
  unit.noise = 0.01;
  unit.diameter = 1;
  unit.write(dir + "/unit.h5");
  Result one = run("fit " + dir + "/unit.h5 --format json");
  ASSERT_EQ(one.code, 0) << one.err;
  Result none = run("fit " + file + " --format json");
  ASSERT_EQ(none.code, 0) << none.err;
  EXPECT_EQ(nlohmann::json::parse(one.out)["I"], nlohmann::json::parse(none.out)["I"]);
}

// --bootstrap keeps every resample's lambda per lag and component: 1e6 resamples of a file of 64
// lags were 11 GB (and hours) before a word. Bounded by the file's shape before any is made.
TEST_F(FitcorrCli, ABootstrapTooLargeForMemoryIsAUsageErrorBeforeAnyResample) {
  SyntheticRun s;
  s.lags_tau.clear();
  for (int l = 0; l < 64; ++l) s.lags_tau.push_back(0.1 * (l + 1));
  s.blocks = 4;
  s.write(dir + "/many_lags.h5");
  Result big = run("fit " + dir + "/many_lags.h5 --bootstrap 1000000");
  EXPECT_EQ(big.code, 1) << big.err;
  EXPECT_NE(big.err.find("--bootstrap 1000000: the resamples of"), std::string::npos) << big.err;
  EXPECT_NE(big.err.find("64 lags, 6 components) would keep 11"), std::string::npos) << big.err;
  // a few resamples of the same file are accepted
  EXPECT_EQ(run("fit " + dir + "/many_lags.h5 --bootstrap 20").code, 0);
}

TEST_F(FitcorrCli, BadFilesEndInAMessageAndANonZeroExit) {
  Result missing = run("fit " + dir + "/nope.h5");
  EXPECT_NE(missing.code, 0);
  EXPECT_NE(missing.err.find("no such file"), std::string::npos) << missing.err;

  // a fit spacing that is no multiple of the file's dr, said in the numbers as given (1e300 was
  // printed as 301 digits)
  for (const char *spacing : {"0.3", "1e+300"}) {
    Result r = run("fit " + file + " --spacing " + spacing);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find(std::string("fit spacing ") + spacing +
                         " is not a multiple of the run file's dr 0.25"),
              std::string::npos)
        << r.err;
  }

  std::ofstream(dir + "/text.h5") << "hello";
  Result text = run("fit " + dir + "/text.h5");
  EXPECT_NE(text.code, 0);
  EXPECT_NE(text.err.find("not an HDF5 file"), std::string::npos) << text.err;

  // synthetic runs that fitcorr fit must refuse, each with its message
  auto refused = [this](const SyntheticRun &s, const std::string &name,
                        const std::string &message) {
    s.write(dir + "/" + name);
    Result r = run("fit " + dir + "/" + name);
    EXPECT_NE(r.code, 0) << name;
    EXPECT_NE(r.err.find(message), std::string::npos) << name << ": " << r.err;
  };
  SyntheticRun few;
  few.nr = 3;
  refused(few, "few.h5", "r points");
  SyntheticRun neg;
  neg.c0 = -0.2;  // C(0) < 0 everywhere
  refused(neg, "neg.h5", "non-positive");
  SyntheticRun empty;  // a layer above the pile: no grain, C = 0
  empty.layer_grains = 0;
  empty.c0 = 0;
  refused(empty, "empty.h5", "the layer held no grain in any sample");
  SyntheticRun si;  // grains of 1 mm (units si): fitcorr's unit of length is the grain diameter
  si.diameter = 0.001;
  refused(si, "si.h5", "the run's grains have diameter 0.001");

  // --mean time on a file without the time-mean sums: says what is missing
  Result tm = run("fit " + file + " --mean time");
  EXPECT_NE(tm.code, 0);
  EXPECT_NE(tm.err.find("compute chute/corr mean time"), std::string::npos) << tm.err;

  // nothing half-written: a failed table leaves no output file
  Result t = run("table " + dir + "/neg.h5 -o " + dir + "/table.md");
  EXPECT_NE(t.code, 0);
  EXPECT_FALSE(std::ifstream(dir + "/table.md").good());
  EXPECT_FALSE(std::ifstream(dir + "/table.md.tmp").good());
}

// `table -o` names where the text goes: a run file there (an input, or another) was replaced by
// the table, exit 0. Refused; the run files still read; a text file is replaced as asked.
TEST_F(FitcorrCli, TableNeverReplacesARunFile) {
  Result same = run("table " + file + " -o " + file);
  EXPECT_EQ(same.code, 1);
  EXPECT_NE(same.err.find("is an input of this table"), std::string::npos) << same.err;
  const std::string other = dir + "/other.h5";
  SyntheticRun().write(other);
  Result into_other = run("table " + file + " -o " + other);
  EXPECT_EQ(into_other.code, 1);
  EXPECT_NE(into_other.err.find("is an HDF5 file"), std::string::npos) << into_other.err;
  EXPECT_EQ(run("fit " + file).code, 0);
  EXPECT_EQ(run("fit " + other).code, 0);
  const std::string text = dir + "/table.md";
  std::ofstream(text) << "an old table\n";
  EXPECT_EQ(run("table " + file + " -o " + text).code, 0);
  std::ifstream in(text);
  std::string first;
  std::getline(in, first);
  EXPECT_NE(first.find("| quantity |"), std::string::npos) << first;
}

// A full disk, played by a file size limit (ulimit -f in KiB, SIGXFSZ ignored: each write beyond
// it fails with EFBIG as one on a full disk fails with ENOSPC). Before, an SVG or CSV figure or a
// table was cut at the limit and fitcorr exited 0 (the failed last buffer went unchecked).
TEST_F(FitcorrCli, OutputThatCannotBeWrittenIsAnErrorNeverAHalfFile) {
  auto limited = [&](int kib, const std::string &args) {
    return run("--version >/dev/null; sh -c \"trap '' XFSZ; ulimit -f " + std::to_string(kib) +
               "; exec " + FITCORR + " " + args + "\"");
  };
  Result plot = limited(4, "plot " + file + " -o " + dir + "/fig --bootstrap 0");
  EXPECT_EQ(plot.code, 2);
  EXPECT_NE(plot.err.find("cannot write " + dir + "/fig/"), std::string::npos) << plot.err;
  EXPECT_NE(plot.err.find("File too large"), std::string::npos) << plot.err;
  // what is there is whole: each SVG ends its document, and no temporary file is left
  int whole = 0;
  for (const auto &e : std::filesystem::directory_iterator(dir + "/fig")) {
    const std::string path = e.path().string();
    EXPECT_EQ(path.find(".tmp"), std::string::npos) << path;
    if (e.path().extension() != ".svg") continue;
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text.substr(text.size() - 7), "</svg>\n") << path;
    ++whole;
  }
  EXPECT_LT(whole, 7);  // it stopped at the limit
  const std::string table = dir + "/table.md";
  std::ofstream(table) << "an old table\n";
  // a table of six columns (~2 KiB) beyond a 1 KiB limit that the message (standard error, a
  // file here) stays within
  std::string six;
  for (int i = 0; i < 6; ++i) six += " " + file;
  Result to_file = limited(1, "table" + six + " -o " + table);
  EXPECT_EQ(to_file.code, 2);
  EXPECT_NE(to_file.err.find("cannot write " + table), std::string::npos) << to_file.err;
  std::ifstream kept(table);
  std::string first;
  std::getline(kept, first);
  EXPECT_EQ(first, "an old table");
  Result to_stdout = limited(1, "table" + six + " > " + dir + "/out.md");
  EXPECT_EQ(to_stdout.code, 2);
  EXPECT_NE(to_stdout.err.find("could not write the standard output"), std::string::npos)
      << to_stdout.err;
  // plot's -o on a file: said as a file (it was "cannot make the folder"), the file kept
  Result onto_file = run("plot " + file + " -o " + table + " --bootstrap 0");
  EXPECT_EQ(onto_file.code, 2);
  EXPECT_NE(onto_file.err.find("-o " + table + " is a file, not a folder for the figures"),
            std::string::npos)
      << onto_file.err;
}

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
