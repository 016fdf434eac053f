#include "runfile.h"

#include <fcntl.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <set>

#include "file_kind.h"
#include "fnv1a.h"
#include "keyword_args.h"
#include "memory_budget.h"
#include "run_description.h"

namespace chutecorr {

namespace {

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

// A block's write takes a few ms, in which a killed writer can leave HDF5's metadata behind its
// data (h5dump and h5py then refuse the data; docs/run-file.md). SIGTERM (kill, timeout, mpirun
// passing one on), SIGINT (Ctrl-C) and SIGHUP (a closed terminal) arriving then are held until the
// file is closed, and then take their course: the old handler, or the default end of the process. A
// handler, not a signal mask: the mask is per thread, and an MPI library's own threads would take
// the signal. (SIGKILL cannot be held; docs/run-file.md.)
volatile sig_atomic_t g_held_signal = 0;
extern "C" void hold_signal(int sig) {
  g_held_signal = sig;
}
class SignalsHeldWhileWriting {
 public:
  SignalsHeldWhileWriting() {
    struct sigaction hold {};
    hold.sa_handler = hold_signal;
    sigemptyset(&hold.sa_mask);
    for (size_t k = 0; k < kSignals.size(); ++k) sigaction(kSignals[k], &hold, &old_[k]);
  }
  ~SignalsHeldWhileWriting() {
    for (size_t k = 0; k < kSignals.size(); ++k) sigaction(kSignals[k], &old_[k], nullptr);
    const int sig = g_held_signal;
    g_held_signal = 0;
    if (sig) raise(sig);
  }
  SignalsHeldWhileWriting(const SignalsHeldWhileWriting &) = delete;
  SignalsHeldWhileWriting &operator=(const SignalsHeldWhileWriting &) = delete;

 private:
  static constexpr std::array<int, 3> kSignals{SIGTERM, SIGINT, SIGHUP};
  std::array<struct sigaction, 3> old_{};
};

void check(herr_t status, const std::string &what) {
  if (status < 0) throw RunFileError("HDF5: " + what + " failed");
}
hid_t checked(hid_t id, const std::string &what) {
  if (id < 0) throw RunFileError("HDF5: " + what + " failed");
  return id;
}

// A write that failed says why when the system did (a full disk, a file size limit): HDF5's
// own message is only "write failed". The writer clears errno before each block.
void check_write(herr_t status, const std::string &what) {
  if (status >= 0) return;
  const int err = errno;
  throw RunFileError("HDF5: " + what + " failed" +
                     (err ? std::string(" (") + std::strerror(err) + ")" : ""));
}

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

// A block array's dataset: one entry per block, of the array's dimensions (block.h owns them).
std::vector<hsize_t> entry_dims(const BlockArray &f) {
  return std::vector<hsize_t>(f.dims.begin(), f.dims.end());
}

void write_attr_number(hid_t obj, const std::string &name, double v) {
  Hid space(H5Screate(H5S_SCALAR), H5Sclose);
  Hid a(checked(H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT),
                "attribute " + name),
        H5Aclose);
  check_write(H5Awrite(a, H5T_NATIVE_DOUBLE, &v), "attribute " + name);
  a.close("attribute " + name);
}

void write_attr_array(hid_t obj, const std::string &name, const std::vector<double> &v) {
  hsize_t n = v.size();
  Hid space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Hid a(checked(H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT),
                "attribute " + name),
        H5Aclose);
  if (n) check_write(H5Awrite(a, H5T_NATIVE_DOUBLE, v.data()), "attribute " + name);
  a.close("attribute " + name);
}

void write_attr_string(hid_t obj, const std::string &name, const std::string &v) {
  Hid type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, std::max<size_t>(1, v.size()));
  Hid space(H5Screate(H5S_SCALAR), H5Sclose);
  Hid a(checked(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                "attribute " + name),
        H5Aclose);
  check_write(H5Awrite(a, type, v.c_str()), "attribute " + name);
  a.close("attribute " + name);
}

struct AttrCollector {
  RunMetadata *meta;
};

herr_t collect_attr(hid_t obj, const char *name, const H5A_info_t *, void *op) {
  auto *meta = static_cast<AttrCollector *>(op)->meta;
  hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  hid_t type = H5Aget_type(a);
  hid_t space = H5Aget_space(a);
  const H5T_class_t kind = H5Tget_class(type);
  const hssize_t points = H5Sget_simple_extent_npoints(space);
  if (kind == H5T_STRING && points != 1) {
    // an array of strings (h5py writes a list so): no attribute of ours; read as one of the wrong
    // kind (check_description names it), never into a one-string buffer
    meta->arrays[name] = {};
  } else if (kind == H5T_STRING && H5Tis_variable_str(type) > 0) {
    // h5py's default for a str: variable length, read as a pointer HDF5 allocates
    hid_t mem = H5Tcopy(type);  // its character set too (h5py's is UTF-8)
    char *p = nullptr;
    meta->strings[name] = H5Aread(a, mem, &p) >= 0 && p ? std::string(p) : std::string();
    if (p) H5free_memory(p);
    H5Tclose(mem);
  } else if (kind == H5T_STRING) {
    size_t size = H5Tget_size(type);
    std::string s(size, '\0');
    hid_t mem = H5Tcopy(H5T_C_S1);
    H5Tset_size(mem, size);
    H5Aread(a, mem, s.data());
    H5Tclose(mem);
    s.erase(std::find(s.begin(), s.end(), '\0'), s.end());
    meta->strings[name] = s;
  } else if (kind != H5T_FLOAT && kind != H5T_INTEGER) {
    meta->strings[name] = "";  // a compound, enum, reference...: not a number (checked by name)
  } else if (H5Sget_simple_extent_type(space) == H5S_SCALAR) {
    double v = 0;
    H5Aread(a, H5T_NATIVE_DOUBLE, &v);
    meta->numbers[name] = v;
  } else {
    std::vector<double> v(H5Sget_simple_extent_npoints(space));
    if (!v.empty()) H5Aread(a, H5T_NATIVE_DOUBLE, v.data());
    meta->arrays[name] = v;
  }
  H5Sclose(space);
  H5Tclose(type);
  H5Aclose(a);
  return 0;
}

