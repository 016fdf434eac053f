// One word of text read as a number, the whole word: the one reader of numbers from text in
// keywords (KeywordArgs), data files (base_file.cpp) and fix ave/time output (fitcorr import).
// strtod, not >>: a stream stops at 'nan' or '1e400' (LAMMPS prints non-finite values so) and
// the word was then taken for a missing column; strtod reads them as what they are, NaN and inf,
// and a caller that needs a finite number refuses them with its own message.
#pragma once

#include <cstdlib>
#include <optional>
#include <string>

namespace chutecorr {

// The word's value (NaN or +-inf included), or nothing if any of the word is not a number.
inline std::optional<double> number_word(const char *word) {
  char *end = nullptr;
  const double v = std::strtod(word, &end);
  if (end == word || *end != '\0') return std::nullopt;
  return v;
}

// Why a script variable's text is not a number LAMMPS's formulas can take ("" when it is): a
// finite number, or arithmetic of finite numbers such as 2*10 or (1e-4)/2. A word in a formula is
// taken by LAMMPS for a thermo keyword, and before the box exists it ends in "Variable
// evaluation before simulation box is defined", naming neither the word nor the -var it came
// from (`-var h nan`); a number beyond a double's range is inf without a word (`-var dt 1e400`).
// Checked by command chute/numbers before any of them is used.
std::string why_not_arithmetic(const std::string &text);

}  // namespace chutecorr
