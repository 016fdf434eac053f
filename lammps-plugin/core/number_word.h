// One word of text read as a number, the whole word: the one reader of numbers from text in
// keywords (KeywordArgs), data files (base_file.cpp) and fix ave/time output (fitcorr import).
// strtod, not >>: a stream stops at 'nan' or '1e400' (LAMMPS prints non-finite values so) and
// the word was then taken for a missing column; strtod reads them as what they are, NaN and inf,
// and a caller that needs a finite number refuses them with its own message.
#pragma once

#include <cstdlib>
#include <optional>

namespace chutecorr {

// The word's value (NaN or +-inf included), or nothing if any of the word is not a number.
inline std::optional<double> number_word(const char *word) {
  char *end = nullptr;
  const double v = std::strtod(word, &end);
  if (end == word || *end != '\0') return std::nullopt;
  return v;
}

}  // namespace chutecorr
