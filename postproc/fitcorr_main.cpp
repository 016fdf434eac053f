// fitcorr: from chutecorr run files to the paper's numbers, Table I and figures.
//   fitcorr fit RUN.h5 [--format json]
//   fitcorr table RUN.h5 ... [--format md|csv|tex|json] [-o FILE]
//   fitcorr plot RUN.h5 -o DIR
#include <hdf5.h>
#include <sys/stat.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "analysis.h"
#include "chutecorr_version.h"
#include "file_kind.h"
#include "hstop.h"
#include "import_text.h"
#include "keyword_args.h"
#include "replicas.h"
#include "report.h"
#include "run_description.h"
#include "runfile.h"
#include "text_file.h"

namespace {

// Exit codes: 0 fine, 1 usage (CLI11), 2 unreadable or wrong file, 3 the fits are impossible.
constexpr int kUsage = 1, kBadFile = 2, kNoFit = 3;

struct Failure {
  int code;
  std::string message;
};

// std::stod reads hexadecimal too ("0x10" is 16, "0x1p-1" 0.5), which no LAMMPS input takes
// (chute/numbers refuses it as well): a number here is decimal.
bool looks_hexadecimal(const std::string &s) {
  return s.find_first_of("xX") != std::string::npos;
}

// CLI11's number checks let NaN through (every comparison with it is false): these refuse it.
CLI::Validator finite_number(double lo, double hi, bool lo_open, const std::string &what) {
  return CLI::Validator(
      [=](std::string &s) -> std::string {
        double v;
        try {
          size_t used = 0;
          v = std::stod(s, &used);
          if (used != s.size() || looks_hexadecimal(s)) return "not a number: " + s;
        } catch (const std::exception &) {
          return "not a number: " + s;
        }
        if (!std::isfinite(v) || v < lo || (lo_open && v == lo) || v > hi)
          return "must be " + what + ", got " + s;
        return "";
      },
      what);
}
const CLI::Validator kFinite = finite_number(-1e300, 1e300, false, "a finite number");
const CLI::Validator kPositive = finite_number(0, 1e300, true, "a finite number > 0");
const CLI::Validator kNonNegative = finite_number(0, 1e300, false, "a finite number >= 0");
// CLI11 2.1 reads a whole number as C's strtoll with base 0 does: --points 012 was 10 points
// (octal), 0x10 16, and 08 "not in range 2 to 1000". A whole number is its decimal digits; this
// transform (run before the options' range checks) drops leading zeros so that 012 is 12. Its
// length is checked after that (000…05 is 5), and a number of more digits than a 64-bit integer
// surely holds is said as such (it was "needs a whole number in decimal digits").
const CLI::Validator kDecimal(
    [](std::string &s) {
      if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
        return "needs a whole number in decimal digits, got '" + s + "'";
      const std::string given = s;
      s.erase(0, std::min(s.find_first_not_of('0'), s.size() - 1));
      if (s.size() > 18)
        return "got '" + given + "': more than 18 digits, beyond any of its ranges";
      return std::string();
    },
    "DIGITS");
// -o '' was taken for no -o (table: the standard output, exit 0) or for a folder named ""
const CLI::Validator kNamed(
    [](std::string &s) { return s.empty() ? std::string("needs a name, got an empty one") : ""; },
    "NAME");

void add_analysis_options(CLI::App *cmd, chutecorr::AnalysisOptions &opt) {
  cmd->add_option("--points", opt.fit_points, "points of the log-linear fit (paper: 4)")
      ->transform(kDecimal)
      ->check(CLI::Range(2, 1000));
  cmd->add_option("--spacing", opt.fit_spacing,
                  "r spacing of the fit's points, a multiple of the file's dr (0: dr); default 0.5")
      ->check(kNonNegative);
  cmd->add_option("--rmin", opt.fit_rmin, "smallest r of the fit window")->check(kNonNegative);
  cmd->add_option("--rmax", opt.fit_rmax, "largest r of the fit window")->check(kPositive);
  cmd->add_option("--epsilon", opt.epsilon, "strain at which lambda_yy is reported")
      ->check(kPositive);
  cmd->add_option("--bootstrap", opt.bootstrap, "block-bootstrap resamples (0: none)")
      ->transform(kDecimal)
      ->check(CLI::Range(0, 1000000));
  // a seed is its digits: CLI11 took "-1" (as 2^64 - 1), an empty word (as the default) and 012
  // (as 10)
  cmd->add_option("--seed", opt.seed, "seed of the bootstrap (a whole number >= 0)")
      ->transform(kDecimal);
  cmd->add_option("--bootstrap-block", opt.bootstrap_block,
                  "file blocks per resampled block (0: from a blocking analysis; default 0)")
      ->transform(kDecimal)
      ->check(CLI::Range(0, 1000000));
  cmd->add_option("--gdot-window", opt.gdot_window, "half-width of the local fit of v_x(z)")
      ->check(kPositive);
  cmd->add_option("--phi-window", opt.phi_window, "half-width of the bins averaged into phi_bulk")
      ->check(kPositive);
  cmd->add_option("--fraction", opt.decay_fraction, "C(L)/C(0) for the decay length L")
      ->check(finite_number(1e-6, 0.999, false, "in [1e-6, 0.999]"));
  cmd->add_option_function<std::string>(
         "--mean", [&opt](const std::string &m) { opt.time_mean = m == "time"; },
         "subtract the layer's instantaneous mean (instant, default) or its time average (time: "
         "needs a run file written with compute chute/corr mean time)")
      ->check(CLI::IsMember({"instant", "time"}));
  cmd->add_option("--first-blocks", opt.first_blocks,
                  "use only the first N blocks (what a shorter run would have given; 0: all)")
      ->transform(kDecimal);
}

chutecorr::RunAnalysis load(const std::string &path, const chutecorr::AnalysisOptions &opt,
                            chutecorr::RunMetadata *meta = nullptr) {
  chutecorr::RunFile run;
  try {
    run = chutecorr::read_run_file(path);
  } catch (const chutecorr::RunFileError &e) {
    throw Failure{kBadFile, e.what()};
  }
  if (meta) *meta = run.meta;
  // a fit window that holds no r (before: "no correlation function could be fitted", as if the
  // data were to blame)
  if (!(opt.fit_rmin < opt.fit_rmax))
    throw Failure{kUsage, "--rmin " + chutecorr::KeywordArgs::show(opt.fit_rmin) +
                              " must be below --rmax " +
                              chutecorr::KeywordArgs::show(opt.fit_rmax)};
  const double bytes = chutecorr::bootstrap_bytes(run.shape, opt.bootstrap);
  if (bytes > chutecorr::kMaxBootstrapBytes)
    throw Failure{kUsage,
                  "--bootstrap " + std::to_string(opt.bootstrap) + ": the resamples of " + path +
                      " (" + std::to_string(run.shape.nlags) + " lags, " +
                      std::to_string(run.shape.ncomp) + " components) would keep " +
                      chutecorr::KeywordArgs::show(std::round(bytes / 1e8) / 10) + " GB; at most " +
                      std::to_string(static_cast<long>(chutecorr::kMaxBootstrapBytes /
                                                       chutecorr::bootstrap_bytes(run.shape, 1))) +
                      " for this file"};
  const long held = static_cast<long>(run.blocks.size());
  if (opt.first_blocks > 0 && held > opt.first_blocks) run.blocks.resize(opt.first_blocks);
  int stride = 1;
  try {
    stride = chutecorr::fit_stride(opt, chutecorr::RunDescription::from_metadata(run.meta).dr);
  } catch (const chutecorr::RunFileError &e) {
    throw Failure{kBadFile, path + ": " + e.what()};
  }
  if (run.shape.nr < 2 || (opt.fit_points - 1) * stride + 1 > run.shape.nr)
    throw Failure{kNoFit, path + ": " + std::to_string(run.shape.nr) + " r points; the fit needs " +
                              std::to_string((opt.fit_points - 1) * stride + 1) +
                              " (lower --points or --spacing, or record more r)"};
  chutecorr::RunAnalysis a;
  try {
    a = chutecorr::analyse(run, opt);
  } catch (const chutecorr::RunFileError &e) {
    throw Failure{kBadFile, path + ": " + e.what()};
  }
  // what a shorter run would have given, asked of a run that is not longer: say so
  if (opt.first_blocks > held)
    a.warnings.push_back("--first-blocks " + std::to_string(opt.first_blocks) +
                         ": the file holds " + std::to_string(held) + " blocks, all of them used");
  // an empty layer (a bulk range above the pile, say) leaves C = 0: say so, not "no decay".
  // The lags that the run was too short for have no samples and say nothing (they made a layer
  // above the pile read as "no decay" in a short run). A file imported from fix ave/time text
  // records no layer statistics (no lag has samples): it is not said to be empty
  bool sampled = false, empty = true;
  for (const auto &l : a.lags)
    if (l.samples > 0) {
      sampled = true;
      empty = empty && !(l.n_layer > 0);
    }
  if (sampled && empty)
    throw Failure{kNoFit, path +
                              ": the layer held no grain in any sample (N_layer = 0 at every "
                              "lag): its z range (compute chute/layer bulk or surface) lies "
                              "outside the pile"};
  // a run shorter than every lag, whose layer held grains (its instantaneous statistics count
  // the samples with a grain): no lag was ever ready, not "C(0) <= 0"
  if (!sampled && a.samples_with_grains > 0 && !a.lags.empty() && !run.blocks.empty()) {
    double smallest = a.lags.front().lag_steps;
    for (const auto &l : a.lags) smallest = std::min(smallest, l.lag_steps);
    throw Failure{kNoFit, path + ": no lag was reached: the run sampled steps " +
                              std::to_string(run.blocks.front().step_first) + " to " +
                              std::to_string(run.blocks.back().step_last) +
                              ", and its smallest lag is " +
                              chutecorr::KeywordArgs::show(smallest) +
                              " steps (a longer run, or shorter lags)"};
  }
  bool any = false;
  for (const auto &l : a.lags)
    for (const auto &c : l.comps) {
      if (std::isfinite(c.lambda))
        any = true;
      else
        std::cerr << "fitcorr: " << path << ": no exponential fit for C_" << c.name
                  << " at dt = " << l.lag_tau << " (C(0) <= 0, a non-positive C among the first "
                  << opt.fit_points << " points, or no decay)\n";
    }
  if (!any)
    throw Failure{
        kNoFit,
        path + ": no correlation function could be fitted (non-positive C or too few points)"};
  return a;
}

// The analysis's warnings (a leaking base, grains above the profiles, a strain beyond the lags,
// ...) of a file whose numbers go into a table or figures: fit prints them in its own output,
// table and plot dropped them, and a Table I column could be read without them. A file given
// more than once has them said once.
void say_warnings(const std::string &path, const chutecorr::RunAnalysis &a) {
  static std::set<std::string> said;
  for (const auto &w : a.warnings) {
    const std::string line = "fitcorr: " + path + ": warning: " + w;
    if (said.insert(line).second) std::cerr << line << "\n";
  }
}

// Whether two files hold the same bytes (one file twice, a link or a copy): told before any
// analysis, which takes a minute for a large file and may itself fail on what is only a copy.
bool same_bytes(const std::string &a, const std::string &b) {
  std::error_code ec;
  if (std::filesystem::equivalent(a, b, ec)) return true;
  const auto size = std::filesystem::file_size(a, ec);
  if (ec || size != std::filesystem::file_size(b, ec) || ec) return false;
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  std::vector<char> ba(1 << 20), bb(1 << 20);
  while (fa && fb) {
    fa.read(ba.data(), static_cast<std::streamsize>(ba.size()));
    fb.read(bb.data(), static_cast<std::streamsize>(bb.size()));
    if (fa.gcount() != fb.gcount() || !std::equal(ba.begin(), ba.begin() + fa.gcount(), bb.begin()))
      return false;
  }
  return fa.eof() && fb.eof();
}

void refuse_copies(const std::vector<std::string> &files) {
  for (size_t i = 0; i < files.size(); ++i)
    for (size_t j = i + 1; j < files.size(); ++j)
      if (same_bytes(files[i], files[j]))
        throw Failure{kUsage, "--replicas: " + files[i] + " and " + files[j] +
                                  " hold the same data (one file twice, or a copy): not "
                                  "independent replicas"};
}

// Replicas of one state measure the same thing (their block sizes may differ) at the same h:
// files of another measurement averaged as replicas would be a silently wrong mean.
void check_replicas(const std::vector<std::string> &files,
                    const std::vector<chutecorr::RunMetadata> &metas,
                    const std::vector<chutecorr::RunAnalysis> &runs) {
  // a copy rewritten (h5repack, say) is no independent replica either: its scatter of zero would
  // shrink the bar (a value no fit gave is NaN in both: the same too, or two copies of a run too
  // short for a fit passed as independent)
  const auto same = [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); };
  for (size_t i = 0; i < files.size(); ++i)
    for (size_t j = i + 1; j < files.size(); ++j) {
      const auto &a = runs[i], &b = runs[j];
      if (a.samples == b.samples && same(a.vx, b.vx) && same(a.gammadot, b.gammadot) &&
          same(a.lambda_yy_eps, b.lambda_yy_eps) && same(a.u2[0], b.u2[0]) &&
          same(a.phi_bulk, b.phi_bulk))
        throw Failure{kUsage, "--replicas: " + files[i] + " and " + files[j] +
                                  " hold the same data (one file twice, or a copy): not "
                                  "independent replicas"};
    }
  for (size_t i = 1; i < files.size(); ++i) {
    auto d = chutecorr::measurement_difference(metas[0], metas[i], {"samples_per_block"});
    const double h0 = chutecorr::RunDescription::from_metadata(metas[0]).user_number("h");
    const double hi = chutecorr::RunDescription::from_metadata(metas[i]).user_number("h");
    if (!d && std::isfinite(h0) && std::isfinite(hi) && h0 != hi)
      d = {"h", chutecorr::KeywordArgs::show(h0), chutecorr::KeywordArgs::show(hi), false};
    if (!d) continue;
    // the law is named by the pair style's restart record, which a LAMMPS version may write
    // otherwise for the same coefficients (pair granular: 29 Sep 2021 against 4 Feb 2025)
    std::string versions;
    const auto v0 = metas[0].strings.find("lammps_version"),
               vi = metas[i].strings.find("lammps_version");
    if (d.name == "contact_law" && v0 != metas[0].strings.end() && vi != metas[i].strings.end() &&
        v0->second != vi->second)
      versions = " (written by LAMMPS " + v0->second + " and " + vi->second +
                 ", which may record the same coefficients of a pair style differently: see the "
                 "run file's contact_law)";
    throw Failure{kUsage, "--replicas: " + files[0] + " and " + files[i] +
                              " are not replicas of one measurement: " + d.name +
                              (d.is_array ? " differs" : " " + d.first + " against " + d.second) +
                              versions};
  }
}

