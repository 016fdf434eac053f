// Layer selection and the paper's displacement velocities (Baran et al. 2006, Sec. II.B):
//   v^i(t) = (r^i(t) - r^i(t - dt)) / dt,   vbar(t) = sum_i v^i / N_layer,   u^i = v^i - vbar.
#pragma once
#include <array>
#include <string>
#include <vector>

namespace chutecorr {

using Vec3 = std::array<double, 3>;

struct LayerSpec {
  enum class Kind { bulk, surface };
  Kind kind = Kind::bulk;
  double zcenter = 0;        // bulk: centre of the layer (relative to the base top)
  double half = 0.5;         // bulk: grains whose centres lie within +-half of zcenter
  long surface_count = 400;  // surface: the grains with the largest z
  std::string describe() const;
  // compute chute/layer's keywords for the layer, "bulk zc half" and "surface N": true if the
  // current keyword was one of them (then read and checked; else ArgumentError).
  bool parse_keyword(class KeywordArgs &a);
};

// Indices (into z) of the grains in the layer. Surface ties are broken by index, so the choice is
// reproducible. z is measured from the same origin as zcenter.
std::vector<int> select_layer(const std::vector<double> &z, const LayerSpec &spec);

struct LayerVelocities {
  long count = 0;
  Vec3 mean{0, 0, 0};         // vbar
  Vec3 mean_square{0, 0, 0};  // <u_alpha^2> over the layer
  std::vector<Vec3> u;        // per grain, in the order given
};

// The layer's velocity fluctuations: u = v - vbar (the mean over the layer, if asked) and
// <u_alpha^2>. Applied to displacement velocities below, and to the grains' instantaneous
// velocities for the paper's <(u^inst)^2> (Table I).
LayerVelocities layer_fluctuations(std::vector<Vec3> v, bool subtract_instant_mean = true);

// From unwrapped positions now and dt earlier (same grains, same order). Mean subtraction:
// `instant` removes vbar(t) (the paper's); otherwise u = v.
LayerVelocities displacement_velocities(const std::vector<Vec3> &now, const std::vector<Vec3> &then,
                                        double dt, bool subtract_instant_mean = true);

}  // namespace chutecorr
