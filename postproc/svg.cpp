#include "svg.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "axis_ticks.h"
#include "text_file.h"

namespace fitcorr {

namespace {

const char *kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                          "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};

std::string escape(const std::string &s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else
      o += c;
  }
  return o;
}

std::string num(double v) {
  std::ostringstream s;
  s << std::setprecision(4) << v;
  return s.str();
}

}  // namespace

void Plot::save(const std::string &path) const {
  const double W = 640, H = 440, left = 80, right = 170, top = 40, bottom = 60;
  double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
  auto ty = [&](double y) { return log_y ? std::log10(y) : y; };
  auto tx = [&](double x) { return log_x ? std::log10(x) : x; };
  auto drawable = [&](const Series &s, size_t i) {
    return std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && !(log_y && s.y[i] <= 0) &&
           !(log_x && s.x[i] <= 0);
  };
  for (const Series &s : series)
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!drawable(s, i)) continue;
      xlo = std::min(xlo, tx(s.x[i]));
      xhi = std::max(xhi, tx(s.x[i]));
      double e = i < s.err.size() && std::isfinite(s.err[i]) ? s.err[i] : 0;
      if (log_y && s.y[i] - e <= 0) e = 0;
      ylo = std::min(ylo, ty(s.y[i] - e));
      yhi = std::max(yhi, ty(s.y[i] + e));
    }
  if (xlo > xhi) xlo = 0, xhi = 1, ylo = 0, yhi = 1;
  if (xhi == xlo) xhi = xlo + 1;
  if (yhi == ylo) yhi = ylo + 1;
  double pad = 0.05 * (yhi - ylo);
  ylo -= pad;
  yhi += pad;
  const double pw = W - left - right, ph = H - top - bottom;
  auto px = [&](double x) { return left + (tx(x) - xlo) / (xhi - xlo) * pw; };
  auto py = [&](double y) { return top + (1 - (ty(y) - ylo) / (yhi - ylo)) * ph; };
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
       "fill=\"white\"/>\n";
  o << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">"
    << escape(title) << "</text>\n";
  o << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph
    << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (double t : log_x ? log_ticks(xlo, xhi) : nice_ticks(xlo, xhi)) {
    double x = left + (t - xlo) / (xhi - xlo) * pw;
    o << "<line x1=\"" << x << "\" y1=\"" << top + ph << "\" x2=\"" << x << "\" y2=\""
      << top + ph + 5 << "\" stroke=\"black\"/>"
      << "<text x=\"" << x << "\" y=\"" << top + ph + 18 << "\" text-anchor=\"middle\">"
      << (log_x ? num(std::pow(10.0, t)) : num(t)) << "</text>\n";
  }
  for (double t : log_y ? log_ticks(ylo, yhi) : nice_ticks(ylo, yhi)) {
    double y = top + (1 - (t - ylo) / (yhi - ylo)) * ph;
    o << "<line x1=\"" << left - 5 << "\" y1=\"" << y << "\" x2=\"" << left << "\" y2=\"" << y
      << "\" stroke=\"black\"/>"
      << "<text x=\"" << left - 8 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">"
      << (log_y ? num(std::pow(10.0, t)) : num(t)) << "</text>\n";
  }
  o << "<text x=\"" << left + pw / 2 << "\" y=\"" << H - 15 << "\" text-anchor=\"middle\">"
    << escape(xlabel + (log_x ? " (log scale)" : "")) << "</text>\n";
  o << "<text transform=\"translate(20," << top + ph / 2
    << ") rotate(-90)\" text-anchor=\"middle\">" << escape(ylabel + (log_y ? " (log scale)" : ""))
    << "</text>\n";
  int legend_row = 0;
  for (size_t k = 0; k < series.size(); ++k) {
    const Series &s = series[k];
    const char *col = kColours[(s.colour >= 0 ? s.colour : static_cast<int>(k)) % 8];
    std::ostringstream path;
    bool pen = false;
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!drawable(s, i)) {
        pen = false;
        continue;
      }
      path << (pen ? " L" : " M") << px(s.x[i]) << "," << py(s.y[i]);
      pen = true;
      if (s.markers)
        o << "<circle cx=\"" << px(s.x[i]) << "\" cy=\"" << py(s.y[i]) << "\" r=\"3\" fill=\""
          << col << "\"/>\n";
      if (i < s.err.size() && std::isfinite(s.err[i]) && s.err[i] > 0) {
        double lo = s.y[i] - s.err[i], hi = s.y[i] + s.err[i];
        if (log_y && lo <= 0) lo = s.y[i] / 10;
        o << "<line x1=\"" << px(s.x[i]) << "\" y1=\"" << py(lo) << "\" x2=\"" << px(s.x[i])
          << "\" y2=\"" << py(hi) << "\" stroke=\"" << col << "\"/>\n";
        for (double yb : {lo, hi})  // caps, so that short bars are seen
          o << "<line x1=\"" << px(s.x[i]) - 4 << "\" y1=\"" << py(yb) << "\" x2=\""
            << px(s.x[i]) + 4 << "\" y2=\"" << py(yb) << "\" stroke=\"" << col << "\"/>\n";
      }
    }
    if (s.line && !path.str().empty())
      o << "<path d=\"" << path.str() << "\" fill=\"none\" stroke=\"" << col
        << "\" stroke-width=\"1.5\"" << (s.dashed ? " stroke-dasharray=\"5,4\"" : "") << "/>\n";
    if (!s.legend) continue;
    double ly = top + 10 + 18 * (legend_row++);
    o << "<line x1=\"" << W - right + 12 << "\" y1=\"" << ly << "\" x2=\"" << W - right + 36
      << "\" y2=\"" << ly << "\" stroke=\"" << col << "\" stroke-width=\"2\""
      << (s.dashed ? " stroke-dasharray=\"5,4\"" : "") << "/>"
      << "<text x=\"" << W - right + 42 << "\" y=\"" << ly + 4 << "\">" << escape(s.label)
      << "</text>\n";
  }
  for (const Reference &r : references) {
    if (!(std::isfinite(r.x) && std::isfinite(r.y)) || (log_x && r.x <= 0) || (log_y && r.y <= 0))
      continue;
    const double cx = px(r.x), cy = py(r.y);
    o << "<path d=\"M" << cx << "," << cy - 7 << " L" << cx + 7 << "," << cy << " L" << cx << ","
      << cy + 7 << " L" << cx - 7 << "," << cy << " Z\" fill=\"none\" stroke=\"black\" "
      << "stroke-width=\"1.5\"/>\n";
    double ly = top + 10 + 18 * (legend_row++);
    o << "<path d=\"M" << W - right + 24 << "," << ly - 6 << " L" << W - right + 30 << "," << ly
      << " L" << W - right + 24 << "," << ly + 6 << " L" << W - right + 18 << "," << ly
      << " Z\" fill=\"none\" stroke=\"black\"/><text x=\"" << W - right + 42 << "\" y=\"" << ly + 4
      << "\">" << escape(r.label) << "</text>\n";
  }
  o << "</svg>\n";
  write_text_file(path, o.str());
}

}  // namespace fitcorr

namespace fitcorr {

void Plot::save_csv(const std::string &path) const {
  // one row per drawn point: which series, x, y and y's error bar, in the axes' own units
  std::ostringstream o;
  o << "series,x: " << xlabel << ",y: " << ylabel << ",y error (+-)\n";
  auto quoted = [](const std::string &v) {
    std::string q = "\"";
    for (char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  o << std::setprecision(10);
  for (const Series &s : series)
    for (size_t i = 0; i < s.x.size(); ++i) {
      o << quoted(s.label) << "," << s.x[i] << "," << s.y[i] << ",";
      if (i < s.err.size() && std::isfinite(s.err[i])) o << s.err[i];
      o << "\n";
    }
  for (const Reference &r : references) o << quoted(r.label) << "," << r.x << "," << r.y << ",\n";
  write_text_file(path, o.str());
}

}  // namespace fitcorr
