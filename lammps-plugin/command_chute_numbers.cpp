#include "command_chute_numbers.h"

#include <cmath>
#include <string>

#include "error.h"
#include "lammps_compat.h"
#include "number_word.h"
#include "script_variable.h"
#include "variable.h"

using namespace LAMMPS_NS;

void CommandChuteNumbers::command(int narg, char **arg) {
  // inputs/chute.in's first plugin command: from here on, an error->one of LAMMPS's own commands
  // that follow (read_restart of a missing file, replicate beyond memory) keeps its message in a
  // pipe and in the log; before, only Open MPI's "MPI_ABORT was invoked" reached them, as fix
  // chute/base's init (which does the same) comes later in the script
  chutecorr::compat::keep_last_words(lmp);
  if (narg < 1) error->all(FLERR, "Illegal chute/numbers command: expected variable names");
  for (int i = 0; i < narg; ++i) {
    const char *text = chutecorr::script_variable_text(input, error, "chute/numbers", arg[i]);
    if (text == nullptr) continue;
    const std::string why = chutecorr::why_not_arithmetic(text);
    if (!why.empty())
      error->all(FLERR, "chute/numbers: variable " + std::string(arg[i]) + " is '" +
                            std::string(text) + "': " + why);
    // arithmetic of finite numbers can still leave a double's range (1e308*10): evaluated here
    // by LAMMPS's own formula reader (a word-free formula needs no box), as the script will
    const double value = input->variable->compute_equal(text);
    if (!std::isfinite(value))
      error->all(FLERR, "chute/numbers: variable " + std::string(arg[i]) + " is '" +
                            std::string(text) + "': it evaluates to " + std::to_string(value));
  }
}
