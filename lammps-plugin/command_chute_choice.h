/* command chute/choice: stops an input script, naming the variable, where a variable that
   selects one of a few words holds another. inputs/chute.in runs it on its word variables
   (contact, layer, h5mode) before it compares them: LAMMPS's `if` compares a number with a word
   as "Invalid Boolean syntax in if command" (-var contact 0), naming neither, and a word that is
   none of those compared with would be taken for the last branch. */
#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(chute/choice,CommandChuteChoice);
// clang-format on
#else

#ifndef LMP_COMMAND_CHUTE_CHOICE_H
#define LMP_COMMAND_CHUTE_CHOICE_H

#include "command.h"

namespace LAMMPS_NS {

class CommandChuteChoice : public Command {
 public:
  explicit CommandChuteChoice(class LAMMPS *lmp) : Command(lmp) {}
  // args: NAME WORD ... (the variable must hold one of the words, exactly)
  void command(int, char **) override;
};

}  // namespace LAMMPS_NS

#endif
#endif
