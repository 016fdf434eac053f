// h_stop(theta), Table I's first row, from bench/hstop_driver.sh's results (issue #16, item 6):
// per base, the thickest pile that stopped and the thinnest that flows steadily bracket the
// thickness below which a pile stops. A pile still undecided at its time limit brackets nothing
// (its time to stop, not the base, may be what differs), and is reported as such.
#pragma once
#include <cmath>
#include <string>
#include <vector>

namespace fitcorr {

struct PileOutcome {
  std::string base;
  double h = NAN, tau = NAN, vx_end = NAN;
  std::string outcome;  // stopped, flows or undecided
};

// The driver's tab-separated files (header: base h grains steps tau vx_end flow_state verdict
// outcome); a pile (base, h) of a later file replaces that of an earlier one (a run continued
// from the earlier one's end). Throws std::runtime_error naming the file and line of a bad row.
std::vector<PileOutcome> read_pile_outcomes(const std::vector<std::string> &paths);

struct HstopBracket {
  std::string base;
  double stopped_max = NAN;       // the thickest pile that stopped (NaN: none did)
  double flows_min = NAN;         // the thinnest pile that flows steadily (NaN: none does)
  std::vector<double> undecided;  // thicknesses still undecided at their limit
  bool consistent = true;         // false: a pile stopped at or above one that flows
  // "3 < h_stop <= 4", "h_stop <= 4", "h_stop > 3", or "no bracket"
  std::string text() const;
};

// The angle in a driver file's name (tTHETA.tsv, tTHETA_continued.tsv, ...), NaN for another
// name. hstop_theta: the piles' angle from --theta (NaN: not given) and the files' names;
// std::invalid_argument when files of two angles are mixed or --theta contradicts a name (the
// table would print one angle's piles under another's heading and paper value).
double driver_file_theta(const std::string &path);
double hstop_theta(const std::vector<std::string> &paths, double given);

// One bracket per base, in the order the bases first appear.
std::vector<HstopBracket> hstop_brackets(const std::vector<PileOutcome> &piles);

// Silbert et al. 2003 as Table I quotes it (d), NaN for another angle.
double paper_hstop(double theta);

}  // namespace fitcorr
