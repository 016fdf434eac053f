#include "layer.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "keyword_args.h"

namespace chutecorr {

std::string LayerSpec::describe() const {
  std::ostringstream s;
  if (kind == Kind::bulk)
    s << "bulk z " << zcenter << " half " << half;
  else
    s << "surface " << surface_count;
  return s.str();
}

bool LayerSpec::parse_keyword(KeywordArgs &a) {
  if (a.is("bulk", 2)) {
    kind = Kind::bulk;
    zcenter = a.number(1);
    half = a.number(2);
    if (!(half > 0))
      a.fail(std::string("bulk half-width must be positive and finite, and the centre finite; "
                         "got ") +
             a.text(1) + " " + a.text(2));
    return true;
  }
  if (a.is("surface", 1)) {
    kind = Kind::surface;
    surface_count = static_cast<long>(a.integer(1));
    if (surface_count <= 0) a.fail("surface count must be positive");
    return true;
  }
  return false;
}

std::vector<int> select_layer(const std::vector<double> &z, const LayerSpec &spec) {
  std::vector<int> idx;
  if (spec.kind == LayerSpec::Kind::bulk) {
    for (size_t i = 0; i < z.size(); ++i)
      if (std::fabs(z[i] - spec.zcenter) <= spec.half) idx.push_back(static_cast<int>(i));
    return idx;
  }
  idx.resize(z.size());
  std::iota(idx.begin(), idx.end(), 0);
  long n = std::min<long>(spec.surface_count, static_cast<long>(z.size()));
  auto higher = [&](int a, int b) { return z[a] > z[b] || (z[a] == z[b] && a < b); };
  std::partial_sort(idx.begin(), idx.begin() + n, idx.end(), higher);
  idx.resize(n);
  std::sort(idx.begin(), idx.end());
  return idx;
}

LayerVelocities displacement_velocities(const std::vector<Vec3> &now, const std::vector<Vec3> &then,
                                        double dt, bool subtract_instant_mean) {
  if (now.size() != then.size()) throw std::invalid_argument("now and then differ in size");
  if (!(dt > 0)) throw std::invalid_argument("dt must be positive");
  std::vector<Vec3> v(now.size());
  for (size_t i = 0; i < now.size(); ++i)
    for (int a = 0; a < 3; ++a) v[i][a] = (now[i][a] - then[i][a]) / dt;
  return layer_fluctuations(std::move(v), subtract_instant_mean);
}

LayerVelocities layer_fluctuations(std::vector<Vec3> v, bool subtract_instant_mean) {
  LayerVelocities out;
  out.count = static_cast<long>(v.size());
  out.u = std::move(v);
  for (const auto &u : out.u)
    for (int a = 0; a < 3; ++a) out.mean[a] += u[a];
  if (out.count == 0) return out;  // an empty layer: counts of 0, no NaN
  for (int a = 0; a < 3; ++a) out.mean[a] /= out.count;
  for (auto &u : out.u)
    for (int a = 0; a < 3; ++a) {
      if (subtract_instant_mean) u[a] -= out.mean[a];
      out.mean_square[a] += u[a] * u[a];
    }
  for (int a = 0; a < 3; ++a) out.mean_square[a] /= out.count;
  return out;
}

}  // namespace chutecorr
