#include "restart_record.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "fnv1a.h"

namespace chutecorr {

namespace {
constexpr std::size_t kSealValues = 4;  // mark, count again, hash high, hash low

std::uint64_t body_hash(const double *body, std::size_t n) {
  return fnv1a(std::string_view(reinterpret_cast<const char *>(body), n * sizeof(double)));
}
bool whole_in(double v, double lo, double hi) {
  return v >= lo && v <= hi && std::floor(v) == v;
}
// the shortest of 15 or 17 digits that reads back as the value
std::string word(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.15g", v);
  if (std::strtod(text, nullptr) != v) std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}
}  // namespace

std::vector<double> seal_record(const std::vector<double> &body) {
  const double count = static_cast<double>(body.size() + kSealValues);
  std::vector<double> record{count, kSealedRecordMark, count};
  record.insert(record.end(), body.begin(), body.end());
  const std::uint64_t hash = body_hash(body.data(), body.size());
  record.push_back(static_cast<double>(hash >> 32));
  record.push_back(static_cast<double>(hash & 0xffffffffULL));
  return record;
}

OpenedRecord open_record(const double *raw, std::size_t max_body) {
  OpenedRecord r;
  if (raw[1] != kSealedRecordMark) {
    r.kind = OpenedRecord::Kind::older;
    return r;
  }
  const double count = raw[0];
  if (!(raw[2] == count)) {
    r.why = "its count of values is not repeated (" + word(count) + " and " + word(raw[2]) + ")";
    return r;
  }
  if (!whole_in(count, kSealValues, static_cast<double>(max_body + kSealValues))) {
    r.why = "its count of values, " + word(count) + ", is not a whole number from " +
            std::to_string(kSealValues) + " to " + std::to_string(max_body + kSealValues);
    return r;
  }
  const std::size_t n = static_cast<std::size_t>(count) - kSealValues;
  const double *body = raw + kRecordHeadValues;
  const double high = body[n], low = body[n + 1];
  const std::uint64_t hash = body_hash(body, n);
  if (!whole_in(high, 0, 4294967295.0) || !whole_in(low, 0, 4294967295.0) ||
      ((static_cast<std::uint64_t>(high) << 32) | static_cast<std::uint64_t>(low)) != hash) {
    r.why = "its " + std::to_string(n) + " values do not match their checksum";
    return r;
  }
  r.kind = OpenedRecord::Kind::sealed;
  r.body.assign(body, body + n);
  return r;
}

}  // namespace chutecorr
