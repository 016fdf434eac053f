#include "replicas.h"

#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "report.h"

namespace fitcorr {

namespace {

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  std::ostringstream o;
  o << std::setprecision(digits) << std::fixed << v;
  return o.str();
}

// The lag of a run at lag_tau (the lags are whole steps, so a relative 1e-9 tells them apart).
const chutecorr::LagResult *lag_at(const chutecorr::RunAnalysis &a, double lag_tau) {
  for (const auto &lag : a.lags)
    if (std::fabs(lag.lag_tau - lag_tau) <= 1e-9 * std::fabs(lag_tau)) return &lag;
  return nullptr;
}

}  // namespace

std::vector<TableRow> lambda_rows_at(const chutecorr::RunAnalysis &a, double lag_tau) {
  const chutecorr::LagResult *lag = lag_at(a, lag_tau);
  if (lag == nullptr) {
    std::ostringstream o;
    o << "--lambda-at " << lag_tau << ": the files have no lag at " << lag_tau << " tau0 (theirs:";
    for (const auto &l : a.lags) o << " " << l.lag_tau;
    o << ")";
    throw std::invalid_argument(o.str());
  }
  std::ostringstream at;
  at << lag_tau;
  std::vector<TableRow> rows;
  for (const auto &comp : lag->comps) {
    const std::string name = comp.name;
    rows.push_back({"lambda_" + name + "_at", "lambda_" + name + "(dt = " + at.str() + " tau0)/d",
                    "$\\lambda_{" + name + "}(\\Delta t = " + at.str() + "\\tau_0)/d$",
                    [name, lag_tau](const chutecorr::RunAnalysis &r) {
                      if (const chutecorr::LagResult *l = lag_at(r, lag_tau))
                        for (const auto &c : l->comps)
                          if (c.name == name) return std::make_pair(c.lambda, c.lambda_err);
                      return std::make_pair(double(NAN), double(NAN));
                    },
                    2});
  }
  return rows;
}

ReplicaStat replica_stat(const std::vector<chutecorr::RunAnalysis> &runs, const TableRow &row) {
  ReplicaStat s;
  const double n = static_cast<double>(runs.size());
  double sum = 0, boot2 = 0;
  for (const auto &a : runs) {
    auto [v, e] = row.get(a);
    s.values.push_back(v);
    sum += v;
    boot2 += e * e;
  }
  s.mean = sum / n;
  double ss = 0;
  for (double v : s.values) ss += (v - s.mean) * (v - s.mean);
  s.se_replicas = runs.size() > 1 ? std::sqrt(ss / (n - 1) / n) : NAN;
  s.se_bootstrap = std::sqrt(boot2) / n;
  // slope of value against index 0 .. n-1, times (n - 1): the line's first-to-last change
  const double ibar = 0.5 * (n - 1);
  double sxy = 0, sxx = 0;
  for (size_t i = 0; i < s.values.size(); ++i) {
    sxy += (i - ibar) * (s.values[i] - s.mean);
    sxx += (i - ibar) * (i - ibar);
  }
  s.drift = sxx > 0 && s.mean != 0 ? sxy / sxx * (n - 1) / s.mean : NAN;
  return s;
}

std::string replicas_table(const std::vector<std::string> &files,
                           const std::vector<chutecorr::RunAnalysis> &runs,
                           const std::string &format, const std::vector<TableRow> &extra) {
  if (runs.size() < 2)
    throw std::invalid_argument(
        "--replicas needs at least two run files (three or more for a "
        "meaningful standard error)");
  std::vector<TableRow> rows = table_rows();
  rows.insert(rows.end(), extra.begin(), extra.end());
  std::ostringstream o;
  if (format == "json") {
    nlohmann::json j;
    j["replicas"] = files;
    j["n"] = runs.size();
    j["error_bar"] = "se_replicas: the standard error s/sqrt(n) across the replicas";
    for (const TableRow &r : rows) {
      ReplicaStat s = replica_stat(runs, r);
      nlohmann::json values = nlohmann::json::array();
      for (double v : s.values) values.push_back(json_number(v));
      j["quantities"][r.key] = {{"mean", json_number(s.mean)},
                                {"se_replicas", json_number(s.se_replicas)},
                                {"se_bootstrap", json_number(s.se_bootstrap)},
                                {"drift", json_number(s.drift)},
                                {"values", values}};
    }
    return j.dump(2) + "\n";
  }
  if (format == "csv") {
    o << "quantity,mean,se_replicas,se_bootstrap,drift";
    for (const auto &f : files) o << "," << f;
    o << "\n";
    for (const TableRow &r : rows) {
      ReplicaStat s = replica_stat(runs, r);
      o << r.key << "," << fixed(s.mean, r.digits + 2) << "," << fixed(s.se_replicas, r.digits + 2)
        << "," << fixed(s.se_bootstrap, r.digits + 2) << "," << fixed(s.drift, 4);
      for (double v : s.values) o << "," << fixed(v, r.digits + 2);
      o << "\n";
    }
    return o.str();
  }
  if (format != "md")
    throw std::invalid_argument("--replicas: table format '" + format + "' (md, csv or json)");
  o << "| quantity | mean ± SE across " << runs.size()
    << " replicas | bootstrap bar of the mean | drift first→last |";
  for (size_t i = 0; i < files.size(); ++i) o << " replica " << i + 1 << " |";
  o << "\n|---|---|---|---|";
  for (size_t i = 0; i < files.size(); ++i) o << "---|";
  o << "\n";
  for (const TableRow &r : rows) {
    ReplicaStat s = replica_stat(runs, r);
    o << "| " << r.label << " | " << fixed(s.mean, r.digits + 1) << " ± "
      << fixed(s.se_replicas, r.digits + 1) << " | ± " << fixed(s.se_bootstrap, r.digits + 1)
      << " | " << (std::isfinite(s.drift) ? fixed(100 * s.drift, 1) + " %" : "–") << " |";
    for (double v : s.values) o << " " << fixed(v, r.digits + 1) << " |";
    o << "\n";
  }
  o << "\nThe ± after the mean is the standard error across the replicas (s/√n); the bootstrap "
       "bar is √(Σ e_i²)/n of the replicas' own moving-block bootstrap bars.\n";
  return o.str();
}

}  // namespace fitcorr
