#include "lmp_runner.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace {

std::string replace_all(std::string s, const std::string &what, const std::string &with) {
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + with.size()))
    s.replace(p, what.size(), with);
  return s;
}

std::string make_temp_dir() {
  std::string base = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp");
  std::string templ = base + "/chutecorr-test-XXXXXX";
  if (!mkdtemp(templ.data())) throw std::runtime_error("mkdtemp failed");
  return templ;
}

}  // namespace

LmpRun::LmpRun(LmpRun &&o) noexcept
    : exit_code(o.exit_code),
      output(std::move(o.output)),
      dir(std::move(o.dir)),
      results(std::move(o.results)) {
  o.dir.clear();
}

LmpRun::~LmpRun() {
  if (dir.empty() || std::getenv("CHUTECORR_KEEP_TEST_DIRS")) return;
  std::string cmd = "rm -rf '" + dir + "'";
  if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "could not remove %s\n", dir.c_str());
}

double LmpRun::result(const std::string &name) const {
  auto it = results.find(name);
  if (it == results.end())
    throw std::runtime_error("no RESULT " + name + " in LAMMPS output:\n" + output);
  return it->second;
}

LmpRun run_lmp(const std::string &input, int nprocs, const std::string &vars,
               const std::string &wrapper) {
  LmpRun run;
  run.dir = make_temp_dir();
  std::string text = replace_all(input, "PLUGIN", CHUTECORR_PLUGIN);
  text = replace_all(text, "SOURCE", CHUTECORR_SOURCE_DIR);
  std::ofstream(run.dir + "/in.test") << text;
  std::string cmd = "cd '" + run.dir + "' && ";
  // an AddressSanitizer build of the plugin runs inside an uninstrumented lmp: preload its runtime
  // (leaks are LAMMPS's own business here; any memory error aborts the run)
  if (std::string(CHUTECORR_ASAN_RUNTIME).size() > 0)
    cmd += std::string("env LD_PRELOAD=") + CHUTECORR_ASAN_RUNTIME +
           " ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 ";
  cmd += wrapper.empty() ? "" : wrapper + " ";
  if (nprocs > 1)
    // (through env: after a wrapper such as timeout, an assignment would be taken for a command)
    cmd += std::string("env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ") +
           CHUTECORR_MPIEXEC + " --oversubscribe -np " + std::to_string(nprocs) + " ";
  cmd += std::string(CHUTECORR_LMP) + " -in in.test -log log.lammps -echo none " + vars +
         " </dev/null 2>&1";
  FILE *pipe = popen(cmd.c_str(), "r");
  if (!pipe) throw std::runtime_error("popen failed");
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) run.output.append(buf.data(), n);
  int status = pclose(pipe);
  if (WIFEXITED(status))
    run.exit_code = WEXITSTATUS(status);
  else if (WIFSIGNALED(status))
    run.exit_code = 128 + WTERMSIG(status);
  // sh reports a child killed by a signal as exit status 128 + signal, too
  std::istringstream lines(run.output);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string tag, name;
    double value;
    if (words >> tag >> name >> value && tag == "RESULT") run.results[name] = value;
  }
  return run;
}

std::string print_results(std::initializer_list<std::pair<const char *, const char *>> results) {
  std::string lines;
  for (const auto &[name, expression] : results)
    lines += std::string("print \"RESULT ") + name + " $(" + expression + ":%.15g)\"\n";
  return lines;
}

std::string chute_preamble(double lx, double ly, double zhi) {
  std::ostringstream s;
  s << "plugin load PLUGIN\n"
       "units lj\natom_style sphere\nboundary p p fm\nnewton off\ncomm_modify vel yes\n"
       "processors * * 1\n"
    << "region box block 0 " << lx << " 0 " << ly << " -3 " << zhi << "\n"
    << "create_box 2 box\n";
  return s.str();
}

void expect_lammps_error(const LmpRun &r, const std::string &message) {
  EXPECT_FALSE(r.crashed()) << r.output;
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("ERROR"), std::string::npos) << r.output;
  // "a || b": either wording (LAMMPS versions word their own checks differently)
  bool found = false;
  for (size_t from = 0;;) {
    size_t bar = message.find(" || ", from);
    std::string alt = message.substr(from, bar == std::string::npos ? bar : bar - from);
    found = found || r.output.find(alt) != std::string::npos;
    if (bar == std::string::npos) break;
    from = bar + 4;
  }
  EXPECT_TRUE(found) << "expected '" << message << "' in\n" << r.output;
}
