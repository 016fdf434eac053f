#include "correlation.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "keyword_args.h"

namespace chutecorr {

std::string Component::name() const {
  const char *xyz = "xyz";
  return std::string(1, xyz[alpha]) + xyz[beta];
}

std::vector<Component> parse_components(const std::string &list) {
  std::vector<Component> out;
  if (list == "all") {
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 3; ++b) out.push_back({a, b});
    return out;
  }
  std::istringstream s(list);
  std::string item;
  while (std::getline(s, item, ',')) {
    if (item.size() != 2 || (item[0] != 'x' && item[0] != 'y') ||
        (item[1] != 'x' && item[1] != 'y' && item[1] != 'z'))
      throw std::invalid_argument("component '" + item +
                                  "' is not one of xx xy xz yx yy yz (separation, velocity)");
    Component c{item[0] - 'x', item[1] - 'x'};
    for (const Component &o : out)
      if (o.alpha == c.alpha && o.beta == c.beta)
        throw std::invalid_argument("component '" + item + "' is given twice");
    out.push_back(c);
  }
  if (out.empty()) throw std::invalid_argument("no components given");
  return out;
}

std::array<bool, 2> CorrelationSpec::alphas_used() const {
  std::array<bool, 2> used{false, false};
  for (const Component &c : components) used[c.alpha] = true;
  return used;
}

bool CorrelationRequest::parse_keyword(KeywordArgs &a) {
  if (a.is("components", 1)) {
    components = a.text(1);
  } else if (a.is("dr", 1)) {
    spec.dr = a.number(1);
    if (!(spec.dr > 0)) a.fail(std::string("dr must be positive, got ") + a.text(1));
  } else if (a.is("nr", 1)) {
    nr = a.integer(1);
    if (nr < 1) a.fail("nr must be at least 1");
    if (nr > kMaxCorrelationPoints)
      a.fail("the r grid has " + std::string(a.text(1)) + " points, more than " +
             std::to_string(static_cast<long>(kMaxCorrelationPoints)));
  } else if (a.is("rmax", 1)) {
    rmax = a.number(1);
    if (!(rmax >= 0)) a.fail(std::string("rmax must not be negative, got ") + a.text(1));
  } else if (a.is("width", 1)) {
    spec.width = a.number(1);
    if (!(spec.width > 0)) a.fail(std::string("width must be positive, got ") + a.text(1));
  } else if (a.is("tol", 1)) {
    spec.tolerance = a.number(1);
    if (!(spec.tolerance > 0 && spec.tolerance < 1e-3)) a.fail("tol must be in (0, 1e-3)");
  } else if (a.is("map", 1)) {
    spec.map_half = a.number(1);
    if (!(spec.map_half >= 0)) a.fail(std::string("map must not be negative, got ") + a.text(1));
  } else if (a.is("fftol", 1)) {
    spec.fft_tolerance = a.number(1);
    if (!(spec.fft_tolerance > 0 && spec.fft_tolerance < 1e-3))
      a.fail("fftol must be in (0, 1e-3)");
  } else {
    return false;
  }
  return true;
}

CorrelationSpec CorrelationRequest::finish(const PeriodicPlane &plane) const {
  CorrelationSpec s = spec;
  s.plane = plane;
  try {
    s.components = parse_components(components);
  } catch (const std::invalid_argument &e) {
    KeywordArgs::fail(std::string("components: ") + e.what());
  }
  const double half = 0.5 * std::min(plane.lx, plane.ly);
  if (rmax >= 0 && nr > 0) KeywordArgs::fail("use either nr or rmax, not both");
  if (rmax > half * (1 + 1e-12))
    KeywordArgs::fail("rmax " + KeywordArgs::show(rmax) + " exceeds half the box (" +
                      KeywordArgs::show(half) + ")");
  if (nr > 0) {
    s.nr = static_cast<int>(nr);
  } else {
    const double upto = rmax >= 0 ? rmax : half;
    // a spacing beyond the range left r = 0 alone: a run measured C(0) only, and fitcorr said
    // so at the end ("1 r points; the fit needs 7"). rmax 0 asks for r = 0 alone on purpose.
    if (upto > 0 && s.dr > upto * (1 + 1e-12))
      KeywordArgs::fail("dr " + KeywordArgs::show(s.dr) + " exceeds " +
                        (rmax >= 0 ? "rmax " : "half the box, the default rmax, ") +
                        KeywordArgs::show(upto) + ": the r grid would hold r = 0 alone");
    // bounded as a double before the cast: a tiny dr would overflow the int
    const double points = std::floor(upto / s.dr + 1e-9) + 1;
    if (!(points <= kMaxCorrelationPoints)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "dr %g gives %.3g r points up to rmax %g, more than %.0f",
                    s.dr, points, upto, kMaxCorrelationPoints);
      KeywordArgs::fail(buf);
    }
    s.nr = static_cast<int>(points);
  }
  try {
    s.validate();
  } catch (const std::invalid_argument &e) {
    KeywordArgs::fail(e.what());
  }
  if (s.map_half > 0.5 * std::min(plane.lx, plane.ly) * (1 + 1e-12))
    KeywordArgs::fail("map " + KeywordArgs::show(s.map_half) + " exceeds half the box (" +
                      KeywordArgs::show(half) + ")");
  return s;
}

CorrelationColumns::CorrelationColumns(const std::vector<Component> &components)
    : ncomp_(static_cast<int>(components.size())) {
  for (const Component &c : components) used_[c.alpha] = true;
  per_lag_ = ncomp_ + used_[0] + used_[1];
}

