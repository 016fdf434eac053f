// fitcorr's outputs: JSON documents with stable keys, Table I in md/csv/tex/json, and figures.
#pragma once
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis.h"

namespace fitcorr {

// A number for JSON, null where it is not finite (NaN: not measured).
nlohmann::json json_number(double v);

nlohmann::json fit_json(const std::string &file, const chutecorr::RunAnalysis &a);
std::string fit_text(const std::string &file, const chutecorr::RunAnalysis &a);

// The rows of Table I: key, labels, value and error of a run, digits shown. The one list that
// table() and replicas_table() print.
struct TableRow {
  std::string key, label, tex;
  std::function<std::pair<double, double>(const chutecorr::RunAnalysis &)> get;
  int digits;
};
const std::vector<TableRow> &table_rows();

// One column per run, rows as in the paper's Table I.
std::string table(const std::vector<std::string> &files,
                  const std::vector<chutecorr::RunAnalysis> &runs, const std::string &format);

// Writes the figures into dir; returns the paths written.
std::vector<std::string> plot(const chutecorr::RunAnalysis &a, const std::string &dir);
// With several run files: lambda_yy against dt and against strain, one series per run.
std::vector<std::string> plot_compare(const std::vector<std::string> &files,
                                      const std::vector<chutecorr::RunAnalysis> &runs,
                                      const std::string &dir);

}  // namespace fitcorr