// A chunked double dataset (intermediate groups created), closed again at once.
void create_chunked(hid_t file, const std::string &name, const std::vector<hsize_t> &dims,
                    const std::vector<hsize_t> &maxdims, const std::vector<hsize_t> &chunk) {
  Hid space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxdims.data()), H5Sclose);
  Hid plist(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_chunk(plist, static_cast<int>(chunk.size()), chunk.data());
  Hid lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl, 1);
  Hid d(checked(H5Dcreate2(file, name.c_str(), H5T_NATIVE_DOUBLE, space, lcpl, plist, H5P_DEFAULT),
                "create " + name),
        H5Dclose);
  d.close("create " + name);
}

void create_extendible(hid_t file, const std::string &name, const std::vector<hsize_t> &tail) {
  std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED}, chunk{1};
  for (hsize_t t : tail) {
    dims.push_back(t);
    maxdims.push_back(t);
    chunk.push_back(std::max<hsize_t>(1, t));
  }
  create_chunked(file, name, dims, maxdims, chunk);
}

void append_row(hid_t file, const std::string &name, const std::vector<hsize_t> &tail, long row,
                const double *data) {
  Hid d(checked(H5Dopen2(file, name.c_str(), H5P_DEFAULT), "open " + name), H5Dclose);
  std::vector<hsize_t> size{static_cast<hsize_t>(row + 1)}, start{static_cast<hsize_t>(row)},
      count{1};
  for (hsize_t t : tail) {
    size.push_back(t);
    start.push_back(0);
    count.push_back(t);
  }
  check_write(H5Dset_extent(d, size.data()), "extend " + name);
  Hid fspace(checked(H5Dget_space(d), "select in " + name), H5Sclose);
  H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  Hid mspace(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), H5Sclose);
  check_write(H5Dwrite(d, H5T_NATIVE_DOUBLE, mspace, fspace, H5P_DEFAULT, data), "write " + name);
  // a chunk that did not reach the disk fails here or in the close, never silently
  check_write(H5Dflush(d), "write " + name);
  d.close("write " + name);
}

// Appends `rows` rows of `cols` doubles to a 2-d extendible dataset that holds `have` rows.
void append_rows(hid_t file, const std::string &name, hsize_t cols, hsize_t have, hsize_t rows,
                 const double *data) {
  if (rows == 0) return;
  Hid d(checked(H5Dopen2(file, name.c_str(), H5P_DEFAULT), "open " + name), H5Dclose);
  hsize_t size[2] = {have + rows, cols}, start[2] = {have, 0}, count[2] = {rows, cols};
  check_write(H5Dset_extent(d, size), "extend " + name);
  Hid fspace(checked(H5Dget_space(d), "select in " + name), H5Sclose);
  H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start, nullptr, count, nullptr);
  Hid mspace(H5Screate_simple(2, count, nullptr), H5Sclose);
  check_write(H5Dwrite(d, H5T_NATIVE_DOUBLE, mspace, fspace, H5P_DEFAULT, data), "write " + name);
  check_write(H5Dflush(d), "write " + name);
  d.close("write " + name);
}

// Cuts an extendible dataset to its first `rows` rows (its other dimensions kept).
void shrink_rows(hid_t file, const std::string &name, hsize_t rows) {
  Hid d(checked(H5Dopen2(file, name.c_str(), H5P_DEFAULT), "open " + name), H5Dclose);
  Hid space(checked(H5Dget_space(d), "shape of " + name), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 1) throw RunFileError("cannot read the shape of dataset " + name);
  std::vector<hsize_t> size(static_cast<size_t>(rank));
  H5Sget_simple_extent_dims(space, size.data(), nullptr);
  size[0] = std::min(size[0], rows);
  check_write(H5Dset_extent(d, size.data()), "shrink " + name);
  check_write(H5Dflush(d), "shrink " + name);
}

void create_table(hid_t file, const std::string &name, hsize_t cols, hsize_t chunk_rows) {
  create_chunked(file, name, {0, cols}, {H5S_UNLIMITED, cols}, {chunk_rows, cols});
}

off_t reserved_bytes(double data_bytes) {
  return static_cast<off_t>(2 * data_bytes + (1 << 20));
}

void create_steps(hid_t file) {
  create_extendible(file, "blocks/step_first", {});
  create_extendible(file, "blocks/step_last", {});
  create_extendible(file, "blocks/samples", {});
}

