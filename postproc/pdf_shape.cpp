#include "pdf_shape.h"

#include <algorithm>
#include <cmath>

namespace chutecorr {

PdfShape pdf_shape(const std::vector<double> &centres, const std::vector<double> &counts,
                   double width) {
  PdfShape p;
  double n = 0, m1 = 0, m2 = 0, far = 0;
  for (size_t i = 0; i < counts.size() && i < centres.size(); ++i) {
    const double c = counts[i], s = centres[i];
    n += c;
    m1 += c * s;
    m2 += c * s * s;
    if (std::fabs(s) > 3) far += c;
  }
  p.count = n;
  if (!(n > 0)) {
    p.variance = p.kurtosis = p.beyond_3 = NAN;
    return p;
  }
  m1 /= n;
  m2 /= n;
  // central moments, then Sheppard's corrections for grouping into bins of width h:
  // mu2 - h^2/12, mu4 - mu2 h^2/2 + 7 h^4/240
  const double h2 = width * width;
  const double mu2 = m2 - m1 * m1;
  double c4 = 0;  // the fourth central moment, in a second pass (m1 is ~0 for fluctuations)
  for (size_t i = 0; i < counts.size() && i < centres.size(); ++i) {
    const double d = centres[i] - m1;
    c4 += counts[i] * d * d * d * d;
  }
  c4 /= n;
  const double var = mu2 - h2 / 12;
  const double fourth = c4 - mu2 * h2 / 2 + 7 * h2 * h2 / 240;
  p.variance = var;
  p.kurtosis = fourth / (var * var);
  p.beyond_3 = far / n;
  double range = 0;
  for (double c : centres) range = std::max(range, std::fabs(c) + 0.5 * width);
  // the bin edge nearest s = 3 (s in units of sigma: within 1e-6 of it, absolutely)
  const double edge = -range + std::round((3 + range) / width) * width;
  p.resolves_beyond_3 = range > 3 && std::fabs(edge - 3) < 1e-6;
  p.resolves_kurtosis = width <= 1 && range >= 4;
  if (!p.resolves_beyond_3) p.beyond_3 = NAN;
  if (!p.resolves_kurtosis) p.kurtosis = NAN;
  return p;
}

}  // namespace chutecorr
