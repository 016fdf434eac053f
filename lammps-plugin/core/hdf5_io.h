/* HDF5 helpers the run file's reader and writer share (runfile.cpp, runfile_writer.cpp): errors
 * as RunFileError, identifiers closed on every way out, and the checked reading of a dataset's
 * rows. Internal to the core: no other file includes it. */
#pragma once

#include <hdf5.h>
#include <sys/file.h>

#include <string>
#include <vector>

namespace chutecorr::h5io {

// Turns off HDF5's own error printing while a scope lives; errors become exceptions here.
struct QuietHdf5 {
  H5E_auto2_t func = nullptr;
  void *data = nullptr;
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func, &data);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func, data); }
};

void check(herr_t status, const std::string &what);
hid_t checked(hid_t id, const std::string &what);
// A write that failed says why when the system did (a full disk, a file size limit): HDF5's
// own message is only "write failed". The writer clears errno before each block.
void check_write(herr_t status, const std::string &what);

// An HDF5 identifier that is closed on every way out of its scope, an exception included. A
// leaked file identifier would be closed once more by HDF5's exit handler, after LAMMPS has
// stopped; close() closes it now and says whether the close (a file's last writes) succeeded.
class Hid {
 public:
  using Closer = herr_t (*)(hid_t);
  Hid(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  ~Hid() {
    if (id_ >= 0) closer_(id_);
  }
  Hid(Hid &&other) noexcept : id_(other.id_), closer_(other.closer_) { other.id_ = -1; }
  Hid(const Hid &) = delete;
  Hid &operator=(const Hid &) = delete;
  operator hid_t() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void close(const std::string &what) {
    const hid_t id = id_;
    id_ = -1;
    check_write(closer_(id), what);
  }

 private:
  hid_t id_;
  Closer closer_;
};

// Whether another program holds the file under HDF5's lock: a reader keeps a shared lock (flock)
// on it while the file is open (h5py, HDFView, h5dump), and HDF5 then refuses the writer's
// open. Such a reader is no reason to stop a run: the writer keeps its blocks until the file is
// free. (A reader that opens it without locking, HDF5_USE_FILE_LOCKING=FALSE, takes no lock.)
bool locked_by_another(const std::string &path, int how = LOCK_EX);

// A reader's open: a run writing a block holds the file's exclusive lock for those few
// milliseconds, and HDF5 refuses a reader then ("cannot open run file" for a file that is
// fine): it waits for the writer, up to 5 s. SWMR read first, for files of chutecorr 0.2.
hid_t open_for_reading(const std::string &path);

// A dataset of a run file: its rows of `per_row` values (per_row as a double, so that no
// product of the shape's entries wraps), checked before anything is allocated: floating point,
// the row length, and no more rows than the file stores (a crafted extent of 10^11 rows would
// otherwise be read as terabytes of fill values; our writer never compresses, 1000x is deflate's
// largest ratio, for a file repacked with compression). What the rows take in memory is checked
// by the reader against memory_budget_bytes(), for all its datasets at once.
struct RowsDataset {
  Hid dataset;
  std::vector<hsize_t> dims;
  long rows;
};
RowsDataset open_rows(hid_t file, const std::string &path, const std::string &name, double per_row);
long count_rows(hid_t file, const std::string &path, const std::string &name, double per_row);

// A reader's datasets, `bytes` in memory in all, against what the process can still take.
void require_memory(const std::string &path, const std::string &what, double bytes);

struct Rows {
  long count = 0;
  std::vector<double> values;
};
// The first min(rows, max_rows) rows of a dataset, every value finite.
Rows read_rows(hid_t file, const std::string &path, const std::string &name, double per_row,
               long max_rows);

}  // namespace chutecorr::h5io
