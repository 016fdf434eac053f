// An SVG line plot of columns of a whitespace-separated table (first line: column names), for the
// figures of docs/benchmarks.md. Uses fitcorr's SVG writer.
//   plot_table TABLE OUT.svg --x dt --y err_phi,err_vx [--err e1,e2] [--logx] [--logy]
//              [--group col] --title T --xlabel X --ylabel Y
// --group splits the rows into one series per distinct value of that column.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "svg.h"

namespace {
std::vector<std::string> split(const std::string &s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}
}  // namespace

int main(int argc, char **argv) {
  CLI::App app{"SVG plot of table columns"};
  std::string table, out, x, ys, errs, group;
  fitcorr::Plot plot;
  app.add_option("table", table, "whitespace-separated table, first line the column names")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("svg", out, "the SVG to write")->required();
  app.add_option("--x", x, "column of x")->required();
  app.add_option("--y", ys, "columns of y, comma-separated")->required();
  app.add_option("--err", errs, "columns of the y error bars, comma-separated (same order)");
  app.add_option("--group", group, "one series per distinct value of this column");
  app.add_flag("--logx", plot.log_x, "logarithmic x");
  app.add_flag("--logy", plot.log_y, "logarithmic y");
  app.add_option("--title", plot.title);
  app.add_option("--xlabel", plot.xlabel);
  app.add_option("--ylabel", plot.ylabel);
  CLI11_PARSE(app, argc, argv);

  std::ifstream in(table);
  std::string line;
  std::getline(in, line);
  std::istringstream head(line);
  std::vector<std::string> names;
  for (std::string w; head >> w;) names.push_back(w);
  auto column = [&](const std::string &n) {
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i] == n) return static_cast<int>(i);
    std::cerr << "plot_table: no column " << n << " in " << table << "\n";
    std::exit(2);
  };
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::istringstream r(line);
    std::vector<std::string> cells;
    for (std::string w; r >> w;) cells.push_back(w);
    if (cells.size() == names.size()) rows.push_back(cells);
  }
  auto value = [](const std::string &s) -> double {
    try {
      return std::stod(s);
    } catch (...) {
      return NAN;
    }
  };
  int cx = column(x), cg = group.empty() ? -1 : column(group);
  std::vector<std::string> ycols = split(ys, ','), ecols = split(errs, ',');
  std::vector<std::string> groups;
  for (const auto &r : rows)
    if (cg >= 0 && std::find(groups.begin(), groups.end(), r[cg]) == groups.end())
      groups.push_back(r[cg]);
  if (groups.empty()) groups.push_back("");
  for (size_t k = 0; k < ycols.size(); ++k) {
    int cy = column(ycols[k]), ce = k < ecols.size() ? column(ecols[k]) : -1;
    for (const auto &g : groups) {
      fitcorr::Series s;
      s.label = ycols.size() > 1 || g.empty() ? ycols[k] : "";
      if (!g.empty()) s.label += (s.label.empty() ? "" : ", ") + group + " " + g;
      for (const auto &r : rows) {
        if (cg >= 0 && r[cg] != g) continue;
        s.x.push_back(value(r[cx]));
        s.y.push_back(value(r[cy]));
        if (ce >= 0) s.err.push_back(value(r[ce]));
      }
      plot.series.push_back(s);
    }
  }
  try {
    plot.save(out);
  } catch (const std::exception &e) {
    std::cerr << "plot_table: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
