// A small SVG line-plot writer for fitcorr's figures: axes with ticks, optional log-y, series of
// points or lines with a legend. No dependencies.
#pragma once
#include <string>
#include <vector>

namespace fitcorr {

struct Series {
  std::string label;
  std::vector<double> x, y;
  bool line = true, markers = true;
  bool dashed = false;
  int colour = -1;  // index into the palette; -1: the series' position
  bool legend = true;
  std::vector<double> err;  // optional vertical error bars (+-), same length as y
};

// A marked point (an open diamond, in the legend too): e.g. the paper's value of a Table I number.
struct Reference {
  std::string label;
  double x = 0, y = 0;
};

struct Plot {
  std::string title, xlabel, ylabel;
  bool log_y = false;
  std::vector<Series> series;
  bool log_x = false;
  std::vector<Reference> references;
  // Writes the SVG; throws std::runtime_error if the file cannot be written.
  void save(const std::string &path) const;
  // The numbers drawn, as CSV with a header naming the columns and their units (the axis labels).
  void save_csv(const std::string &path) const;
};

}  // namespace fitcorr