// Whether another program holds the file under HDF5's lock: a reader keeps a shared lock (flock)
// on it while the file is open (h5py, HDFView, h5dump), and HDF5 then refuses the writer's
// open. Such a reader is no reason to stop a run: the writer keeps its blocks until the file is
// free. (A reader that opens it without locking, HDF5_USE_FILE_LOCKING=FALSE, takes no lock.)
bool locked_by_another(const std::string &path, int how = LOCK_EX) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return false;
  const bool held = flock(fd, how | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  if (!held) flock(fd, LOCK_UN);
  ::close(fd);
  return held;
}

// A reader's open: a run writing a block holds the file's exclusive lock for those few
// milliseconds, and HDF5 refuses a reader then ("cannot open run file" for a file that is
// fine): it waits for the writer, up to 5 s. SWMR read first, for files of chutecorr 0.2.
hid_t open_for_reading(const std::string &path) {
  for (int tries = 0;; ++tries) {
    hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, H5P_DEFAULT);
    if (file < 0) file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file >= 0 || tries >= 50 || !locked_by_another(path, LOCK_SH)) return file;
    ::usleep(100000);
  }
}

// A block's writes extend the file, and HDF5 moves metadata to the new end: a write that fails
// half way (a full disk, a file size limit) leaves a superblock that points past the file's end,
// and no tool opens the file again: every earlier block lost. And HDF5 1.10 keeps a file whose
// close failed open, to close it again in its exit handler, where it crashes (a segmentation
// fault after LAMMPS's error). So the room is reserved first with posix_fallocate (twice the
// data and a MiB, for HDF5's chunk index and metadata): a disk without it refuses here, before
// HDF5 touches the file; HDF5 writes inside the reserved room, and its close truncates the file
// to what it uses. Returns 0 or the system's error number.
int reserve_room(const std::string &path, double bytes, bool create) {
  const int fd = ::open(path.c_str(), create ? O_WRONLY | O_CREAT | O_TRUNC : O_WRONLY, 0644);
  if (fd < 0) return create ? errno : 0;  // appending: the HDF5 open that follows says why
  struct stat st {};
  int err = fstat(fd, &st) == 0 ? 0 : errno;
  if (!err) err = posix_fallocate(fd, 0, st.st_size + reserved_bytes(bytes));
  ::close(fd);
  return err;
}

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

// A reader's datasets, `bytes` in memory in all, against what the process can still take.
void require_memory(const std::string &path, const std::string &what, double bytes) {
  const double budget = memory_budget_bytes();
  if (bytes > budget)
    throw RunFileError(path + ": " + what + " would take " + show_bytes(bytes) +
                       " in memory, more than this process can take now (" + show_bytes(budget) +
                       "): the file is damaged, or too large to read here");
}

struct Rows {
  long count = 0;
  std::vector<double> values;
};
// The first min(rows, max_rows) rows of a dataset, every value finite.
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

}  // namespace

double RunMetadata::number(const std::string &key) const {
  auto it = numbers.find(key);
  if (it == numbers.end()) throw RunFileError("run file has no attribute '" + key + "'");
  return it->second;
}
const std::vector<double> &RunMetadata::array(const std::string &key) const {
  auto it = arrays.find(key);
  if (it == arrays.end()) throw RunFileError("run file has no array attribute '" + key + "'");
  return it->second;
}
const std::string &RunMetadata::string(const std::string &key) const {
  auto it = strings.find(key);
  if (it == strings.end()) throw RunFileError("run file has no string attribute '" + key + "'");
  return it->second;
}

namespace {
// The lock files this process holds. LAMMPS ends a run that stops with an ERROR by exit(), without
// deleting its fixes, so no writer's destructor removes its lock file; exit() still calls
// remove_held_locks (registered after the set is made, so it runs before the set is destroyed).
std::mutex held_locks_mutex;
std::set<std::string> &held_locks() {
  static std::set<std::string> held;
  return held;
}
extern "C" void remove_held_locks() {
  std::lock_guard<std::mutex> guard(held_locks_mutex);
  for (const std::string &path : held_locks()) ::unlink(path.c_str());
  held_locks().clear();
}
void hold_lock(const std::string &path) {
  static const bool registered = (held_locks(), std::atexit(remove_held_locks) == 0);
  (void)registered;
  std::lock_guard<std::mutex> guard(held_locks_mutex);
  held_locks().insert(path);
}
void release_lock(const std::string &path) {
  std::lock_guard<std::mutex> guard(held_locks_mutex);
  held_locks().erase(path);
}
}  // namespace

// A writer puts its blocks at its own row count: a second one (another LAMMPS run on the same
// file, mode append) wrote over the first's rows, both runs ending without a word.
namespace {
// PATH.writer-lock, or where that name is too long for the directory (a run file's own name within
// 12 characters of NAME_MAX): the name cut and a hash of the whole name in its place, so that every
// writer of the file finds the same lock (open() failed with ENAMETOOLONG and no lock was taken:
// two writers could write over each other's rows again)
std::string lock_path(const std::string &run_file) {
  const std::string suffix = ".writer-lock";
  const std::size_t slash = run_file.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : run_file.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? run_file : run_file.substr(slash + 1);
  const long limit = ::pathconf(dir.c_str(), _PC_NAME_MAX);
  const std::size_t name_max = limit > 0 ? static_cast<std::size_t>(limit) : 255;
  if (name.size() + suffix.size() <= name_max) return run_file + suffix;
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(fnv1a(name)));
  const std::size_t keep = name_max > suffix.size() + 17 ? name_max - suffix.size() - 17 : 0;
  return run_file.substr(0, run_file.size() - name.size()) + name.substr(0, keep) + "-" + hash +
         suffix;
}
}  // namespace

