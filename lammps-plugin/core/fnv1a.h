// A 64-bit FNV-1a hash of bytes: a stable name for a byte string (the same in every process,
// build and version, unlike std::hash), used where a record must be recognised again later.
#pragma once

#include <cstdint>
#include <string_view>

namespace chutecorr {

inline std::uint64_t fnv1a(std::string_view bytes) {
  std::uint64_t hash = 1469598103934665603ULL;
  for (unsigned char c : bytes) hash = (hash ^ c) * 1099511628211ULL;
  return hash;
}

}  // namespace chutecorr
