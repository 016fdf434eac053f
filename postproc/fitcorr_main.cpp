// fitcorr: from a chutecorr run file to the paper's numbers, tables and figures.
#include <CLI/CLI.hpp>
#include <iostream>

#include "chutecorr_version.h"

int main(int argc, char **argv) {
  CLI::App app{"fitcorr: correlation lengths, strain and Table I from chutecorr run files"};
  app.set_version_flag("--version", std::string("fitcorr ") + CHUTECORR_VERSION);
  app.require_subcommand(0, 1);
  CLI11_PARSE(app, argc, argv);
  if (app.get_subcommands().empty()) std::cout << app.help();
  return 0;
}