RunFileLock::RunFileLock(const std::string &run_file) : path_(lock_path(run_file)) {
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) return;  // no lock file where the run file itself will fail to be written
  if (flock(fd_, LOCK_EX | LOCK_NB) == 0) {
    hold_lock(path_);
    return;
  }
  const int err = errno;
  ::close(fd_);
  fd_ = -1;
  if (err == EWOULDBLOCK)
    throw RunFileError("run file " + run_file + " is being written by another writer (its lock " +
                       path_ + " is held: another run with the same file?)");
}

RunFileLock::~RunFileLock() {
  if (fd_ < 0) return;
  release_lock(path_);
  ::unlink(path_.c_str());  // before the unlock: a writer that takes it next makes its own
  ::close(fd_);
}

// The file is open only while a block (and the frames before it) is written, and closed
// between: a run killed at any other moment leaves a closed, consistent HDF5 file that every
// tool opens as it is (no SWMR, whose consistency flag a killed writer leaves set, and the
// default format bounds, whose superblock carries no such flag at all).
RunFileWriter::RunFileWriter(const std::string &given, Mode mode, const BlockShape &shape,
                             const RunMetadata &meta)
    : lock_(run_file_destination(given)), path_(run_file_destination(given)), shape_(shape) {
  const std::string &path = path_;  // a symbolic link's target: the link stays
  QuietHdf5 quiet;
  bool exists = static_cast<bool>(std::ifstream(path));
  if (exists && mode == Mode::create)
    throw RunFileError("run file " + path + " exists; use append or overwrite (or remove it)");
  if (exists && mode == Mode::append) {
    RunFile old = read_run_file(path);
    if (!(old.shape == shape_))
      throw RunFileError("run file " + path + " holds blocks of another shape; cannot append");
    // the blocks of one file must measure the same thing: the description that the analysis
    // reads from the file's attributes must hold for the new blocks too
    if (MeasurementDifference d = measurement_difference(old.meta, meta)) {
      if (d.is_array)
        throw RunFileError("run file " + path + " was written with other " + d.name +
                           (d.name == "lags_steps" ? " (other lags)" : "") + "; cannot append");
      const bool text = old.meta.strings.count(d.name) > 0;
      const std::string q = text ? "'" : "";
      throw RunFileError("run file " + path + " was written with " + d.name + (text ? " " : " = ") +
                         q + d.first + q + ", this run has " + q + d.second + q +
                         "; cannot append (a new file, or the same settings)");
    }
    if (!old.has_u2_inst)
      throw RunFileError("run file " + path +
                         " was written by an older chutecorr (no layer/u2_inst); append to a "
                         "new file instead");
    nblocks_ = static_cast<long>(old.blocks.size());
    for (const Block &b : old.blocks) block_last_steps_.push_back(b.step_last);
    Hid file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!file.valid()) throw RunFileError("cannot open " + path + " for appending");
    // continue the frame tables after their last complete frame (the index checked and sized
    // as the reader's)
    if (H5Lexists(file, "frames", H5P_DEFAULT) > 0 &&
        H5Lexists(file, "frames/index", H5P_DEFAULT) > 0) {
      const long n = count_rows(file, path, "frames/index", 4);
      require_memory(path, "its frame index", 4.0 * n * sizeof(double));
      const Rows idx = read_rows(file, path, "frames/index", 4, n);
      nframes_ = idx.count;
      for (long f = 0; f < idx.count; ++f) {
        held_frame_steps_.push_back(idx.values[4 * f]);
        held_frame_row_ends_.push_back(idx.values[4 * f + 2] + idx.values[4 * f + 3]);
      }
      if (nframes_ > 0) nframe_rows_ = static_cast<long>(held_frame_row_ends_.back());
    }
    return;
  }
  // a new file is written under a temporary name and renamed when complete: a killed start
  // never leaves a half-made file under the run file's name
  const std::string tmp = path + ".part";
  // the new file's attributes and empty datasets take a few KiB: the room is checked (and
  // released again by the create's truncation)
  if (const int err = reserve_room(tmp, 64 << 10, true)) {
    std::remove(tmp.c_str());
    throw RunFileError("cannot create run file " + path + " (" + std::strerror(err) + ")");
  }
  errno = 0;
  Hid file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) throw RunFileError("cannot create run file " + path);
  try {
    write_attr_number(file, "schema_version", kRunFileSchema);
    // schema_version and shape are the writer's own (metadata read from a file holds them too)
    for (const auto &[k, v] : meta.numbers)
      if (k != "schema_version") write_attr_number(file, k, v);
    for (const auto &[k, v] : meta.arrays)
      if (k != "shape") write_attr_array(file, k, v);
    for (const auto &[k, v] : meta.strings) write_attr_string(file, k, v);
    // a sixth entry only for files with the time-mean sums, so that other files read as before
    std::vector<double> dims = {double(shape.nlags), double(shape.ncomp), double(shape.nr),
                                double(shape.nhist), double(shape.nz)};
    if (shape.time_mean || shape.map_nx > 0) dims.push_back(shape.time_mean ? 1 : 0);
    if (shape.map_nx > 0) dims.insert(dims.end(), {double(shape.map_nx), double(shape.map_ny)});
    write_attr_array(file, "shape", dims);
    create_steps(file);
    for (const BlockArray &f : Block::arrays(shape_))
      create_extendible(file, f.name, entry_dims(f));
    auto frames = meta.numbers.find("frames");
    if (frames != meta.numbers.end() && frames->second != 0) {
      create_table(file, "frames/index", 4, 64);
      create_table(file, "frames/data", 6, 4096);
    }
    file.close("close " + tmp);
  } catch (const RunFileError &) {
    std::remove(tmp.c_str());  // a half-made file under the temporary name helps nobody
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw RunFileError("cannot rename " + tmp + " to " + path + " (" + std::strerror(err) + ")");
  }
}

