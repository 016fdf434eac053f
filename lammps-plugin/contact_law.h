/* The contact law of a LAMMPS run, named: the pair style (without an accelerator suffix) and a
   hash of the record the pair style writes into restart files itself (its settings and per-type
   coefficients: k_n, k_t, gamma_n, gamma_t, mu of gran/hertz/history), so a change of any of
   them is seen without knowing any style's members. Fix chute/base compares it across a restart
   (a state continued under another law relaxes to another state); fix chute/h5 writes it as a
   measurement attribute of the run file, so blocks of two laws are neither appended to one file
   nor averaged as replicas. */
#pragma once

#include <cstdint>
#include <string>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace chutecorr {

// 0: no pair style. Collective: rank 0's record decides (LAMMPS asks only rank 0 for a pair
// style's restart record, so a style may write it there alone) and is sent to every rank.
std::uint64_t contact_law_hash(LAMMPS_NS::LAMMPS *lmp);

// "STYLE HASH" (the hash in 16 hexadecimal digits), or "none" without a pair style; collective.
std::string contact_law_name(LAMMPS_NS::LAMMPS *lmp);

}  // namespace chutecorr
