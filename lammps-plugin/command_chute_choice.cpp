#include "command_chute_choice.h"

#include <string>

#include "error.h"
#include "lammps_compat.h"
#include "script_variable.h"

using namespace LAMMPS_NS;

void CommandChuteChoice::command(int narg, char **arg) {
  chutecorr::compat::keep_last_words(lmp);  // as chute/numbers does: LAMMPS's later error->one said
  if (narg < 2)
    error->all(FLERR, "Illegal chute/choice command: expected a variable name and its words");
  const char *text = chutecorr::script_variable_text(input, error, "chute/choice", arg[0]);
  if (text == nullptr) return;
  std::string words;
  for (int i = 1; i < narg; ++i) {
    if (std::string(text) == arg[i]) return;
    words += (i > 1 ? ", " : "") + std::string(arg[i]);
  }
  error->all(FLERR, "chute/choice: variable " + std::string(arg[0]) + " is '" + std::string(text) +
                        "': not one of " + words);
}
