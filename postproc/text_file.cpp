#include "text_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "runfile.h"

namespace fitcorr {

namespace {

void write_directly(const std::string &path, const std::string &text) {
  errno = 0;
  std::ofstream f(path, std::ios::binary);
  if (f) f << text;
  if (f) f.close();
  if (!f)
    throw std::runtime_error("cannot write " + path +
                             (errno ? std::string(": ") + std::strerror(errno) : ""));
}

}  // namespace

void write_text_file(const std::string &file, const std::string &text) {
  struct stat st {};
  if (::stat(file.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    if (S_ISDIR(st.st_mode)) throw std::runtime_error("cannot write " + file + ": a folder");
    // a device or FIFO (/dev/null, /dev/stdout, a pipe) is written to, as a shell's > writes:
    // renaming a finished file onto it replaced /dev/null with a file (as root, for the machine)
    write_directly(file, text);
    return;
  }
  // a symbolic link: its target is replaced, and the link stays
  const std::string path = chutecorr::follow_links(file);
  const std::string tmp = path + ".tmp";
  errno = 0;
  std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
  if (f) f << text;
  if (f) f.close();  // flushes the last buffer: its failure is the write's
  if (!f) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path +
                             (err ? std::string(": ") + std::strerror(err) : ""));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path + ": " + std::strerror(err));
  }
}

std::ifstream open_text_input(const std::string &path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw std::runtime_error("cannot read " + path + ": it is a folder");
  errno = 0;
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("cannot open " + path +
                             (errno ? std::string(": ") + std::strerror(errno) : ""));
  return in;
}

}  // namespace fitcorr
