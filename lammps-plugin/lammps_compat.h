/* The one place where chutecorr meets LAMMPS API drift (29 Sep 2021 ... 4 Feb 2025).
   Prefer calls that exist unchanged in every supported version; where none exists, guard here on
   CHUTECORR_LAMMPS_VERSION_NUMBER (YYYYMMDD, derived from version.h by lammps-plugin/CMakeLists).
   Styles include this header instead of scattering #if through their code. */
#pragma once

#include "fix.h"
#include "modify.h"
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

}  // namespace chutecorr::compat
