// The argument helper of every chutecorr style: walks a LAMMPS-style list of optional
// "keyword value ..." groups one keyword at a time. Models parse their own keywords from it, as
// LAMMPS's granular models parse their slice of fix wall/gran's arguments
// (src/GRANULAR/fix_wall_gran.cpp): e.g. LayerSpec::parse_keyword. Every error is an
// ArgumentError whose message names the keyword; the style turns it into error->all with its own
// prefix ("Compute chute/corr: dr must be positive, got -1").
#pragma once
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace chutecorr {

struct ArgumentError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

class KeywordArgs {
 public:
  // arg[first .. narg-1] are the keywords and their values
  KeywordArgs(int narg, char **arg, int first) : narg_(narg), arg_(arg), next_(first) {}
  // Moves to the next keyword, past the values of the one before; false at the end.
  bool next();
  const char *keyword() const { return arg_[at_]; }
  // True if the current keyword is `name`, which then must have `nvalues` values after it.
  bool is(const char *name, int nvalues);
  // Value i (1-based) of the current keyword, as text or converted. Numbers must be finite and
  // the whole value a number ("Expected floating point parameter instead of 'x'", as LAMMPS's own
  // utils::numeric says).
  const char *text(int i) const { return arg_[at_ + i]; }
  double number(int i) const;
  // A positional value (not after a keyword), `name` for the message.
  static double number_of(const char *text, const std::string &name);
  static long long integer_of(const char *text, const std::string &name);
  long long integer(int i) const;
  // The same with `message` for any error: for keywords whose values are checked together.
  double number_or(int i, const std::string &message) const;
  long long integer_or(int i, const std::string &message) const;
  // A value that must be one of `options`: its index; else "K must be a, b or c, got v".
  int choice(int i, std::initializer_list<const char *> options) const;
  bool yes_no(int i) const { return choice(i, {"yes", "no"}) == 0; }
  // For a keyword with a variable number of values (lags): whether value i exists, and how
  // many values the keyword took in the end.
  bool has(int i) const { return at_ + i < narg_; }
  void take(int nvalues) { next_ = at_ + 1 + nvalues; }
  [[noreturn]] void unknown() const;  // "unknown keyword K"
  // In a unit style other than lj, the style's keywords whose defaults are lengths, speeds or
  // masses in the paper's d = m = g = 1 must be given (they stood as they are: a 0.4 m kernel,
  // g = 1 m/s^2 in units si). Each entry of `needed` is satisfied by any one of its keywords
  // (bulk or surface); an error names those not given.
  void require_unless_lj(const char *unit_style,
                         std::initializer_list<std::initializer_list<const char *>> needed) const;
  [[noreturn]] static void fail(const std::string &message) { throw ArgumentError(message); }
  // A number as error messages print it (shortest of %g and the argument's text).
  static std::string show(double v);

 private:
  int narg_;
  char **arg_;
  int at_ = -1, next_;
  std::vector<std::string> given_;  // the keywords matched so far
};

}  // namespace chutecorr
