/* fix freeze/chute: internal marker created by fix chute/base on its base group.
   LAMMPS's granular pair styles treat contacts with grains of the first fix whose style begins
   with "freeze" as contacts with infinite mass (m_eff = m of the mobile grain). This fix exists
   only to be found that way; it does no work, because fix chute/base zeroes the base forces in
   the same pass over atoms in which it applies gravity. */
#ifdef FIX_CLASS
// clang-format off
FixStyle(freeze/chute,FixFreezeChute);
// clang-format on
#else

#ifndef LMP_FIX_FREEZE_CHUTE_H
#define LMP_FIX_FREEZE_CHUTE_H

#include "fix.h"

namespace LAMMPS_NS {

class FixFreezeChute : public Fix {
 public:
  FixFreezeChute(class LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg) {}
  int setmask() override { return 0; }
};

}  // namespace LAMMPS_NS

#endif
#endif
