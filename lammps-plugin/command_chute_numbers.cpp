#include "command_chute_numbers.h"

#include <string>

#include "error.h"
#include "input.h"
#include "number_word.h"
#include "variable.h"

using namespace LAMMPS_NS;

void CommandChuteNumbers::command(int narg, char **arg) {
  if (narg < 1) error->all(FLERR, "Illegal chute/numbers command: expected variable names");
  for (int i = 0; i < narg; ++i) {
    const std::string name = arg[i];
    const int ivar = input->variable->find(arg[i]);
    if (ivar < 0) error->all(FLERR, "chute/numbers: no variable " + name + " is defined");
    // an equal-style variable is a formula: LAMMPS evaluates it, and its errors are its own
    if (input->variable->equalstyle(ivar)) continue;
    const char *text = input->variable->retrieve(arg[i]);
    if (text == nullptr)
      error->all(FLERR, "chute/numbers: variable " + name + " holds no text to read as a number");
    const std::string why = chutecorr::why_not_arithmetic(text);
    if (!why.empty())
      error->all(FLERR,
                 "chute/numbers: variable " + name + " is '" + std::string(text) + "': " + why);
  }
}
