#include "cli_runner.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "synthetic_run.h"

Result run(const std::string &args, const std::string &wrapper) {
  std::string errfile = ::testing::TempDir() + "fitcorr-err-" + std::to_string(getpid());
  std::string cmd = wrapper + std::string(FITCORR) + " " + args + " 2>" + errfile;
  FILE *p = popen(cmd.c_str(), "r");
  Result r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  std::ifstream e(errfile);
  std::stringstream ss;
  ss << e.rdbuf();
  r.err = ss.str();
  std::remove(errfile.c_str());
  return r;
}

void FitcorrCli::SetUp() {
  dir = ::testing::TempDir() + "fitcorr-cli-" + std::to_string(getpid());
  std::string cmd = "mkdir -p " + dir;
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  file = dir + "/run.h5";
  SyntheticRun s;
  s.noise = 0.01;
  s.write(file);
}

void FitcorrCli::TearDown() {
  std::string cmd = "rm -rf " + dir;
  if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "could not remove %s\n", dir.c_str());
}
