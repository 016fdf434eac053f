/* command chute/numbers: stops an input script, naming the variable, where a variable that is
   about to be used as a number holds something else. inputs/chute.in runs it on its numeric
   -var variables before it evaluates any of them: LAMMPS itself takes a word in a formula for a
   thermo keyword and, before the box exists, ends in "Variable evaluation before simulation box
   is defined" (naming its own helper variable, not the word or the -var it came from), and reads
   a number beyond a double's range as inf without a word. */
#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(chute/numbers,CommandChuteNumbers);
// clang-format on
#else

#ifndef LMP_COMMAND_CHUTE_NUMBERS_H
#define LMP_COMMAND_CHUTE_NUMBERS_H

#include "command.h"

namespace LAMMPS_NS {

class CommandChuteNumbers : public Command {
 public:
  explicit CommandChuteNumbers(class LAMMPS *lmp) : Command(lmp) {}
  // args: NAME ... (variables; equal-style ones are formulas LAMMPS evaluates itself: passed)
  void command(int, char **) override;
};

}  // namespace LAMMPS_NS

#endif
#endif
