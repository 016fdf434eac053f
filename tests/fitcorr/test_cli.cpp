// fitcorr as a user runs it: every output format parses, its figures and their numbers, paths
// that are no files, and nothing half-written is left.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.h"
#include "runfile.h"
#include "synthetic_run.h"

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
