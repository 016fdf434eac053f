// What a path that is not a regular file names, for messages: a folder, a FIFO (whose open blocks
// until something writes it: reading one is a hang), a device, a socket.
#pragma once

#include <sys/stat.h>

#include <string>

namespace chutecorr {

inline std::string kind_of(const struct stat &st) {
  if (S_ISDIR(st.st_mode)) return "a folder";
  if (S_ISCHR(st.st_mode)) return "a character device";
  if (S_ISBLK(st.st_mode)) return "a block device";
  if (S_ISFIFO(st.st_mode)) return "a FIFO";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "not a regular file";
}

}  // namespace chutecorr
