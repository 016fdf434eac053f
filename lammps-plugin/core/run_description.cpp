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

const std::vector<std::string> &RunDescription::per_block_names() {
  static const std::vector<std::string> names = {
      "grains_below_base_max", "stationarity_verdict", "drift_per_1e6_h",  "drift_per_1e6_h_err",
      "drift_per_1e6_vx",      "drift_per_1e6_vx_err", "drift_per_1e6_ke", "drift_per_1e6_ke_err"};
  return names;
}

}  // namespace chutecorr
