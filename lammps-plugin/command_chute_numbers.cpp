#include "command_chute_numbers.h"

#include <string>

#include "error.h"
#include "number_word.h"
#include "script_variable.h"

using namespace LAMMPS_NS;

void CommandChuteNumbers::command(int narg, char **arg) {
  if (narg < 1) error->all(FLERR, "Illegal chute/numbers command: expected variable names");
  for (int i = 0; i < narg; ++i) {
    const char *text = chutecorr::script_variable_text(input, error, "chute/numbers", arg[i]);
    if (text == nullptr) continue;
    const std::string why = chutecorr::why_not_arithmetic(text);
    if (!why.empty())
      error->all(FLERR, "chute/numbers: variable " + std::string(arg[i]) + " is '" +
                            std::string(text) + "': " + why);
  }
}
