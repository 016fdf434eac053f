// fitcorr as a user runs it, for the command-line tests (test_cli*.cpp): its exit code and what it
// printed, and a fixture with a fresh folder holding a synthetic run file.
#pragma once
#include <gtest/gtest.h>

#include <string>

struct Result {
  int code;
  std::string out, err;
};

// fitcorr with `args`; `wrapper` goes before it (a timeout: a hang is a failure, exit 137)
Result run(const std::string &args, const std::string &wrapper = "");

class FitcorrCli : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  std::string dir, file;
};
