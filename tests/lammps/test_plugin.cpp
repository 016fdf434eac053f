#include <gtest/gtest.h>

#include "lmp_runner.h"

TEST(Plugin, LoadsAndListsItsStylesWithVersions) {
  LmpRun r = run_lmp("plugin load PLUGIN\nplugin list\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("fix style plugin chute/base"), std::string::npos) << r.output;
  // The registration names the plugin's version and the LAMMPS version it was built for.
  EXPECT_NE(r.output.find("chutecorr "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("built for LAMMPS"), std::string::npos) << r.output;
}

TEST(Plugin, StylesAreUsableAfterLoad) {
  // A broken plugin only logs "Open of file ... failed"; the style line would then fail as an
  // unknown style. So check that the style really constructs.
  LmpRun r = run_lmp(chute_preamble(6, 6, 10) +
                     "fix s all chute/base 20 btype 2 seed 1\nprint \"RESULT natoms $(atoms)\"\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(r.result("natoms"), 30);
}

TEST(Plugin, RefusesALammpsOfAnotherVersionClearly) {
  // chuteplugin_skew.so is the plugin claiming to be built for LAMMPS 19990101: the load must say
  // so and register nothing, so that the style line fails as unknown, never crashes.
  LmpRun r = run_lmp("plugin load " CHUTECORR_SKEW_PLUGIN
                     "\nplugin list\nregion b block 0 6 0 6 -3 10\ncreate_box 2 b\n"
                     "fix s all chute/base 20 btype 2 seed 1\n");
  EXPECT_FALSE(r.crashed()) << r.output;
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("was built for LAMMPS"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no chutecorr style is registered"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("fix style plugin chute/base"), std::string::npos) << r.output;
  // the failing line is the style's: named as an unknown fix style in every LAMMPS version
  EXPECT_NE(r.output.find("chute/base"), std::string::npos) << r.output;
}

TEST(Plugin, ForeignPluginBuildNeverCrashesTheHost) {
  // CHUTECORR_FOREIGN_PLUGIN: a chuteplugin.so built for another LAMMPS version (CI builds both);
  // dlopen refuses it (another bundled fmt) or the version check does.
  const std::string foreign = CHUTECORR_FOREIGN_PLUGIN;
  if (foreign.empty()) GTEST_SKIP() << "no plugin of another LAMMPS version configured";
  LmpRun r = run_lmp("plugin load " + foreign +
                     "\nregion b block 0 6 0 6 -3 10\ncreate_box 2 b\n"
                     "fix s all chute/base 20 btype 2 seed 1\n");
  EXPECT_FALSE(r.crashed()) << r.output;
  EXPECT_NE(r.exit_code, 0) << r.output;
  const bool refused = r.output.find("was built for LAMMPS") != std::string::npos ||
                       r.output.find("Open of file") != std::string::npos;
  EXPECT_TRUE(refused) << r.output;
}
