/* The text a script variable holds, for the commands that check it (chute/numbers,
   chute/choice): an undefined name or a variable without text (atom, vector style) is an error
   naming the command and the variable; an equal-style variable is a formula that LAMMPS
   evaluates itself, with its own errors, and gives nullptr (nothing to check). */
#pragma once

#include <string>

#include "error.h"
#include "input.h"
#include "variable.h"

namespace chutecorr {

inline const char *script_variable_text(LAMMPS_NS::Input *input, LAMMPS_NS::Error *error,
                                        const std::string &command, char *name) {
  const int ivar = input->variable->find(name);
  if (ivar < 0) error->all(FLERR, command + ": no variable " + std::string(name) + " is defined");
  if (input->variable->equalstyle(ivar)) return nullptr;
  const char *text = input->variable->retrieve(name);
  if (text == nullptr)
    error->all(FLERR, command + ": variable " + std::string(name) +
                          " holds no text to read as a number or word");
  return text;
}

}  // namespace chutecorr
