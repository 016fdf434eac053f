#include "run_description.h"

#include <algorithm>
#include <cmath>

#include "keyword_args.h"

namespace chutecorr {

using namespace run_description_detail;

RunMetadata RunDescription::to_metadata() const {
  RunMetadata m;
  for (const Field &f : fields()) {
    if (f.kind == Kind::number && std::isfinite(this->*f.number))
      m.numbers[f.name] = this->*f.number;
    else if (f.kind == Kind::string && !(this->*f.string).empty())
      m.strings[f.name] = this->*f.string;
    else if (f.kind == Kind::array && !(this->*f.array).empty())
      m.arrays[f.name] = this->*f.array;
  }
  for (const auto &[k, v] : user) m.numbers[k] = v;
  return m;
}

RunDescription RunDescription::from_metadata(const RunMetadata &m) {
  RunDescription d;
  for (const Field &f : fields()) {
    if (f.kind == Kind::number) {
      auto it = m.numbers.find(f.name);
      if (it != m.numbers.end()) d.*f.number = it->second;
    } else if (f.kind == Kind::string) {
      auto it = m.strings.find(f.name);
      if (it != m.strings.end()) d.*f.string = it->second;
    } else {
      auto it = m.arrays.find(f.name);
      if (it != m.arrays.end()) d.*f.array = it->second;
    }
  }
  for (const auto &[k, v] : m.numbers)
    if (!is_reserved(k)) d.user[k] = v;
  return d;
}

double RunDescription::user_number(const std::string &name, double missing) const {
  auto it = user.find(name);
  return it == user.end() ? missing : it->second;
}

bool RunDescription::is_reserved(const std::string &name) {
  if (name == "schema_version" || name == "shape") return true;
  for (const Field &f : fields())
    if (name == f.name) return true;
  return false;
}

const std::vector<std::string> &RunDescription::measurement_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Field &f : fields())
      if (f.measurement) n.push_back(f.name);
    return n;
  }();
  return names;
}

MeasurementDifference measurement_difference(const RunMetadata &first, const RunMetadata &second,
                                             const std::vector<std::string> &except) {
  for (const std::string &k : RunDescription::measurement_names()) {
    if (std::find(except.begin(), except.end(), k) != except.end()) continue;
    auto a = first.numbers.find(k), b = second.numbers.find(k);
    if (a != first.numbers.end() && b != second.numbers.end() &&
        std::fabs(a->second - b->second) > 1e-12 * std::max(1.0, std::fabs(a->second)))
      return {k, KeywordArgs::show(a->second), KeywordArgs::show(b->second), false};
    auto sa = first.strings.find(k), sb = second.strings.find(k);
    if (sa != first.strings.end() && sb != second.strings.end() && sa->second != sb->second)
      return {k, sa->second, sb->second, false};
    auto aa = first.arrays.find(k), ab = second.arrays.find(k);
    if (aa != first.arrays.end() && ab != second.arrays.end() && aa->second != ab->second)
      return {k, "", "", true};
  }
  return {};
}

