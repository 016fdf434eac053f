#include "number_word.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

namespace chutecorr {

std::string why_not_arithmetic(const std::string &text) {
  // the operators and parentheses of LAMMPS's equal-style formulas (Variable::evaluate)
  static const char *const kOperators = "+-*/^%()<>=!&|";
  static const char *const kNotANumber =
      "not a number (a number, or arithmetic of numbers such as 2*10)";
  bool any_number = false;
  for (const char *p = text.c_str(); *p != '\0';) {
    const unsigned char c = static_cast<unsigned char>(*p);
    if (std::isspace(c) || std::strchr(kOperators, c) != nullptr) {
      ++p;
    } else if (std::isdigit(c) || c == '.') {
      char *end = nullptr;
      const double v = std::strtod(p, &end);
      const std::string token(p, end > p ? static_cast<size_t>(end - p) : 1);
      // strtod also reads hexadecimal (0x10, 0x1p3), which LAMMPS's formulas do not
      if (end == p || token.find_first_of("xXpP") != std::string::npos) return kNotANumber;
      if (!std::isfinite(v)) return token + " is beyond the range of a double";
      any_number = true;
      p = end;
    } else {
      return kNotANumber;
    }
  }
  if (!any_number)
    return text.find_first_not_of(" \t\n\r") == std::string::npos ? "empty, not a number"
                                                                  : kNotANumber;
  return "";
}

}  // namespace chutecorr
