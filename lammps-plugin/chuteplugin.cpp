// Registers chutecorr's styles with LAMMPS: `plugin load chuteplugin.so`.
#include <string>

#include "chutecorr_version.h"
#include "command_chute_choice.h"
#include "command_chute_numbers.h"
#include "compute.h"
#include "compute_chute_corr.h"
#include "compute_chute_layer.h"
#include "fix_chute_base.h"
#include "fix_chute_h5.h"
#include "fix_chute_history.h"
#include "fix_freeze_chute.h"
#include "lammpsplugin.h"
#include "library.h"
#include "version.h"

#ifndef CHUTECORR_LAMMPS_VERSION_NUMBER
#error "CHUTECORR_LAMMPS_VERSION_NUMBER (YYYYMMDD of the host LAMMPS) must be defined by CMake"
#endif

using namespace LAMMPS_NS;

namespace {

template <class T>
Fix *make_fix(LAMMPS *lmp, int argc, char **argv) {
  return new T(lmp, argc, argv);
}

template <class T>
Command *make_command(LAMMPS *lmp) {
  return new T(lmp);
}

template <class T>
Compute *make_compute(LAMMPS *lmp, int argc, char **argv) {
  return new T(lmp, argc, argv);
}

// Styles with arguments (fix, compute) are made by a creator of (lmp, narg, arg), commands by
// one of (lmp): LAMMPS's plugin_t keeps them as creator.v2 and creator.v1.
void register_style(void *lmp, void *handle, void *regfunc, const char *style, const char *name,
                    const char *info, lammpsplugin_factory2 *creator,
                    lammpsplugin_factory1 *command_creator = nullptr) {
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.style = style;
  plugin.name = name;
  plugin.info = info;
  plugin.author = "chutecorr developers";
  if (command_creator)
    plugin.creator.v1 = command_creator;
  else
    plugin.creator.v2 = creator;
  plugin.handle = handle;
  (*(lammpsplugin_regfunc)regfunc)(&plugin, lmp);
}

#define CHUTECORR_INFO(what) \
  "chutecorr " CHUTECORR_VERSION " " what " (built for LAMMPS " LAMMPS_VERSION ")"

}  // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc) {
  // A plugin built for another LAMMPS would use that version's class layouts: refuse it before
  // touching any LAMMPS object. Only the C library interface is used here, whose functions are
  // the host's own (LAMMPS itself only notes a version difference and registers the styles).
  const int host = lammps_version(lmp);
  if (host != CHUTECORR_LAMMPS_VERSION_NUMBER) {
    const std::string msg = "print \"ERROR: chuteplugin.so (chutecorr " CHUTECORR_VERSION
                            ") was built for LAMMPS " LAMMPS_VERSION " (" +
                            std::to_string(CHUTECORR_LAMMPS_VERSION_NUMBER) +
                            ") and is not loaded into LAMMPS " + std::to_string(host) +
                            ": no chutecorr style is registered. Rebuild the plugin against this "
                            "LAMMPS (./setup.sh build, docs/install.md)\"";
    lammps_command(lmp, msg.c_str());
    return;
  }
  register_style(lmp, handle, regfunc, "fix", "chute/base",
                 CHUTECORR_INFO("rough-base chute scene"),
                 (lammpsplugin_factory2 *)&make_fix<FixChuteBase>);
  register_style(lmp, handle, regfunc, "fix", "freeze/chute",
                 CHUTECORR_INFO("internal: marks the base of fix chute/base"),
                 (lammpsplugin_factory2 *)&make_fix<FixFreezeChute>);
  register_style(lmp, handle, regfunc, "fix", "chute/history",
                 CHUTECORR_INFO("internal: position history of compute chute/layer"),
                 (lammpsplugin_factory2 *)&make_fix<FixChuteHistory>);
  register_style(lmp, handle, regfunc, "compute", "chute/layer",
                 CHUTECORR_INFO("layer displacement velocities over lags"),
                 (lammpsplugin_factory2 *)&make_compute<ComputeChuteLayer>);
  register_style(lmp, handle, regfunc, "compute", "chute/corr",
                 CHUTECORR_INFO("two-point velocity correlations C_ab(r)"),
                 (lammpsplugin_factory2 *)&make_compute<ComputeChuteCorr>);
  register_style(lmp, handle, regfunc, "fix", "chute/h5",
                 CHUTECORR_INFO("HDF5 run file of correlations, layer statistics and profiles"),
                 (lammpsplugin_factory2 *)&make_fix<FixChuteH5>);
  register_style(lmp, handle, regfunc, "command", "chute/numbers",
                 CHUTECORR_INFO("stops a script naming a variable that is not a number"), nullptr,
                 (lammpsplugin_factory1 *)&make_command<CommandChuteNumbers>);
  register_style(lmp, handle, regfunc, "command", "chute/choice",
                 CHUTECORR_INFO("stops a script naming a variable that is none of its words"),
                 nullptr, (lammpsplugin_factory1 *)&make_command<CommandChuteChoice>);
}
