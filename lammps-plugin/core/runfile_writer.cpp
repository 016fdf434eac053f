// The run file's writer (RunFileWriter) and its lock (RunFileLock); the reader is runfile.cpp.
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

#include "fnv1a.h"
#include "hdf5_io.h"
#include "run_description.h"

namespace chutecorr {

using namespace h5io;

namespace {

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

}  // namespace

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

}  // namespace chutecorr