RunFileWriter::~RunFileWriter() = default;

bool RunFileWriter::append(const Block &b) {
  for (const BlockArray &f : Block::arrays(shape_))
    if ((b.*f.member).size() != f.size())
      throw RunFileError(std::string("block field ") + f.name + " has the wrong size");
  pending_blocks_.push_back(b);
  return flush();
}

bool RunFileWriter::flush() {
  if (pending_blocks_.empty() && pending_frames_.empty()) return true;
  QuietHdf5 quiet;
  if (locked_by_another(path_)) return false;
  const double bytes = pending_bytes();
  const long first_new = nblocks_ + 1,
             last_new = nblocks_ + static_cast<long>(pending_blocks_.size());
  if (const int err = reserve_room(path_, bytes, false))
    throw RunFileError("no room to write block " + std::to_string(first_new) +
                       (last_new > first_new ? " .. " + std::to_string(last_new) : "") + " to " +
                       path_ + " (" + std::strerror(err) + "; it reserves " +
                       std::to_string(reserved_bytes(bytes) >> 10) +
                       " KiB): stopped before writing it, so the file keeps its " +
                       std::to_string(nblocks_) + " blocks");
  errno = 0;
  const SignalsHeldWhileWriting held;  // declared first: released after the file is closed
  Hid file(H5Fopen(path_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) {
    if (locked_by_another(path_)) return false;  // taken between the check and the open
    throw RunFileError("cannot open " + path_ + " to write a block");
  }
  if (shrink_index_) {
    // mode rewind, before anything new is written: the block index first (step_last, a block's
    // completion mark, before the others), then the blocks' data and the frame tables, so that
    // a reader (or a kill) sees the kept rows only, never old rows past the rewind point
    for (const char *name : {"blocks/step_last", "blocks/step_first", "blocks/samples"})
      shrink_rows(file, name, static_cast<hsize_t>(nblocks_));
    for (const BlockArray &f : Block::arrays(shape_))
      shrink_rows(file, f.name, static_cast<hsize_t>(nblocks_));
    if (H5Lexists(file, "frames", H5P_DEFAULT) > 0) {
      shrink_rows(file, "frames/index", static_cast<hsize_t>(nframes_));
      shrink_rows(file, "frames/data", static_cast<hsize_t>(nframe_rows_));
    }
    shrink_index_ = false;
  }
  // the frames sampled since the last block, then the blocks' data, then their step index: a
  // reader sees a block only once its data are there
  for (const LayerFrameRecord &f : pending_frames_) write_frame(file, f);
  pending_frames_.clear();
  pending_frame_values_ = 0;
  long row = nblocks_;
  for (const Block &b : pending_blocks_) {
    const double first = static_cast<double>(b.step_first), last = static_cast<double>(b.step_last);
    for (const BlockArray &f : Block::arrays(shape_))
      append_row(file, f.name, entry_dims(f), row, (b.*f.member).data());
    append_row(file, "blocks/samples", {}, row, &b.samples);
    append_row(file, "blocks/step_first", {}, row, &first);
    append_row(file, "blocks/step_last", {}, row, &last);
    block_last_steps_.push_back(b.step_last);
    ++row;
  }
  for (const auto &[name, v] : raised_numbers_) {
    double held = -INFINITY;  // what an earlier run (appended to) recorded; a bad one is ignored
    if (H5Aexists(file, name.c_str()) > 0) {
      Hid a(H5Aopen(file, name.c_str(), H5P_DEFAULT), H5Aclose);
      Hid space(a.valid() ? H5Aget_space(a) : -1, H5Sclose);
      if (!space.valid() || H5Sget_simple_extent_npoints(space) != 1 ||
          H5Aread(a, H5T_NATIVE_DOUBLE, &held) < 0)
        held = -INFINITY;
    }
    updated_numbers_[name] = std::max(v, held);  // (a NaN held is v)
  }
  for (const auto &[name, v] : updated_numbers_) {
    if (H5Aexists(file, name.c_str()) > 0) H5Adelete(file, name.c_str());
    write_attr_number(file, name, v);
  }
  file.close("close " + path_);
  nblocks_ = row;
  pending_blocks_.clear();
  return true;
}

long RunFileWriter::continue_from(std::int64_t from, bool rewind) {
  long kept = 0;
  while (kept < nblocks_ && block_last_steps_[kept] <= from) ++kept;
  if (kept == nblocks_) return 0;
  if (!rewind)
    throw RunFileError(
        "run file " + path_ + " holds blocks up to step " +
        std::to_string(block_last_steps_.back()) + ", but this run goes on from step " +
        std::to_string(from) +
        " (a restart file older than the file's last block?): the steps after it would be "
        "counted twice. Go on from a newer restart file, or drop those blocks with mode rewind "
        "(inputs/chute.in: -var h5mode rewind)");
  const long dropped = nblocks_ - kept;
  nblocks_ = kept;
  block_last_steps_.resize(kept);
  long frames = 0;
  while (frames < nframes_ && held_frame_steps_[frames] <= static_cast<double>(from)) ++frames;
  nframes_ = frames;
  nframe_rows_ = frames ? static_cast<long>(held_frame_row_ends_[frames - 1]) : 0;
  shrink_index_ = true;
  return dropped;
}

double RunFileWriter::pending_bytes() const {
  // every kept block has the shape's sizes (append checks them), so one block's count serves all
  // (fix chute/h5 asks at every block while a reader holds the file: no pass over the kept blocks)
  double per_block = 3;  // samples, step_first, step_last
  for (const BlockArray &f : Block::arrays(shape_)) per_block += static_cast<double>(f.size());
  const double values = per_block * static_cast<double>(pending_blocks_.size());
  return (values + pending_frame_values_) * sizeof(double);
}

void RunFileWriter::append_frame(const LayerFrameRecord &f) {
  pending_frames_.push_back(f);  // written with the next block (or flush)
  pending_frame_values_ += 6.0 * static_cast<double>(f.ids.size()) + 4;  // a row each, the index
}

void RunFileWriter::write_frame(long file, const LayerFrameRecord &f) {
  const size_t n = f.ids.size();
  std::vector<double> rows(6 * n);
  for (size_t i = 0; i < n; ++i) {
    double *r = &rows[6 * i];
    r[0] = f.ids[i];
    r[1] = f.x[i];
    r[2] = f.y[i];
    r[3] = f.ux[i];
    r[4] = f.uy[i];
    r[5] = f.uz[i];
  }
  append_rows(file, "frames/data", 6, nframe_rows_, n, rows.data());
  double index[4] = {static_cast<double>(f.step), static_cast<double>(f.lag),
                     static_cast<double>(nframe_rows_), static_cast<double>(n)};
  append_rows(file, "frames/index", 4, nframes_, 1, index);  // index last: a frame is complete
  nframe_rows_ += static_cast<long>(n);
  ++nframes_;
}

Block RunFile::total() const {
  Block t;
  t.resize(shape);
  for (const Block &b : blocks) t.add(b);
  return t;
}

namespace {

// The largest entry of the shape attribute, and of the values of one block: sizes are checked
// as doubles before any is cast or allocated (a NaN, a negative or a 1e30 is undefined in the
// cast; a product beyond 2^40 doubles is no block fix chute/h5 writes).
constexpr double kMaxShapeEntry = 1e9;
constexpr double kMaxBlockValues = 1099511627776.0;  // 2^40

// The shape attribute as a BlockShape, every entry checked first.
BlockShape shape_of(const std::vector<double> &sh, const std::string &path) {
  if (sh.size() != 5 && sh.size() != 6 && sh.size() != 8)
    throw RunFileError(path + ": attribute shape must have 5, 6 or 8 entries");
  static const char *const names[] = {"lags",           "components",   "r points",
                                      "histogram bins", "profile bins", "time-mean flag",
                                      "map nx",         "map ny"};
  for (size_t i = 0; i < sh.size(); ++i) {
    const double lo = i < 3 ? 1 : 0, hi = i == 5 ? 1 : kMaxShapeEntry;
    if (!(sh[i] >= lo && sh[i] <= hi && sh[i] == std::floor(sh[i])))
      throw RunFileError(path + ": attribute shape: " + names[i] + " must be a whole number in " +
                         KeywordArgs::show(lo) + " .. " + KeywordArgs::show(hi) + ", got " +
                         KeywordArgs::show(sh[i]));
  }
  BlockShape shape{int(sh[0]), int(sh[1]), int(sh[2]),
                   int(sh[3]), int(sh[4]), sh.size() >= 6 && sh[5] != 0};
  if (sh.size() == 8) {
    shape.map_nx = int(sh[6]);
    shape.map_ny = int(sh[7]);
    // the map's points are centred on dx = dy = 0, (n - 1) / 2 either side (MapGrid): an even
    // count put every point half a spacing off, silently
    if ((shape.map_nx > 0 || shape.map_ny > 0) && (shape.map_nx % 2 == 0 || shape.map_ny % 2 == 0))
      throw RunFileError(path +
                         ": attribute shape: the map's points must be odd counts (centred "
                         "on zero), got " +
                         std::to_string(shape.map_nx) + " x " + std::to_string(shape.map_ny));
  }
  double values = 0;
  for (const BlockArray &f : Block::arrays(shape)) {
    double n = 1;
    for (size_t d : f.dims) n *= static_cast<double>(d);
    values += n;
  }
  if (values > kMaxBlockValues)
    throw RunFileError(path + ": attribute shape asks for " + KeywordArgs::show(values) +
                       " values per block, more than any run writes: the file is damaged");
  return shape;
}

}  // namespace

void require_regular_file(const std::string &path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw RunFileError(path + " is " + kind_of(st) + ", not a run file (an HDF5 file on disk)");
}

namespace {
std::string follow_links(const std::string &path, int links_followed) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return path;
  if (links_followed >= 40)  // the kernel's own limit for a path (ELOOP): a loop of links
    throw RunFileError("cannot write to " + path + ": too many symbolic links");
  if (char *target = ::realpath(path.c_str(), nullptr)) {
    std::string resolved(target);
    std::free(target);
    return resolved;
  }
  // a link to a file not there yet (or a loop): the file it names, beside the link if relative
  std::string target(4096, '\0');
  const ssize_t n = ::readlink(path.c_str(), target.data(), target.size());
  if (n <= 0 || static_cast<size_t>(n) >= target.size()) return path;
  target.resize(static_cast<size_t>(n));
  const size_t slash = path.rfind('/');
  if (target[0] != '/' && slash != std::string::npos) target = path.substr(0, slash + 1) + target;
  return follow_links(target, links_followed + 1);
}
}  // namespace

