#include "stationarity.h"

#include <algorithm>
#include <cmath>

#include "keyword_args.h"

namespace chutecorr {

Drift window_drift(const std::vector<double> &steps, const std::vector<double> &values,
                   int blocks) {
  Drift d;
  const size_t n = steps.size() / static_cast<size_t>(blocks);
  if (n < 2 || values.size() != steps.size()) return d;
  std::vector<double> t(blocks), m(blocks);
  for (int b = 0; b < blocks; ++b) {
    double st = 0, sv = 0;
    for (size_t i = b * n; i < (b + 1) * n; ++i) {
      st += steps[i];
      sv += values[i];
    }
    t[b] = st / n;
    m[b] = sv / n;
  }
  double tbar = 0, mbar = 0;
  for (int b = 0; b < blocks; ++b) {
    tbar += t[b] / blocks;
    mbar += m[b] / blocks;
  }
  double stt = 0, sty = 0;
  for (int b = 0; b < blocks; ++b) {
    stt += (t[b] - tbar) * (t[b] - tbar);
    sty += (t[b] - tbar) * (m[b] - mbar);
  }
  if (!(stt > 0) || mbar == 0) return d;
  const double slope = sty / stt;
  double rss = 0;
  for (int b = 0; b < blocks; ++b) {
    double r = m[b] - (mbar + slope * (t[b] - tbar));
    rss += r * r;
  }
  const double se = std::sqrt(rss / (blocks - 2) / stt);
  const double width = steps.back() - steps.front();
  d.drift = slope * width / mbar;
  d.drift_se = se * width / std::fabs(mbar);
  d.mean = mbar;
  d.ok = true;
  return d;
}

StationarityMonitor::StationarityMonitor(double window_steps, int quantities, double limit)
    : window_(window_steps), limit_(limit), nq_(quantities), values_(quantities) {}

void StationarityMonitor::add(std::int64_t step, const std::vector<double> &values) {
  if (!steps_.empty() && static_cast<double>(step) <= steps_.back()) clear();
  steps_.push_back(static_cast<double>(step));
  for (int q = 0; q < nq_; ++q) values_[q].push_back(values[q]);
  // keep one sample older than the window, so that a full window is recognised
  size_t drop = 0;
  while (drop + 1 < steps_.size() && steps_.back() - steps_[drop + 1] >= window_) ++drop;
  if (drop) {
    steps_.erase(steps_.begin(), steps_.begin() + drop);
    for (auto &v : values_) v.erase(v.begin(), v.begin() + drop);
  }
}

void StationarityMonitor::clear() {
  steps_.clear();
  for (auto &v : values_) v.clear();
}

bool StationarityMonitor::full() const {
  return steps_.size() >= kMinStationaritySamples && steps_.back() - steps_.front() >= window_;
}

Drift StationarityMonitor::drift(int q) const {
  if (!full()) return {};
  return window_drift(steps_, values_[q]);
}

Stationarity StationarityMonitor::verdict() const {
  if (!full()) return Stationarity::unknown;
  Stationarity v = Stationarity::stationary;
  for (int q = 0; q < nq_; ++q) {
    Drift d = drift(q);
    if (!d.ok) return Stationarity::unknown;
    if (std::fabs(d.drift) >= limit_) {
      if (std::fabs(d.drift) > 2 * d.drift_se) return Stationarity::relaxing;
      v = Stationarity::unknown;
    }
  }
  return v;
}

std::vector<double> StationarityMonitor::pack() const {
  std::vector<double> flat;
  flat.reserve(steps_.size() * (1 + nq_));
  for (size_t i = 0; i < steps_.size(); ++i) {
    flat.push_back(steps_[i]);
    for (int q = 0; q < nq_; ++q) flat.push_back(values_[q][i]);
  }
  return flat;
}

void StationarityMonitor::unpack(const std::vector<double> &flat) {
  clear();
  const size_t stride = 1 + nq_;
  for (size_t i = 0; i + stride <= flat.size(); i += stride) {
    steps_.push_back(flat[i]);
    for (int q = 0; q < nq_; ++q) values_[q].push_back(flat[i + 1 + q]);
  }
}

double stationarity_window_steps(double height, double dt) {
  const double h = std::max(height, 1.0);
  return 200.0 * (h / 20.0) * (h / 20.0) / dt;
}

bool StationarityOptions::parse_keyword(KeywordArgs &a) {
  if (!a.is("stationary", 2)) return false;
  const std::string message =
      std::string(
          "stationary needs a window of 0 (from h) .. 1e12 steps and a limit in (0, 1), "
          "got ") +
      a.text(1) + " " + a.text(2);
  window = a.number_or(1, message);
  limit = a.number_or(2, message);
  if (!(window >= 0) || window > 1e12 || !(limit > 0 && limit < 1)) a.fail(message);
  return true;
}

}  // namespace chutecorr