nlohmann::json hstop_json(const std::vector<fitcorr::HstopBracket> &brackets, double theta,
                          double paper) {
  nlohmann::json j{{"theta", fitcorr::json_number(theta)},
                   {"paper_hstop", fitcorr::json_number(paper)}};
  for (const auto &b : brackets)
    j["bases"].push_back({{"base", b.base},
                          {"stopped_max", fitcorr::json_number(b.stopped_max)},
                          {"flows_min", fitcorr::json_number(b.flows_min)},
                          {"undecided", b.undecided},
                          {"consistent", b.consistent},
                          {"hstop", b.text()}});
  return j;
}

std::string hstop_text(const std::vector<fitcorr::HstopBracket> &brackets, double theta,
                       double paper) {
  auto list = [](const std::vector<double> &v) {
    std::ostringstream o;
    for (size_t i = 0; i < v.size(); ++i) o << (i ? ", " : "") << v[i];
    return v.empty() ? std::string("–") : o.str();
  };
  auto one = [](double v) {
    return std::isfinite(v) ? chutecorr::KeywordArgs::show(v) : std::string("–");
  };
  std::ostringstream o;
  o << "h_stop (d)";
  if (std::isfinite(theta)) o << " at " << theta << " degrees";
  if (std::isfinite(paper)) o << "; the paper (Silbert et al. 2003): " << paper;
  o << "\n\n| base | thickest stopped | thinnest flowing | undecided at the limit | h_stop |\n"
       "|---|---|---|---|---|\n";
  for (const auto &b : brackets)
    o << "| " << b.base << " | " << one(b.stopped_max) << " | " << one(b.flows_min) << " | "
      << list(b.undecided) << " | " << b.text() << " |\n";
  return o.str();
}

