// Runs the LAMMPS the plugin was built for on a small input, in a fresh folder, and reads back
// what the input printed as "RESULT name value" lines.
#pragma once
#include <initializer_list>
#include <map>
#include <ostream>
#include <string>
#include <utility>

// The run's folder is removed with it unless CHUTECORR_KEEP_TEST_DIRS is set.
struct LmpRun {
  LmpRun() = default;
  LmpRun(LmpRun &&other) noexcept;
  LmpRun(const LmpRun &) = delete;
  LmpRun &operator=(const LmpRun &) = delete;
  ~LmpRun();

  int exit_code = -1;  // exit status; 128 + signal if killed by a signal
  std::string output;  // screen output (stdout and stderr)
  std::string dir;     // the folder it ran in
  std::map<std::string, double> results;
  bool crashed() const { return exit_code >= 128; }
  double result(const std::string &name) const;
};

// `input` is LAMMPS input text; "PLUGIN" in it is replaced by the plugin's path and "SOURCE" by the
// repository root. `vars` are extra command-line arguments, e.g. "-var theta 25".
// `wrapper` is put before the command, e.g. "timeout -s KILL 3".
LmpRun run_lmp(const std::string &input, int nprocs = 1, const std::string &vars = "",
               const std::string &wrapper = "");

// Input lines that print each {name, LAMMPS expression} as "RESULT name value" (15 digits),
// which run_lmp reads back into `results`.
std::string print_results(std::initializer_list<std::pair<const char *, const char *>> results);

// The common head of test inputs: plugin, sphere atoms, chute boundaries, x-y decomposition.
std::string chute_preamble(double lx, double ly, double zhi);

// A malformed input: it must end in a LAMMPS ERROR containing `message`, never in a crash.
struct BadInput {
  const char *name;
  std::string input;
  const char *message;
};
inline void PrintTo(const BadInput &b, std::ostream *os) {
  *os << b.name;
}
void expect_lammps_error(const LmpRun &r, const std::string &message);
