// Registers chutecorr's styles with LAMMPS: `plugin load chuteplugin.so`.
#include "chutecorr_version.h"
#include "fix_chute_base.h"
#include "compute.h"
#include "fix_freeze_chute.h"
#include "lammpsplugin.h"
#include "version.h"

using namespace LAMMPS_NS;

namespace {

template <class T>
Fix *make_fix(LAMMPS *lmp, int argc, char **argv) {
  return new T(lmp, argc, argv);
}

template <class T>
Compute *make_compute(LAMMPS *lmp, int argc, char **argv) {
  return new T(lmp, argc, argv);
}

void register_style(void *lmp, void *handle, void *regfunc, const char *style, const char *name,
                    const char *info, lammpsplugin_factory2 *creator) {
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.style = style;
  plugin.name = name;
  plugin.info = info;
  plugin.author = "chutecorr developers";
  plugin.creator.v2 = creator;
  plugin.handle = handle;
  (*(lammpsplugin_regfunc)regfunc)(&plugin, lmp);
}

#define CHUTECORR_INFO(what) \
  "chutecorr " CHUTECORR_VERSION " " what " (built for LAMMPS " LAMMPS_VERSION ")"

}  // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc) {
  register_style(lmp, handle, regfunc, "fix", "chute/base", CHUTECORR_INFO("rough-base chute scene"),
                 (lammpsplugin_factory2 *)&make_fix<FixChuteBase>);
  register_style(lmp, handle, regfunc, "fix", "freeze/chute",
                 CHUTECORR_INFO("internal: marks the base of fix chute/base"),
                 (lammpsplugin_factory2 *)&make_fix<FixFreezeChute>);
}
