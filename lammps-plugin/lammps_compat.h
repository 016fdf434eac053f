/* The one place where chutecorr meets LAMMPS API drift (29 Sep 2021 ... 4 Feb 2025).
   Prefer calls that exist unchanged in every supported version; where none exists, guard here on
   CHUTECORR_LAMMPS_VERSION_NUMBER (YYYYMMDD, derived from version.h by lammps-plugin/CMakeLists).
   Styles include this header instead of scattering #if through their code. */
#pragma once

#include <cstdio>

#include "fix.h"
#include "lammps.h"
#include "modify.h"
#include "universe.h"
#include "utils.h"

namespace chutecorr::compat {

// Index of the first fix whose style matches `pattern` (LAMMPS's utils::strmatch syntax), or -1.
// Modify::find_fix_by_style() is gone in 2025 and get_fix_by_style() is missing before late
// 2021; the fix list and utils::strmatch are in both.
inline int first_fix_by_style(const LAMMPS_NS::Modify *modify, const char *pattern) {
  for (int i = 0; i < modify->nfix; ++i)
    if (LAMMPS_NS::utils::strmatch(modify->fix[i]->style, pattern)) return i;
  return -1;
}

// LAMMPS built with exceptions (setup.sh's build) ends an error->one in MPI_Abort without
// flushing its screen and log (29 Sep 2021 throws before its own fflush): to a pipe or a file
// (nohup ... > out) the lines up to it were lost, the error's own message included ("Non-numeric
// atom coords" of a blown-up run: only Open MPI's "MPI_ABORT was invoked" remained). Line
// buffering keeps every finished line; called at each init (the log command may open a new
// file). glibc's setvbuf with no buffer of its own only sets the mode, so it is safe after
// output; the cost is one write per line of thermo output.
inline void keep_last_words(LAMMPS_NS::LAMMPS *lmp) {
  for (FILE *f : {lmp->screen, lmp->logfile, lmp->universe->uscreen, lmp->universe->ulogfile})
    if (f && f != stderr) std::setvbuf(f, nullptr, _IOLBF, 0);
}

}  // namespace chutecorr::compat
