#include "keyword_args.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "number_word.h"

namespace chutecorr {

bool KeywordArgs::next() {
  if (next_ >= narg_) return false;
  at_ = next_++;
  return true;
}

bool KeywordArgs::is(const char *name, int nvalues) {
  if (std::strcmp(keyword(), name) != 0) return false;
  if (at_ + nvalues >= narg_)
    fail(std::string("keyword ") + name + " needs " + std::to_string(nvalues) + " value(s)");
  next_ = at_ + 1 + nvalues;
  given_.emplace_back(name);
  return true;
}

void KeywordArgs::require_unless_lj(
    const char *unit_style,
    std::initializer_list<std::initializer_list<const char *>> needed) const {
  if (std::strcmp(unit_style, "lj") == 0) return;
  std::string missing;
  for (const auto &any_of : needed) {
    bool found = false;
    std::string names;
    for (const char *name : any_of) {
      found = found || std::find(given_.begin(), given_.end(), name) != given_.end();
      names += (names.empty() ? "" : " or ") + std::string(name);
    }
    if (!found) missing += (missing.empty() ? "" : ", ") + names;
  }
  if (!missing.empty())
    fail(std::string("in units ") + unit_style + " give " + missing +
         " (the defaults are in the paper's d = m = g = 1 of units lj)");
}

double KeywordArgs::number(int i) const {
  return number_of(text(i), keyword());
}

double KeywordArgs::number_of(const char *s, const std::string &name) {
  const std::optional<double> v = number_word(s);
  if (!v || !std::isfinite(*v))
    fail(name + ": Expected floating point parameter instead of '" + s + "'");
  return *v;
}

long long KeywordArgs::integer(int i) const {
  return integer_of(text(i), keyword());
}

long long KeywordArgs::integer_of(const char *s, const std::string &name) {
  char *end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s, &end, 10);
  if (end == s || *end != '\0') fail(name + ": Expected integer parameter instead of '" + s + "'");
  if (errno == ERANGE) fail(name + ": " + s + " is out of range");
  return v;
}

double KeywordArgs::number_or(int i, const std::string &message) const {
  try {
    return number(i);
  } catch (const ArgumentError &) {
    fail(message);
  }
}

long long KeywordArgs::integer_or(int i, const std::string &message) const {
  try {
    return integer(i);
  } catch (const ArgumentError &) {
    fail(message);
  }
}

int KeywordArgs::choice(int i, std::initializer_list<const char *> options) const {
  int k = 0;
  std::string list;
  for (const char *o : options) {
    if (std::strcmp(text(i), o) == 0) return k;
    list += (k == 0 ? "" : k + 1 == static_cast<int>(options.size()) ? " or " : ", ");
    list += o;
    ++k;
  }
  fail(std::string(keyword()) + " must be " + list + ", got " + text(i));
}

std::string KeywordArgs::show(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

void KeywordArgs::unknown() const {
  // an empty word (a variable that expanded to nothing, or '' in the input) said nothing
  if (keyword()[0] == '\0') fail("an empty word ('') where a keyword belongs");
  fail(std::string("unknown keyword ") + keyword());
}

}  // namespace chutecorr