void check_description(const RunMetadata &m, const BlockShape &shape) {
  static const char *const kinds[] = {"a number", "a string", "an array of numbers"};
  for (const Field &f : fields()) {
    const bool as_number = m.numbers.count(f.name) > 0, as_string = m.strings.count(f.name) > 0,
               as_array = m.arrays.count(f.name) > 0;
    const bool right = f.kind == Kind::number   ? as_number
                       : f.kind == Kind::string ? as_string
                                                : as_array;
    if ((as_number || as_string || as_array) && !right)
      throw RunFileError("attribute " + std::string(f.name) + " must be " +
                         kinds[static_cast<int>(f.kind)]);
  }
  auto fail = [](const std::string &name, const std::string &what, double v) {
    throw RunFileError("attribute " + name + " must be " + what + ", got " + KeywordArgs::show(v));
  };
  auto positive = [&](const char *name) {
    auto it = m.numbers.find(name);
    if (it != m.numbers.end() && !(it->second > 0 && std::isfinite(it->second)))
      fail(name, "positive", it->second);
  };
  for (const char *name :
       {"dt", "every", "samples_per_block", "dr", "width", "area", "g", "diameter", "hist_range",
        "tolerance", "fft_tolerance", "map_dx", "map_dy", "h"})
    positive(name);
  if (shape.nz > 0) positive("profile_bin");
  for (const char *name : {"layer_half", "snapshots", "frames", "grains_below_base_max",
                           "grains_above_profiles_max"}) {
    auto it = m.numbers.find(name);
    if (it != m.numbers.end() && !(it->second >= 0 && std::isfinite(it->second)))
      fail(name, "zero or positive", it->second);
  }
  // (after the checks above, whose messages are more particular) No writer stores a non-finite
  // number (to_metadata leaves a NaN out, keywords refuse one), and a NaN that the analysis reads
  // left its results null without a word (profile_zlo nan: every I, gdot and lambda_yy null, exit
  // 0): such a number is damage, user attributes' too.
  for (const auto &[name, v] : m.numbers)
    if (!std::isfinite(v)) fail(name, "a finite number", v);
  for (const auto &[name, values] : m.arrays)
    for (double v : values)
      if (!std::isfinite(v)) fail(name, "finite numbers", v);
  // counts of steps, samples and grains (every 0.5 was read as a sample every half step)
  for (const char *name :
       {"every", "samples_per_block", "snapshots", "frames", "layer_surface_count",
        "grains_below_base_max", "grains_above_profiles_max"}) {
    auto it = m.numbers.find(name);
    if (it != m.numbers.end() && it->second != std::floor(it->second))
      fail(name, "a whole number", it->second);
  }
  auto surface = m.numbers.find("layer_is_surface");
  if (surface != m.numbers.end() && surface->second != 0 && surface->second != 1)
    fail("layer_is_surface", "0 or 1", surface->second);
  // phi divides by the area, and fix chute/h5 writes the box's x y extent as it: another area
  // (area 0.5 in a 20 x 20 box) scaled phi_bulk and I silently
  auto box = m.arrays.find("box");
  if (box != m.arrays.end()) {
    const std::vector<double> &b = box->second;
    if (b.size() != 6 || !(b[1] > b[0] && b[3] > b[2] && b[5] > b[4]))
      throw RunFileError("attribute box must be xlo xhi ylo yhi zlo zhi, each lo below its hi");
    auto area = m.numbers.find("area");
    const double xy = (b[1] - b[0]) * (b[3] - b[2]);
    if (area != m.numbers.end() && !(std::fabs(area->second - xy) <= 1e-9 * xy))
      fail("area", "the box's x y extent " + KeywordArgs::show(xy), area->second);
  }
  auto theta = m.numbers.find("theta");
  if (theta != m.numbers.end() && !(std::fabs(theta->second) < 90))
    fail("theta", "an angle in (-90, 90) degrees", theta->second);
  auto comps = m.strings.find("components");  // "xx,xy,...": separation x|y, velocity x|y|z
  if (comps != m.strings.end()) {
    const std::string &c = comps->second;
    bool ok = (c.size() + 1) % 3 == 0 && static_cast<int>((c.size() + 1) / 3) == shape.ncomp;
    for (size_t p = 0; ok && p < c.size(); p += 3)
      ok = (c[p] == 'x' || c[p] == 'y') &&
           (c[p + 1] == 'x' || c[p + 1] == 'y' || c[p + 1] == 'z') &&
           (p + 2 == c.size() || c[p + 2] == ',');
    if (!ok)
      throw RunFileError("attribute components must list the shape's " +
                         std::to_string(shape.ncomp) + " components as xx,xy,..., got '" + c + "'");
  }
  auto nr = m.numbers.find("nr");
  if (nr != m.numbers.end() && nr->second != shape.nr)
    fail("nr", "the shape's " + std::to_string(shape.nr) + " r points", nr->second);
  for (const char *name : {"lags_steps", "lags_tau"}) {
    auto it = m.arrays.find(name);
    if (it == m.arrays.end()) continue;
    if (static_cast<int>(it->second.size()) != shape.nlags)
      throw RunFileError("attribute " + std::string(name) + " has " +
                         std::to_string(it->second.size()) + " entries for the shape's " +
                         std::to_string(shape.nlags) + " lags");
    for (double v : it->second)
      if (!(v > 0 && std::isfinite(v))) fail(name, "positive lags", v);
    // the strain interpolation between neighbouring lags needs them in increasing order
    for (size_t l = 1; l < it->second.size(); ++l)
      if (!(it->second[l] > it->second[l - 1]))
        fail(name, "increasing (each lag once)", it->second[l]);
  }
  // the strain of a lag is gdot x lags_tau, and the steps name it: one without the other (dt
  // 0.5 with lags_tau of dt 1e-4) gave strains of another run, exit 0
  auto steps = m.arrays.find("lags_steps"), tau = m.arrays.find("lags_tau");
  auto dt = m.numbers.find("dt");
  if (steps != m.arrays.end() && tau != m.arrays.end() && dt != m.numbers.end())
    for (size_t l = 0; l < tau->second.size(); ++l) {
      const double t = steps->second[l] * dt->second;
      if (!(std::fabs(tau->second[l] - t) <= 1e-9 * t))
        throw RunFileError("attribute lags_tau must be lags_steps x dt: lag " +
                           std::to_string(l + 1) + " is " + KeywordArgs::show(steps->second[l]) +
                           " steps x " + KeywordArgs::show(dt->second) + " = " +
                           KeywordArgs::show(t) + ", got " + KeywordArgs::show(tau->second[l]));
    }
}

const std::vector<std::string> &RunDescription::per_block_names() {
  static const std::vector<std::string> names = {
      "grains_below_base_max", "stationarity_verdict", "drift_per_1e6_h",
      "drift_per_1e6_h_err",   "drift_per_1e6_vx",     "drift_per_1e6_vx_err",
      "drift_per_1e6_ke",      "drift_per_1e6_ke_err", "grains_above_profiles_max"};
  return names;
}

}  // namespace chutecorr
