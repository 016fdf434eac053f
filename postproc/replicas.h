// Independent replicas of one state (issue #11, docs/validation.md pre-registration item 8): the
// mean of each Table I quantity over the replicas and its standard error s/sqrt(n) across them,
// beside the bootstrap bar of the mean. The replica bar resolves the flow's slow fluctuations,
// which a block bootstrap inside one file cannot when they outlast its blocks.
#pragma once
#include <string>
#include <vector>

#include "analysis.h"
#include "report.h"

namespace fitcorr {

struct ReplicaStat {
  std::vector<double> values;  // one per replica, in the order given
  double mean = 0;
  double se_replicas = 0;   // s / sqrt(n), s the sample standard deviation (n - 1)
  double se_bootstrap = 0;  // sqrt(sum e_i^2) / n from the replicas' own bootstrap bars
  // least-squares line through the values against the replica's index: its change from the
  // first to the last replica, relative to the mean (the order is time if the files are)
  double drift = 0;
};

// NaN where a replica lacks the value.
ReplicaStat replica_stat(const std::vector<chutecorr::RunAnalysis> &runs, const TableRow &row);

// Rows of lambda_ab at one lag (in tau0), one per correlation component of the run: Appendix B
// compares lambda_xx and lambda_yy at dt = 1 tau0 across replicas, which Table I's rows lack.
// Throws std::invalid_argument naming the run's lags if none lies at lag_tau.
std::vector<TableRow> lambda_rows_at(const chutecorr::RunAnalysis &a, double lag_tau);

// md, csv or json: one row per Table I quantity, then the extra rows (throws
// std::invalid_argument otherwise, or for fewer than two replicas).
std::string replicas_table(const std::vector<std::string> &files,
                           const std::vector<chutecorr::RunAnalysis> &runs,
                           const std::string &format, const std::vector<TableRow> &extra = {});

}  // namespace fitcorr
