// Table I of Baran et al. (2006): the paper's ten bulk-layer columns, for reference marks in
// fitcorr's figures (the validation's own copy with its sources is bench/validation/paper.json).
#pragma once
#include <cmath>

namespace fitcorr {

struct PaperColumn {
  double theta, h, phi_bulk, z_layer, vx, gammadot, inertial, lambda_yy;
};

inline const PaperColumn *paper_column(double theta, double h) {
  static const PaperColumn table[] = {
      {20.5, 40, .586, 25.0, 2.79, .096, .025, 1.36},
      {21, 20, .584, 11.5, .95, .101, .034, 1.40},
      {21, 40, .584, 25.0, 4.57, .144, .038, 1.34},
      {22, 40, .578, 25.0, 8.32, .258, .067, 1.24},
      {23, 20, .573, 11.5, 3.40, .286, .096, 1.18},
      {23, 40, .572, 25.0, 12.46, .390, .101, 1.17},
      {25, 20, .553, 11.5, 6.68, .556, .182, 1.02},
      {25, 40, .554, 25.0, 23.09, .730, .183, 1.00},
      {26, 20, .526, 11.5, 9.42, .820, .259, 0.84},
      {26, 40, .532, 25.0, 32.17, 1.053, .253, 0.86},
  };
  for (const PaperColumn &c : table)
    if (std::fabs(c.theta - theta) < 0.01 && std::fabs(c.h - h) < 0.5) return &c;
  return nullptr;
}

}  // namespace fitcorr
