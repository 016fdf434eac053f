#include "heatmap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "axis_ticks.h"
#include "text_file.h"

namespace fitcorr {

std::string diverging_colour(double v, double scale) {
  if (!std::isfinite(v)) return "#bbbbbb";
  const double t = scale > 0 ? std::max(-1.0, std::min(1.0, v / scale)) : 0.0;
  // white at 0, towards #b2182b (red) for t = 1 and #2166ac (blue) for t = -1
  const double r0 = t >= 0 ? 0xb2 : 0x21, g0 = t >= 0 ? 0x18 : 0x66, b0 = t >= 0 ? 0x2b : 0xac;
  const double a = std::fabs(t);
  auto mix = [a](double c) { return static_cast<int>(std::lround(255 + a * (c - 255))); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", mix(r0), mix(g0), mix(b0));
  return buf;
}

void HeatMap::save(const std::string &path) const {
  const size_t nx = x.size(), ny = y.size();
  if (nx == 0 || ny == 0 || z.size() != nx * ny) throw std::runtime_error("empty or ragged map");
  const double W = 640, H = 520, left = 70, right = 110, top = 40, bottom = 60;
  const double pw = W - left - right, ph = H - top - bottom;
  const double dx = nx > 1 ? x[1] - x[0] : 1, dy = ny > 1 ? y[1] - y[0] : 1;
  const double xlo = x.front() - dx / 2, xhi = x.back() + dx / 2;
  const double ylo = y.front() - dy / 2, yhi = y.back() + dy / 2;
  auto X = [&](double v) { return left + (v - xlo) / (xhi - xlo) * pw; };
  auto Y = [&](double v) { return top + ph - (v - ylo) / (yhi - ylo) * ph; };
  double scale = 0;
  for (double v : z)
    if (std::isfinite(v)) scale = std::max(scale, std::fabs(v));
  std::ostringstream o;
  o << std::fixed << std::setprecision(2);
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
       "fill=\"white\"/>\n";
  o << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">" << title
    << "</text>\n";
  const double cw = pw / nx, ch = ph / ny;
  for (size_t i = 0; i < nx; ++i)
    for (size_t j = 0; j < ny; ++j)
      o << "<rect x=\"" << X(x[i] - dx / 2) << "\" y=\"" << Y(y[j] + dy / 2) << "\" width=\""
        << cw + 0.05 << "\" height=\"" << ch + 0.05 << "\" fill=\""
        << diverging_colour(z[i * ny + j], scale) << "\"/>\n";
  o << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph
    << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (double t : whole_ticks(xlo, xhi))
    o << "<line x1=\"" << X(t) << "\" y1=\"" << top + ph << "\" x2=\"" << X(t) << "\" y2=\""
      << top + ph + 5 << "\" stroke=\"black\"/><text x=\"" << X(t) << "\" y=\"" << top + ph + 18
      << "\" text-anchor=\"middle\">" << std::setprecision(0) << t << std::setprecision(2)
      << "</text>\n";
  for (double t : whole_ticks(ylo, yhi))
    o << "<line x1=\"" << left - 5 << "\" y1=\"" << Y(t) << "\" x2=\"" << left << "\" y2=\"" << Y(t)
      << "\" stroke=\"black\"/><text x=\"" << left - 8 << "\" y=\"" << Y(t) + 4
      << "\" text-anchor=\"end\">" << std::setprecision(0) << t << std::setprecision(2)
      << "</text>\n";
  o << "<text x=\"" << left + pw / 2 << "\" y=\"" << H - 18 << "\" text-anchor=\"middle\">"
    << xlabel << "</text>\n";
  o << "<text transform=\"translate(18," << top + ph / 2
    << ") rotate(-90)\" text-anchor=\"middle\">" << ylabel << "</text>\n";
  // colour bar: -scale .. scale
  const double bx = left + pw + 25, bw = 18;
  for (int k = 0; k < 50; ++k) {
    const double v = scale * (1 - 2.0 * (k + 0.5) / 50);
    o << "<rect x=\"" << bx << "\" y=\"" << top + k * ph / 50 << "\" width=\"" << bw
      << "\" height=\"" << ph / 50 + 0.05 << "\" fill=\"" << diverging_colour(v, scale) << "\"/>\n";
  }
  o << "<rect x=\"" << bx << "\" y=\"" << top << "\" width=\"" << bw << "\" height=\"" << ph
    << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (double f : {1.0, 0.5, 0.0, -0.5, -1.0})
    o << "<text x=\"" << bx + bw + 4 << "\" y=\"" << top + (1 - f) / 2 * ph + 4 << "\">"
      << std::setprecision(3) << f * scale << std::setprecision(2) << "</text>\n";
  o << "<text transform=\"translate(" << bx + bw + 58 << "," << top + ph / 2
    << ") rotate(-90)\" text-anchor=\"middle\">" << zlabel << "</text>\n</svg>\n";
  write_text_file(path, o.str());
}

void HeatMap::save_csv(const std::string &path) const {
  std::ostringstream o;
  o << "x: " << xlabel << ",y: " << ylabel << ",z: " << zlabel << "\n" << std::setprecision(10);
  for (size_t i = 0; i < x.size(); ++i)
    for (size_t j = 0; j < y.size(); ++j)
      o << x[i] << "," << y[j] << "," << z[i * y.size() + j] << "\n";
  write_text_file(path, o.str());
}

}  // namespace fitcorr
