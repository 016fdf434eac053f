// Geometry shared by all of chutecorr: spheres and the periodic x-y plane of the chute.
#pragma once
#include <cmath>

namespace chutecorr {

struct Sphere {
  double x = 0, y = 0, z = 0;
  double diameter = 1;
};

// The chute is periodic in x (downslope) and y (spanwise); z is normal to the base.
struct PeriodicPlane {
  double xlo = 0, ylo = 0;
  double lx = 1, ly = 1;

  double area() const { return lx * ly; }
  // Minimum-image separation along one periodic axis of length l.
  static double minimum_image(double d, double l) { return d - l * std::nearbyint(d / l); }
  double dx(double a, double b) const { return minimum_image(a - b, lx); }
  double dy(double a, double b) const { return minimum_image(a - b, ly); }
  // Wrap a coordinate into [lo, lo + l).
  static double wrap(double c, double lo, double l) {
    double w = c - l * std::floor((c - lo) / l);
    return w >= lo + l ? lo : w;  // guard against round-off at the upper edge
  }
};

}  // namespace chutecorr
