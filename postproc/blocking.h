// How long must a resampled block be for its error bar to be honest? Consecutive blocks of a run
// file are correlated when the flow fluctuates slower than one block (1 tau0 by default); a
// bootstrap over single blocks then underestimates every error bar. The blocking analysis of
// Flyvbjerg & Petersen (J. Chem. Phys. 91, 461, 1989) finds the group length at which the
// standard error of the mean stops growing.
#pragma once
#include <vector>

namespace chutecorr {

struct BlockingResult {
  int group = 1;              // consecutive values per group at the plateau (or the longest tried)
  double standard_error = 0;  // of the series' mean, from groups of that length
  bool plateau = false;       // false: the error was still growing at the longest group tried
};

// Groups of 1, 2, 4, ... consecutive values while at least `min_groups` groups remain; the first
// length L at which the standard error of the mean from groups of 2L and of 4L (where there are
// enough) exceeds that of L by less than L's own statistical error, SE_L / sqrt(2 (n_L - 1)).
// A series shorter than 2 min_groups gives group 1 and plateau false.
BlockingResult blocking_analysis(const std::vector<double> &series, int min_groups = 8);

}  // namespace chutecorr