std::string follow_links(const std::string &path) {
  return follow_links(path, 0);
}

std::string run_file_destination(const std::string &path) {
  // an empty name made the file ".part", renamed onto "" (which fails, the .part left behind)
  if (path.empty()) throw RunFileError("a run file needs a name: the file name given is empty");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw RunFileError("cannot write a run file to " + path + ": it is " + kind_of(st) +
                       " (a run file is an HDF5 file on disk, written under a temporary name and "
                       "renamed onto its path, which would replace it)");
  return follow_links(path);
}

RunFile read_run_file(const std::string &path) {
  QuietHdf5 quiet;
  require_regular_file(path);  // before any open: a FIFO's open blocks until something writes it
  if (!std::ifstream(path)) throw RunFileError("cannot open run file " + path + ": no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw RunFileError(path + " is not an HDF5 file");
  Hid file(open_for_reading(path), H5Fclose);
  if (!file.valid()) throw RunFileError("cannot open run file " + path);
  RunFile rf;
  AttrCollector col{&rf.meta};
  hsize_t idx = 0;
  H5Aiterate2(file, H5_INDEX_NAME, H5_ITER_NATIVE, &idx, collect_attr, &col);
  auto it = rf.meta.numbers.find("schema_version");
  if (it == rf.meta.numbers.end())
    throw RunFileError(path + " is not a chutecorr run file (no schema_version)");
  if (it->second != kRunFileSchema)
    throw RunFileError(path + " has run-file schema version " + KeywordArgs::show(it->second) +
                       "; this fitcorr reads version " + std::to_string(kRunFileSchema));
  rf.schema = kRunFileSchema;
  rf.shape = shape_of(rf.meta.array("shape"), path);
  try {
    check_description(rf.meta, rf.shape);
  } catch (const RunFileError &e) {
    throw RunFileError(path + ": " + e.what());
  }
  // the block index (its last dataset is written last: a block is complete once it is there)
  const long nb = std::min({count_rows(file, path, "blocks/step_last", 1),
                            count_rows(file, path, "blocks/step_first", 1),
                            count_rows(file, path, "blocks/samples", 1)});
  // every array holds a row per block of the index (rows after them are of a block a killed
  // writer had begun); what the blocks take, read and then copied into Block, is checked first
  const std::vector<BlockArray> fields = Block::arrays(rf.shape);
  std::vector<bool> present(fields.size(), true);
  double values_per_block = 3;  // the index's
  for (size_t k = 0; k < fields.size(); ++k) {
    const BlockArray &f = fields[k];
    if (f.optional && H5Lexists(file, f.name, H5P_DEFAULT) <= 0) {
      present[k] = false;
      continue;
    }
    if (count_rows(file, path, f.name, static_cast<double>(f.size())) < nb)
      throw RunFileError(path + ": dataset " + f.name + " has fewer blocks than the index");
    values_per_block += 2.0 * static_cast<double>(f.size());
  }
  require_memory(path, "its " + std::to_string(nb) + " blocks",
                 static_cast<double>(nb) * values_per_block * sizeof(double));
  const Rows last = read_rows(file, path, "blocks/step_last", 1, nb);
  const Rows first = read_rows(file, path, "blocks/step_first", 1, nb);
  const Rows samples = read_rows(file, path, "blocks/samples", 1, nb);
  const auto every = rf.meta.numbers.find("every");
  for (long b = 0; b < nb; ++b) {
    const std::string row = " (row " + std::to_string(b) + "): the file is damaged";
    if (samples.values[b] < 0)
      throw RunFileError(path + ": dataset blocks/samples is negative" + row);
    if (samples.values[b] != std::floor(samples.values[b]))
      throw RunFileError(path + ": dataset blocks/samples holds a fractional count" + row);
    for (const Rows *steps : {&first, &last}) {  // steps are cast to 64-bit integers
      if (!(std::fabs(steps->values[b]) < 4.6e18))
        throw RunFileError(path + ": a block's step is beyond 64-bit range" + row);
      if (steps->values[b] < 0 || steps->values[b] != std::floor(steps->values[b]))
        throw RunFileError(path + ": a block's step is negative or fractional" + row);
    }
    if (samples.values[b] > 0 && first.values[b] > last.values[b])
      throw RunFileError(path + ": a block ends before it begins (steps " +
                         KeywordArgs::show(first.values[b]) + " to " +
                         KeywordArgs::show(last.values[b]) + ")" + row);
    // samples fall on multiples of `every` between the block's first and last step: more of
    // them (blocks/samples 1e300) divided every sum by a count no run took
    if (every != rf.meta.numbers.end() && every->second > 0 && samples.values[b] > 0 &&
        samples.values[b] > std::floor((last.values[b] - first.values[b]) / every->second) + 1)
      throw RunFileError(path + ": a block holds " + KeywordArgs::show(samples.values[b]) +
                         " samples, more than steps " + KeywordArgs::show(first.values[b]) +
                         " to " + KeywordArgs::show(last.values[b]) + " give at every " +
                         KeywordArgs::show(every->second) + row);
  }
  // every array read (and checked) before the blocks are allocated
  std::vector<Rows> arrays;
  for (size_t k = 0; k < fields.size(); ++k) {
    const BlockArray &f = fields[k];
    if (!present[k]) {
      rf.has_u2_inst = false;  // the only optional field so far
      arrays.emplace_back();
      continue;
    }
    arrays.push_back(read_rows(file, path, f.name, static_cast<double>(f.size()), nb));
    const Rows &r = arrays.back();
    if (f.non_negative)
      for (size_t i = 0; i < static_cast<size_t>(nb) * f.size(); ++i)
        if (r.values[i] < 0)
          throw RunFileError(path + ": dataset " + f.name + " holds a negative count or sum " +
                             "of squares (row " + std::to_string(i / f.size()) +
                             "): the file is damaged");
  }
  // a lag's frames and layer samples are counted once per sample of the block: more of them,
  // or sums in a block of no samples, would be divided by the samples of other blocks (one
  // block of a 20-block file set to 0 samples gave phi_bulk 0.553 for 0.525, exit 0)
  for (size_t k = 0; k < fields.size(); ++k) {
    if (arrays[k].values.empty()) continue;
    const std::string name = fields[k].name;
    const bool per_sample = name == "corr/frames" || name == "layer/samples";
    const size_t per = fields[k].size();
    for (long b = 0; b < nb; ++b)
      for (size_t i = 0; i < per; ++i) {
        const double v = arrays[k].values[b * per + i], n = samples.values[b];
        if ((per_sample && (v > n || v != std::floor(v))) || (n == 0 && v != 0))
          throw RunFileError(path + ": dataset " + name + " holds " +
                             (per_sample ? (v > n ? "more frames than the block's samples"
                                                  : "a fractional count of frames")
                                         : "sums in a block of no samples") +
                             " (row " + std::to_string(b) + "): the file is damaged");
      }
  }
  rf.blocks.resize(nb);
  for (long b = 0; b < nb; ++b) {
    Block &block = rf.blocks[b];
    block.resize(rf.shape);
    block.step_first = static_cast<std::int64_t>(first.values[b]);
    block.step_last = static_cast<std::int64_t>(last.values[b]);
    block.samples = samples.values[b];
    for (size_t k = 0; k < fields.size(); ++k) {
      if (arrays[k].values.empty()) continue;  // an optional field the file lacks: zeros
      const size_t per = fields[k].size();
      std::copy(arrays[k].values.begin() + b * per, arrays[k].values.begin() + (b + 1) * per,
                (block.*fields[k].member).begin());
    }
  }
  return rf;
}

std::vector<LayerFrameRecord> read_layer_frames(const std::string &path) {
  QuietHdf5 quiet;
  require_regular_file(path);
  std::vector<LayerFrameRecord> out;
  Hid file(open_for_reading(path), H5Fclose);
  if (!file.valid()) throw RunFileError("cannot open run file " + path);
  if (H5Lexists(file, "frames", H5P_DEFAULT) <= 0) return out;  // a run file without frames
  const long nindex = count_rows(file, path, "frames/index", 4);
  const long ndata = count_rows(file, path, "frames/data", 6);
  // the rows, and the frames made of them
  require_memory(path, "its " + std::to_string(nindex) + " frames",
                 (4.0 * nindex + 2 * 6.0 * ndata) * sizeof(double));
  const Rows index = read_rows(file, path, "frames/index", 4, nindex);
  const Rows data = read_rows(file, path, "frames/data", 6, ndata);
  for (long k = 0; k < index.count; ++k) {
    const double *e = &index.values[4 * k];
    // step, lag, first row, rows: whole numbers, the rows inside frames/data
    for (int i = 0; i < 4; ++i)
      if (!(e[i] >= 0 && e[i] < 4.6e18 && e[i] == std::floor(e[i])))
        throw RunFileError(path + ": dataset frames/index holds an entry that is no row or " +
                           "step (row " + std::to_string(k) + "): the file is damaged");
    if (e[2] + e[3] > static_cast<double>(data.count)) break;  // rows not all flushed
    LayerFrameRecord f;
    f.step = static_cast<std::int64_t>(e[0]);
    f.lag = static_cast<int>(std::min(e[1], 1e9));
    for (auto i = static_cast<size_t>(e[2]); i < static_cast<size_t>(e[2] + e[3]); ++i) {
      const double *r = &data.values[6 * i];
      f.ids.push_back(r[0]);
      f.x.push_back(r[1]);
      f.y.push_back(r[2]);
      f.ux.push_back(r[3]);
      f.uy.push_back(r[4]);
      f.uz.push_back(r[5]);
    }
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace chutecorr
