#include "hdf5_io.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "memory_budget.h"
#include "runfile.h"

namespace chutecorr::h5io {

void check(herr_t status, const std::string &what) {
  if (status < 0) throw RunFileError("HDF5: " + what + " failed");
}
hid_t checked(hid_t id, const std::string &what) {
  if (id < 0) throw RunFileError("HDF5: " + what + " failed");
  return id;
}

void check_write(herr_t status, const std::string &what) {
  if (status >= 0) return;
  const int err = errno;
  throw RunFileError("HDF5: " + what + " failed" +
                     (err ? std::string(" (") + std::strerror(err) + ")" : ""));
}

bool locked_by_another(const std::string &path, int how) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return false;
  const bool held = flock(fd, how | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  if (!held) flock(fd, LOCK_UN);
  ::close(fd);
  return held;
}

hid_t open_for_reading(const std::string &path) {
  for (int tries = 0;; ++tries) {
    hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, H5P_DEFAULT);
    if (file < 0) file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file >= 0 || tries >= 50 || !locked_by_another(path, LOCK_SH)) return file;
    ::usleep(100000);
  }
}

RowsDataset open_rows(hid_t file, const std::string &path, const std::string &name,
                      double per_row) {
  const std::string what = path + ": dataset " + name;
  Hid d(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.valid()) throw RunFileError(what + " is missing");
  const H5T_class_t type_class = H5Tget_class(Hid(H5Dget_type(d), H5Tclose));
  if (type_class != H5T_FLOAT) throw RunFileError(what + " is not floating point");
  Hid space(H5Dget_space(d), H5Sclose);
  int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(std::max(rank, 1), 0);
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  double row = 1;
  for (int i = 1; i < rank; ++i) row *= static_cast<double>(dims[i]);
  if (rank < 1 || row != per_row) throw RunFileError(what + " does not match the shape attribute");
  const double bytes = static_cast<double>(dims[0]) * row * sizeof(double);
  const double stored = static_cast<double>(H5Dget_storage_size(d));
  if (bytes > 1000 * stored + (64 << 20))
    throw RunFileError(what + " claims " + std::to_string(dims[0]) + " rows, but the file " +
                       "stores " + std::to_string(static_cast<long long>(stored)) +
                       " bytes of it: the file is damaged");
  const long rows = static_cast<long>(dims[0]);
  return {std::move(d), std::move(dims), rows};
}

long count_rows(hid_t file, const std::string &path, const std::string &name, double per_row) {
  return open_rows(file, path, name, per_row).rows;
}

void require_memory(const std::string &path, const std::string &what, double bytes) {
  const double budget = memory_budget_bytes();
  if (bytes > budget)
    throw RunFileError(path + ": " + what + " would take " + show_bytes(bytes) +
                       " in memory, more than this process can take now (" + show_bytes(budget) +
                       "): the file is damaged, or too large to read here");
}

Rows read_rows(hid_t file, const std::string &path, const std::string &name, double per_row,
               long max_rows) {
  RowsDataset ds = open_rows(file, path, name, per_row);
  Rows out;
  out.count = std::min(ds.rows, max_rows);
  const size_t per = static_cast<size_t>(per_row);
  out.values.resize(static_cast<size_t>(out.count) * per);
  if (!out.values.empty()) {
    Hid space(H5Dget_space(ds.dataset), H5Sclose);
    std::vector<hsize_t> start(ds.dims.size(), 0), count = ds.dims;
    count[0] = static_cast<hsize_t>(out.count);
    check(H5Sselect_hyperslab(space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
          "select " + name);
    const hsize_t n = out.values.size();
    Hid memory(H5Screate_simple(1, &n, nullptr), H5Sclose);
    check(H5Dread(ds.dataset, H5T_NATIVE_DOUBLE, memory, space, H5P_DEFAULT, out.values.data()),
          "read " + name);
  }
  for (size_t i = 0; i < out.values.size(); ++i)
    if (!std::isfinite(out.values[i]))
      throw RunFileError(path + ": dataset " + name + " holds a non-finite value (row " +
                         std::to_string(i / per) + "): the file is damaged");
  return out;
}

}  // namespace chutecorr::h5io