// `table -o` writes text: naming a run file there (a slip: `fitcorr table run.h5 -o run.h5`)
// replaced the measurement with its table, exit 0. An input of the command, or any HDF5 file,
// is refused; another existing text file is replaced as asked.
void refuse_to_replace_a_run_file(const std::string &output,
                                  const std::vector<std::string> &inputs) {
  std::error_code ec;
  if (!std::filesystem::exists(output, ec)) return;
  // a device or FIFO (/dev/null, /dev/stdout, a pipe) is written to, not replaced, and never
  // opened here (H5Fis_hdf5 of a FIFO blocked until something wrote into it)
  if (!std::filesystem::is_regular_file(output, ec)) return;
  for (const std::string &in : inputs)
    if (std::filesystem::equivalent(output, in, ec))
      throw Failure{kUsage,
                    "-o " + output + " is an input of this table; the table would replace it"};
  if (H5Fis_hdf5(output.c_str()) > 0)
    throw Failure{kUsage,
                  "-o " + output + " is an HDF5 file (a run file?); the table would replace it"};
}

// the command line and its subcommands; main below only keeps what they throw from escaping
int run(int argc, char **argv) {
  CLI::App app{"fitcorr: correlation lengths, strain and Table I from chutecorr run files"};
  app.set_version_flag("--version", std::string("fitcorr ") + CHUTECORR_VERSION);
  app.require_subcommand(1);
  chutecorr::AnalysisOptions opt;
  std::string format = "text", output;
  std::vector<std::string> files;

  auto *fit = app.add_subcommand("fit", "fit correlation lengths and rheology of one run file");
  fit->add_option("file", files, "run file (HDF5)")->required()->expected(1);
  fit->add_option("--format", format, "text or json")->check(CLI::IsMember({"text", "json"}));
  add_analysis_options(fit, opt);

  auto *tab = app.add_subcommand("table", "the paper's Table I, one column per run file");
  tab->add_option("files", files, "run files")->required();
  std::string table_format = "md";
  tab->add_option("--format", table_format, "md, csv, tex or json")
      ->check(CLI::IsMember({"md", "csv", "tex", "json"}));
  tab->add_option("-o,--output", output, "write to this file instead of standard output")
      ->check(kNamed);
  bool replicas = false;
  tab->add_flag("--replicas", replicas,
                "the files are independent replicas of one state: one column of their mean, the "
                "standard error across them and the bootstrap bar (md, csv, json)");
  double lambda_at = NAN;
  tab->add_option("--lambda-at", lambda_at,
                  "with --replicas: also lambda of every component at this lag (tau0), e.g. 1 "
                  "for Appendix B's size test")
      ->check(kPositive);
  add_analysis_options(tab, opt);

  auto *plt = app.add_subcommand(
      "plot", "SVG figures like the paper's; with several run files, lambda_yy of all on one plot");
  plt->add_option("files", files, "run file(s)")->required();
  plt->add_option("-o,--output", output, "folder for the figures")->required()->check(kNamed);
  plt->add_option("--format", format, "text or json (the list of figures)")
      ->check(CLI::IsMember({"text", "json"}));
  add_analysis_options(plt, opt);

  auto *imp =
      app.add_subcommand("import", "a run file from fix ave/time (and fix ave/chunk) text output");
  fitcorr::TextImport text;
  std::string lags;
  imp->add_option("corr", text.corr_file, "fix ave/time ... c_CORR[*] mode vector file")
      ->required();
  imp->add_option("--lags", lags, "lags of the compute chute/layer in steps, e.g. 200,2000")
      ->required();
  imp->add_option("--components", text.components, "as given to compute chute/corr (default all)");
  imp->add_option("--dt", text.dt, "timestep")->check(kPositive);
  imp->add_option("--theta", text.theta, "incline angle (degrees)")
      ->check(finite_number(0, 90, false, "an angle in [0, 90)"));
  imp->add_option("--z-layer", text.z_layer, "layer centre above the base")->check(kFinite);
  imp->add_option("--area", text.area, "base area Lx Ly")->check(kPositive);
  imp->add_option("--profile", text.profile_file,
                  "fix ave/chunk output (bin/1d z): Chunk Coord1 Ncount ... vx (needs --z-layer)")
      ->check(kNamed);
  imp->add_option("--vx-column", text.profile_vx_column,
                  "1-based column of v_x in the chunk rows (after Chunk, Coord1, Ncount)")
      ->transform(kDecimal)
      ->check(CLI::Range(4, 1000));
  imp->add_option(
         "--bin", text.profile_bin,
         "chunk bin size (default: the spacing of the chunks' Coord1, which it must match)")
      ->check(kPositive);
  imp->add_option("-o,--output", output, "the run file to write")->required()->check(kNamed);
  bool overwrite = false;
  imp->add_flag("--overwrite", overwrite, "replace the output file if it exists (else an error)");
  imp->add_option("--format", format, "text or json (what was written)")
      ->check(CLI::IsMember({"text", "json"}));

  auto *hst = app.add_subcommand(
      "hstop",
      "h_stop from bench/hstop_driver.sh's results: per base, the thinnest pile that "
      "flows and the thickest that stopped");
  hst->add_option("files", files,
                  "result files (tTHETA.tsv; a later file's pile replaces an "
                  "earlier one's: a continued run)")
      ->required();
  double hstop_theta = NAN;
  hst->add_option("--theta", hstop_theta,
                  "the piles' angle (degrees), for the paper's h_stop; by default the one in "
                  "the driver's file names (tTHETA.tsv, tTHETA_*.tsv)")
      ->check(finite_number(0, 90, false, "an angle in [0, 90)"));
  hst->add_option("--format", format, "text or json")->check(CLI::IsMember({"text", "json"}));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError &e) {
    // help and version exit 0; every usage error exits 1 (CLI11's own codes are 100+)
    return app.exit(e) == 0 ? 0 : kUsage;
  }
  try {
    if (imp->parsed()) {
      // the shear rate is taken from the profile at the layer's centre: z = 0 by default was the
      // bottom bin's, without a word
      if (!text.profile_file.empty() && imp->count("--z-layer") == 0)
        throw Failure{kUsage,
                      "--profile needs --z-layer: the layer's centre, where the shear rate is "
                      "taken from the profile"};
      std::stringstream ls(lags);
      std::string item;
      while (std::getline(ls, item, ',')) {
        // lags in steps: positive whole numbers (stod alone would take "nan" or "1e400")
        double v = NAN;
        size_t used = 0;
        try {
          v = std::stod(item, &used);
        } catch (const std::exception &) {
        }
        if (used != item.size() || looks_hexadecimal(item) || !std::isfinite(v) || v < 1 ||
            v > 1e12 || v != std::floor(v))
          throw Failure{kUsage, "--lags: '" + item +
                                    "' is not a lag in steps (a whole number "
                                    "from 1 to 1e12)"};
        // the strain interpolation between neighbouring lags needs them in increasing order
        if (!text.lags_steps.empty() && v <= text.lags_steps.back())
          throw Failure{kUsage, "--lags: '" + item +
                                    "' after a lag at least as long: the lags must increase, "
                                    "each given once (as compute chute/layer takes them)"};
        text.lags_steps.push_back(v);
      }
      // a device, FIFO or folder is never replaced by the file (nor opened: a FIFO blocks), a
      // symbolic link's target is written
      std::string destination;
      try {
        destination = chutecorr::run_file_destination(output);
      } catch (const chutecorr::RunFileError &e) {
        throw Failure{kUsage, std::string("-o: ") + e.what()};
      }
      // never replace a file unasked: the output may be a run file of fix chute/h5
      if (!overwrite && std::ifstream(destination).good())
        throw Failure{kUsage, output + " exists; --overwrite replaces it"};
      chutecorr::RunFile rf;
      try {
        rf = fitcorr::import_text(text);
        // a run file that a running fix chute/h5 writes is not replaced under it (--overwrite
        // or not): its next block would go into the imported file at its own row count
        const chutecorr::RunFileLock output_lock(destination);
        std::string tmp = destination + ".tmp";
        {
          chutecorr::RunFileWriter w(tmp, chutecorr::RunFileWriter::Mode::overwrite, rf.shape,
                                     rf.meta);
          for (const auto &b : rf.blocks)
            if (!w.append(b))  // a new temporary file: only another program could hold it
              throw chutecorr::RunFileError(tmp + " is held by another program");
        }
        if (std::rename(tmp.c_str(), destination.c_str()) != 0)
          throw chutecorr::RunFileError("cannot write " + output);
      } catch (const chutecorr::RunFileError &e) {
        std::remove((destination + ".tmp").c_str());  // never a half-written file left behind
        throw Failure{kBadFile, e.what()};
      }
      if (format == "json")
        std::cout << nlohmann::json{{"file", output},
                                    {"blocks", rf.blocks.size()},
                                    {"lags", rf.shape.nlags},
                                    {"components",
                                     chutecorr::RunDescription::from_metadata(rf.meta).components},
                                    {"nr", rf.shape.nr},
                                    {"profiles", rf.shape.nz > 0}}
                         .dump(2)
                  << "\n";
      else
        std::cout << "wrote " << output << ": " << rf.blocks.size() << " blocks\n";
    } else if (fit->parsed()) {
      auto a = load(files[0], opt);
      if (format == "json")
        std::cout << fitcorr::fit_json(files[0], a).dump(2) << "\n";
      else
        std::cout << fitcorr::fit_text(files[0], a);
    } else if (tab->parsed()) {
      if (!output.empty()) refuse_to_replace_a_run_file(output, files);
      if (tab->count("--lambda-at") > 0 && !replicas)
        throw Failure{kUsage,
                      "--lambda-at needs --replicas (one file's lambda at every lag: fitcorr fit)"};
      std::vector<chutecorr::RunAnalysis> runs;
      std::vector<chutecorr::RunMetadata> metas(files.size());
      if (replicas) refuse_copies(files);
      for (size_t i = 0; i < files.size(); ++i) runs.push_back(load(files[i], opt, &metas[i]));
      if (replicas) check_replicas(files, metas, runs);
      for (size_t i = 0; i < files.size(); ++i) say_warnings(files[i], runs[i]);
      std::string text;
      try {
        const std::vector<fitcorr::TableRow> extra =
            std::isfinite(lambda_at) ? fitcorr::lambda_rows_at(runs.front(), lambda_at)
                                     : std::vector<fitcorr::TableRow>{};
        text = replicas ? fitcorr::replicas_table(files, runs, table_format, extra)
                        : fitcorr::table(files, runs, table_format);
      } catch (const std::invalid_argument &e) {
        throw Failure{kUsage, e.what()};
      }
      if (output.empty())
        std::cout << text;
      else
        fitcorr::write_text_file(output, text);
    } else if (hst->parsed()) {
      try {
        hstop_theta = fitcorr::hstop_theta(files, hstop_theta);
      } catch (const std::invalid_argument &e) {
        throw Failure{kUsage, e.what()};
      }
      const auto brackets = fitcorr::hstop_brackets(fitcorr::read_pile_outcomes(files));
      const double paper = fitcorr::paper_hstop(hstop_theta);
      std::cout << (format == "json" ? hstop_json(brackets, hstop_theta, paper).dump(2) + "\n"
                                     : hstop_text(brackets, hstop_theta, paper));
    } else if (plt->parsed()) {
      std::vector<chutecorr::RunAnalysis> runs;
      for (const auto &f : files) {
        runs.push_back(load(f, opt));
        say_warnings(f, runs.back());
      }
      const int made = mkdir(output.c_str(), 0755), why = errno;
      struct stat st;
      if (stat(output.c_str(), &st) == 0 && !S_ISDIR(st.st_mode))
        throw Failure{kBadFile, "-o " + output + " is " +
                                    (S_ISREG(st.st_mode) ? "a file" : chutecorr::kind_of(st)) +
                                    ", not a folder for the figures"};
      if (stat(output.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
        throw Failure{kBadFile,
                      "cannot make the folder " + output +
                          (made != 0 ? " (" + std::string(std::strerror(why)) + ")" : "")};
      auto written = runs.size() == 1 ? fitcorr::plot(runs[0], output)
                                      : fitcorr::plot_compare(files, runs, output);
      if (format == "json")
        std::cout << nlohmann::json{{"figures", written}}.dump(2) << "\n";
      else
        for (const auto &w : written) std::cout << w << "\n";
    }
  } catch (const Failure &f) {
    std::cerr << "fitcorr: error: " << f.message << "\n";
    return f.code;
  } catch (const std::exception &e) {
    std::cerr << "fitcorr: error: " << e.what() << "\n";
    return kBadFile;
  }
  // a table redirected to a full disk: its loss is said, not an exit 0
  std::cout.flush();
  if (!std::cout) {
    std::cerr << "fitcorr: error: could not write the standard output\n";
    return kBadFile;
  }
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  // run catches every failure of the analysis; what is left (the options' set-up running out of
  // memory, CLI11's own printing) is said here, not by std::terminate's abort
  try {
    return run(argc, argv);
  } catch (const std::exception &e) {
    std::cerr << "fitcorr: error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "fitcorr: error: an unknown failure\n";
  }
  return kBadFile;
}
