#include "blocking.h"

#include <cmath>

namespace chutecorr {

namespace {

struct Level {
  int group;
  double se, se_err;
};

// Standard error of the mean from non-overlapping groups of `group` values (a trailing partial
// group is left out), with its own statistical error.
Level level(const std::vector<double> &x, int group) {
  const size_t n = x.size() / static_cast<size_t>(group);
  std::vector<double> means(n, 0.0);
  for (size_t g = 0; g < n; ++g) {
    for (int k = 0; k < group; ++k) means[g] += x[g * static_cast<size_t>(group) + k];
    means[g] /= group;
  }
  double mean = 0;
  for (double m : means) mean += m;
  mean /= static_cast<double>(n);
  double var = 0;
  for (double m : means) var += (m - mean) * (m - mean);
  var /= static_cast<double>(n - 1);
  double se = std::sqrt(var / static_cast<double>(n));
  return {group, se, se / std::sqrt(2.0 * static_cast<double>(n - 1))};
}

}  // namespace

BlockingResult blocking_analysis(const std::vector<double> &series, int min_groups) {
  if (min_groups < 2) min_groups = 2;
  std::vector<Level> levels;
  for (int g = 1; series.size() / static_cast<size_t>(g) >= static_cast<size_t>(min_groups); g *= 2)
    levels.push_back(level(series, g));
  if (levels.empty()) return {};
  for (size_t i = 0; i + 1 < levels.size(); ++i) {
    const Level &l = levels[i];
    bool flat = true;
    for (size_t j = i + 1; j < levels.size() && j <= i + 2; ++j)
      if (levels[j].se > l.se + l.se_err) flat = false;
    if (flat) return {l.group, l.se, true};
  }
  return {levels.back().group, levels.back().se, false};
}

}  // namespace chutecorr
