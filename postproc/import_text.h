// Run files from LAMMPS text output, for users who accumulate compute chute/corr with
// fix ave/time (mode vector) and profiles with fix ave/chunk instead of fix chute/h5.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "runfile.h"

namespace fitcorr {

struct TextImport {
  std::string corr_file;           // fix ave/time ... c_CORR[*] mode vector file FILE
  std::vector<double> lags_steps;  // the lags of the compute chute/layer, in steps
  std::string components = "all";  // as given to compute chute/corr
  double dt = 1e-4;
  double theta = 0, z_layer = 0, g = 1;
  double area = NAN;  // not given: the file has no area attribute (an area of 0 is unreadable)
  std::string profile_file;   // optional: fix ave/chunk over bin/1d z with Ncount and vx
  int profile_vx_column = 4;  // 1-based column of v_x in the chunk rows (3 is Ncount)
  // the chunks' bin: NAN takes it from the profile's centres (Coord1), which it must match
  double profile_bin = NAN;
  double diameter = 1.0;
};

// Each output of fix ave/time becomes one block (its values are averages, so each counts as one
// sample: ratios of sums are unchanged). Profiles: their time average is given to every block.
// Throws chutecorr::RunFileError with the line that could not be read.
chutecorr::RunFile import_text(const TextImport &in);

}  // namespace fitcorr
