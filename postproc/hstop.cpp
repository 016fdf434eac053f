#include "hstop.h"

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "keyword_args.h"
#include "text_file.h"

namespace fitcorr {

using chutecorr::KeywordArgs;

std::vector<PileOutcome> read_pile_outcomes(const std::vector<std::string> &paths) {
  std::vector<PileOutcome> piles;
  for (const std::string &path : paths) {
    std::ifstream in = open_text_input(path);
    std::string line;
    int number = 0;
    bool header = false;
    while (std::getline(in, line)) {
      ++number;
      if (line.empty()) continue;
      if (!header) {
        if (line.rfind("base\th\t", 0) != 0)
          throw std::runtime_error(path +
                                   ": line 1 is not bench/hstop_driver.sh's header "
                                   "(base h grains steps tau vx_end flow_state verdict "
                                   "outcome)");
        header = true;
        continue;
      }
      std::istringstream w(line);
      PileOutcome p;
      std::string grains, steps, extra;
      double flow_state = NAN, verdict = NAN;
      const std::string where = path + ": line " + std::to_string(number);
      if (!(w >> p.base >> p.h >> grains >> steps >> p.tau >> p.vx_end >> flow_state >> verdict >>
            p.outcome) ||
          (w >> extra) || !std::isfinite(p.h) || p.h <= 0 ||
          (p.outcome != "stopped" && p.outcome != "flows" && p.outcome != "undecided"))
        throw std::runtime_error(where +
                                 " is not a pile (base, h > 0, ..., outcome stopped, flows or "
                                 "undecided)");
      // the driver's rule, from the pile's last flow state and verdict: a row edited by hand
      // to another outcome would move the bracket without a word
      const std::string rule = flow_state == 4 ? "stopped" : (verdict == 1 ? "flows" : "undecided");
      if (p.outcome != rule)
        throw std::runtime_error(where + " says " + p.outcome + ", but its flow_state " +
                                 KeywordArgs::show(flow_state) + " and verdict " +
                                 KeywordArgs::show(verdict) + " make it " + rule);
      auto same = std::find_if(piles.begin(), piles.end(), [&](const PileOutcome &q) {
        return q.base == p.base && q.h == p.h;
      });
      if (same != piles.end())
        *same = p;
      else
        piles.push_back(p);
    }
    if (!header) throw std::runtime_error(path + ": empty (no header)");
  }
  if (piles.empty())
    throw std::runtime_error("no pile in " + paths.front() + (paths.size() > 1 ? " …" : "") +
                             ": nothing to bracket");
  return piles;
}

double driver_file_theta(const std::string &path) {
  static const std::regex name(R"(^t([0-9]+(\.[0-9]+)?)(_[^/]*)?\.tsv$)");
  const std::string base = path.substr(path.find_last_of('/') + 1);
  std::smatch m;
  return std::regex_match(base, m, name) ? std::stod(m[1].str()) : NAN;
}

double hstop_theta(const std::vector<std::string> &paths, double given) {
  double named = NAN;
  std::string first;
  for (const std::string &p : paths) {
    const double t = driver_file_theta(p);
    if (std::isnan(t)) continue;
    // the driver names its files by the angle it ran (t25.tsv): t95.tsv is no run of it, and its
    // "h_stop at 95 degrees" was printed as if it were
    if (!(t < 90))
      throw std::invalid_argument(p + ": the angle in its name, " + KeywordArgs::show(t) +
                                  " degrees, is not an incline angle in [0, 90)");
    if (!std::isnan(named) && t != named)
      throw std::invalid_argument(p + " holds piles at " + KeywordArgs::show(t) + " degrees, " +
                                  first + " at " + KeywordArgs::show(named) +
                                  ": one angle per bracket");
    named = t;
    first = p;
  }
  if (!std::isnan(given) && !std::isnan(named) && std::fabs(given - named) > 1e-9)
    throw std::invalid_argument("--theta " + KeywordArgs::show(given) + ", but " + first +
                                " is the driver's file of " + KeywordArgs::show(named) +
                                " degrees");
  return std::isnan(given) ? named : given;
}

std::string HstopBracket::text() const {
  const bool s = std::isfinite(stopped_max), f = std::isfinite(flows_min);
  if (!consistent)
    return "inconsistent (stopped at " + KeywordArgs::show(stopped_max) + ", flows at " +
           KeywordArgs::show(flows_min) + ")";
  if (s && f)
    return KeywordArgs::show(stopped_max) + " < h_stop <= " + KeywordArgs::show(flows_min);
  if (f) return "h_stop <= " + KeywordArgs::show(flows_min);
  if (s) return "h_stop > " + KeywordArgs::show(stopped_max);
  return "no bracket";
}

std::vector<HstopBracket> hstop_brackets(const std::vector<PileOutcome> &piles) {
  std::vector<HstopBracket> out;
  for (const PileOutcome &p : piles) {
    auto b = std::find_if(out.begin(), out.end(),
                          [&](const HstopBracket &x) { return x.base == p.base; });
    if (b == out.end()) {
      out.push_back(HstopBracket{});
      out.back().base = p.base;
      b = out.end() - 1;
    }
    if (p.outcome == "stopped")
      b->stopped_max = std::isfinite(b->stopped_max) ? std::max(b->stopped_max, p.h) : p.h;
    else if (p.outcome == "flows")
      b->flows_min = std::isfinite(b->flows_min) ? std::min(b->flows_min, p.h) : p.h;
    else
      b->undecided.push_back(p.h);
  }
  for (HstopBracket &b : out) {
    std::sort(b.undecided.begin(), b.undecided.end());
    b.consistent = !(std::isfinite(b.stopped_max) && std::isfinite(b.flows_min)) ||
                   b.stopped_max < b.flows_min;
  }
  return out;
}

double paper_hstop(double theta) {
  static const double table[][2] = {{20.5, 19.6}, {21, 16.4}, {22, 12.1},
                                    {23, 9.0},    {25, 5.0},  {26, 3.6}};
  for (const auto &row : table)
    if (std::fabs(row[0] - theta) < 0.01) return row[1];
  return NAN;
}

}  // namespace fitcorr
