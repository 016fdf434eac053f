#include "text_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace fitcorr {

void write_text_file(const std::string &path, const std::string &text) {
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

}  // namespace fitcorr
