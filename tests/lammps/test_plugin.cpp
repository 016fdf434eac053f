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
