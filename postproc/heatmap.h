// A small SVG heat map for fitcorr's 2-D correlation maps C(dx, dy): cells coloured on a
// diverging scale (blue negative, white 0, red positive, symmetric about 0), axes with ticks and
// a colour bar. No dependencies.
#pragma once
#include <string>
#include <vector>

namespace fitcorr {

struct HeatMap {
  std::string title, xlabel, ylabel, zlabel;
  std::vector<double> x, y;  // cell centres, increasing
  std::vector<double> z;     // z[i * y.size() + j] at (x[i], y[j]); NaN cells are left grey
  // Writes the SVG; throws std::runtime_error if the file cannot be written.
  void save(const std::string &path) const;
  // The numbers drawn, one row per cell: x, y, z with the axis labels as the header.
  void save_csv(const std::string &path) const;
};

// The colour of v in [-scale, scale] on the diverging scale, as "#rrggbb".
std::string diverging_colour(double v, double scale);

}  // namespace fitcorr
