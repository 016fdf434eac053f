#include "contact_law.h"

#include <cstdio>
#include <cstdlib>

#include "comm.h"
#include "core/fnv1a.h"
#include "force.h"
#include "lammps.h"
#include "pair.h"

namespace chutecorr {

namespace {
// A style and its accelerated variants (-sf omp, ...) are one contact law. Not LAMMPS's
// utils::strip_style_suffix: it is missing in 29 Sep 2021, and it strips only the suffix of this
// run's -sf, so a state written under an explicit gran/hertz/history/omp and continued without
// the suffix would read as another law.
std::string without_accelerator_suffix(std::string style) {
  for (const char *suffix : {"/kk/host", "/kk/device", "/kk", "/omp", "/opt", "/intel", "/gpu"}) {
    const std::string s(suffix);
    if (style.size() > s.size() && style.compare(style.size() - s.size(), s.size(), s) == 0)
      return style.substr(0, style.size() - s.size());
  }
  return style;
}
}  // namespace

std::uint64_t contact_law_hash(LAMMPS_NS::LAMMPS *lmp) {
  LAMMPS_NS::Force *force = lmp->force;
  if (!force->pair || !force->pair_style) return 0;
  std::uint64_t hash = 0;
  if (lmp->comm->me == 0) {
    std::string record = without_accelerator_suffix(force->pair_style);
    record.push_back('\0');
    if (force->pair->restartinfo) {
      char *data = nullptr;
      size_t size = 0;
      FILE *fp = open_memstream(&data, &size);
      if (fp) {
        force->pair->write_restart(fp);
        fclose(fp);
        record.append(data, size);
      }
      free(data);
    }
    hash = fnv1a(record);
  }
  MPI_Bcast(&hash, 1, MPI_UINT64_T, 0, lmp->world);
  return hash;
}

std::string contact_law_name(LAMMPS_NS::LAMMPS *lmp) {
  const std::uint64_t hash = contact_law_hash(lmp);
  if (hash == 0) return "none";
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return without_accelerator_suffix(lmp->force->pair_style) + " " + hex;
}

}  // namespace chutecorr