void CorrelationSpec::validate() const {
  if (!(dr > 0) || !std::isfinite(dr)) throw std::invalid_argument("dr must be positive");
  if (nr < 1) throw std::invalid_argument("the r grid needs at least one point");
  if (nr > kMaxCorrelationPoints)
    throw std::invalid_argument("the r grid has " + std::to_string(nr) + " points, more than " +
                                std::to_string(static_cast<long>(kMaxCorrelationPoints)));
  if (!(width > 0) || !std::isfinite(width)) throw std::invalid_argument("width must be positive");
  if (!(plane.lx > 0 && plane.ly > 0))
    throw std::invalid_argument("the plane must have positive size");
  double half = 0.5 * std::min(plane.lx, plane.ly);
  if (rmax() > half * (1 + 1e-12))
    throw std::invalid_argument("rmax = " + KeywordArgs::show(rmax()) + " exceeds half the box (" +
                                KeywordArgs::show(half) + ")");
  // a kernel wider than the box correlates every grain with its own periodic images
  if (width > half)
    throw std::invalid_argument("width " + KeywordArgs::show(width) + " exceeds half the box (" +
                                KeywordArgs::show(half) + ")");
  if (components.empty()) throw std::invalid_argument("no components requested");
  if (!(tolerance > 0 && tolerance < 1) || !(fft_tolerance > 0 && fft_tolerance < 1))
    throw std::invalid_argument("tolerances must be in (0, 1)");
}

void CorrelationSums::reset(const CorrelationSpec &spec) {
  numerator.assign(spec.components.size() * spec.nr, 0.0);
  denominator.assign(2 * spec.nr, 0.0);
  mixed.assign(spec.mixed_sums ? numerator.size() : 0, 0.0);
  const size_t cells = spec.map_half > 0 ? static_cast<size_t>(map_grid(spec).cells()) : 0;
  map_numerator.assign(3 * cells, 0.0);
  map_denominator.assign(cells, 0.0);
  frames = 0;
}

void CorrelationSums::add(const CorrelationSums &o) {
  if (o.numerator.size() != numerator.size() || o.denominator.size() != denominator.size() ||
      o.mixed.size() != mixed.size())
    throw std::invalid_argument("correlation sums of different shapes");
  for (size_t i = 0; i < numerator.size(); ++i) numerator[i] += o.numerator[i];
  for (size_t i = 0; i < mixed.size(); ++i) mixed[i] += o.mixed[i];
  if (o.map_numerator.size() != map_numerator.size())
    throw std::invalid_argument("correlation maps of different shapes");
  for (size_t i = 0; i < map_numerator.size(); ++i) map_numerator[i] += o.map_numerator[i];
  for (size_t i = 0; i < map_denominator.size(); ++i) map_denominator[i] += o.map_denominator[i];
  for (size_t i = 0; i < denominator.size(); ++i) denominator[i] += o.denominator[i];
  frames += o.frames;
}

bool CorrelationSums::finite() const {
  for (double v : numerator)
    if (!std::isfinite(v)) return false;
  for (double v : denominator)
    if (!std::isfinite(v)) return false;
  for (double v : mixed)
    if (!std::isfinite(v)) return false;
  return true;
}

double CorrelationSums::correlation(const CorrelationSpec &spec, int c, int k) const {
  double den = denominator[spec.components[c].alpha * spec.nr + k];
  return den != 0 ? numerator[c * spec.nr + k] / den : NAN;
}

void Correlator::accumulate_many(const std::vector<double> &x, const std::vector<double> &y,
                                 const std::vector<const std::vector<Vec3> *> &us,
                                 const std::vector<CorrelationSums *> &sums) {
  for (size_t s = 0; s < us.size(); ++s) {
    LayerFrame f{x, y, *us[s]};
    accumulate(f, *sums[s]);
  }
}

double gaussian_cutoff(double tolerance) {
  return std::sqrt(2.0 * std::log(1.0 / tolerance));
}

Kernel choose_kernel(const CorrelationSpec &spec, long n) {
  if (!(fft_grid_cells(spec) <= kMaxFftCells)) return Kernel::direct;  // no such fft grid
  // Operation counts, weighted by the time per operation measured with bench/kernel_bench at
  // N = 420 on 20 d x 20 d with all six components (direct 17 ms, fft 0.74 ms per frame):
  // direct: ordered pairs inside the transverse strip x bins each pair reaches x (1 + components
  // of that direction); fft: deposition of each grain on S^2 grid points per field, plus the
  // transforms of the fields (density + one per velocity component used).
  const double cut = gaussian_cutoff(spec.tolerance) * spec.width;
  const double bins = std::min<double>(spec.nr, 2 * cut / spec.dr + 1);
  double direct = 0;
  for (int a = 0; a < 2; ++a) {
    int comps = 0;
    for (const Component &c : spec.components) comps += c.alpha == a;
    if (!comps) continue;
    double across = a == 0 ? spec.plane.ly : spec.plane.lx;
    double strip = std::min(1.0, 3.0 / std::max(1.0, std::floor(across / cut)));
    direct += double(n) * n * strip * bins * (1 + comps);
  }
  std::array<bool, 3> beta{false, false, false};
  for (const Component &c : spec.components) beta[c.beta] = true;
  const double fields = 1 + beta[0] + beta[1] + beta[2];
  const double h = fft_grid_spacing(spec);
  const double m = std::ceil(spec.plane.lx / h) * std::ceil(spec.plane.ly / h);
  const double support =
      2 * gaussian_cutoff(spec.fft_tolerance) * (spec.width / std::sqrt(2.0)) / h + 1;
  const double fft = n * support * support * fields + fields * m * std::log2(m) * 5;
  return 1.0 * direct <= 0.23 * fft ? Kernel::direct : Kernel::fft;
}

}  // namespace chutecorr
