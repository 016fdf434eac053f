// A fix's global record in a LAMMPS restart file, sealed so that a damaged one is told before
// anything past its head is read. LAMMPS hands Fix::restart() the record's bytes but not their
// number (Modify::read_restart reads the size and keeps only the bytes), so a count word read
// from the record itself decides how far the fix reads: a damaged count (1e12, NaN, -1) sent
// the reads of fix chute/base past the record, a segmentation fault or an abort (found by
// mutating restart files, session 22).
//
// Layout, in doubles: [count, kSealedRecordMark, count, body..., hash high, hash low], count
// being the number of doubles after the first. The count is read twice before any read beyond
// the first three; the hash (FNV-1a of the body's bytes, two exact 32-bit halves) then says
// whether the body is as written. A record without the mark is of an older chutecorr, whose
// records had no seal: nothing beyond its first three doubles is read.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace chutecorr {

// the records of fix chute/base and fix chute/history have at least three doubles in every
// layout they were ever written in, so reading the first three is always within the record
constexpr std::size_t kRecordHeadValues = 3;
constexpr double kSealedRecordMark = 8.25e300;

std::vector<double> seal_record(const std::vector<double> &body);

struct OpenedRecord {
  enum class Kind { sealed, older, damaged };
  Kind kind = Kind::damaged;
  std::vector<double> body;  // when sealed
  std::string why;           // when damaged: what is wrong, for the fix's error message
};

// `raw` is what LAMMPS passed to Fix::restart(); `max_body` the most values the fix could have
// written (its own bounds), so a count beyond it is damage, not a reason to read on.
OpenedRecord open_record(const double *raw, std::size_t max_body);

}  // namespace chutecorr
