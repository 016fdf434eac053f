// The chutecorr run file (HDF5), schema version 1. Documented in docs/run-file.md.
//
// A run file is a sequence of blocks (block.h: what a block holds and the layout of its
// arrays). The writer opens the file only to add a finished block and closes it again, so a run
// that is killed leaves a readable file with all finished blocks.
#pragma once
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "block.h"

namespace chutecorr {

constexpr int kRunFileSchema = 1;

struct RunFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Attributes of the run: numbers, arrays of numbers and strings, stored on the root group.
struct RunMetadata {
  std::map<std::string, double> numbers;
  std::map<std::string, std::vector<double>> arrays;
  std::map<std::string, std::string> strings;
  double number(const std::string &key) const;
  const std::vector<double> &array(const std::string &key) const;
  const std::string &string(const std::string &key) const;
  bool has(const std::string &key) const {  // as a number, array or string
    return numbers.count(key) > 0 || arrays.count(key) > 0 || strings.count(key) > 0;
  }
};

// One raw layer frame (optional in the file): atom IDs, positions in the plane and u.
struct LayerFrameRecord {
  std::int64_t step = 0;
  int lag = 0;  // index into lags_steps
  std::vector<double> ids, x, y, ux, uy, uz;
};

// The one-writer lock of a run file: an flock on PATH.writer-lock (a name too long for the
// directory cut, with a hash of the whole name), held while the object lives (the kernel drops it
// with the process: a killed run leaves no stale lock; a file system without flock: no lock).
// Throws RunFileError naming the lock if another writer holds it.
class RunFileLock {
 public:
  explicit RunFileLock(const std::string &run_file);
  ~RunFileLock();
  RunFileLock(const RunFileLock &) = delete;
  RunFileLock &operator=(const RunFileLock &) = delete;

 private:
  std::string path_;
  int fd_ = -1;
};

class RunFileWriter {
 public:
  enum class Mode { create, append, overwrite };
  // create: error if the file exists; append: continue an existing file of the same shape
  // (new metadata is ignored) or create it; overwrite: replace. One writer per file: a second
  // (another process, or another writer here) is refused while this one lives.
  RunFileWriter(const std::string &path, Mode mode, const BlockShape &shape,
                const RunMetadata &meta);
  ~RunFileWriter();
  RunFileWriter(const RunFileWriter &) = delete;
  RunFileWriter &operator=(const RunFileWriter &) = delete;
  // Opens the file, writes the frames since the last block and the block, and closes it: between
  // blocks the file is closed and consistent, so a killed run keeps every finished block in a
  // file that h5dump and h5py open as it is.
  // Returns false when another program holds the file (HDF5's lock: a reader that keeps it
  // open, h5py say): the block is kept in memory, and written with the next append or flush.
  bool append(const Block &b);
  bool flush();  // writes the blocks kept; false while the file is still held
  size_t pending() const { return pending_blocks_.size(); }
  double pending_bytes() const;  // the data of the blocks and frames kept (what they will write)
  // Raw frames go to frames/index and frames/data, which exist if the metadata number "frames"
  // was non-zero when the file was created; they are written with the next block or flush.
  void append_frame(const LayerFrameRecord &f);
  long blocks() const { return nblocks_; }
  // the last step of the file's last block, kept or written (kNoStep: none)
  static constexpr std::int64_t kNoStep = INT64_MIN;
  std::int64_t last_step() const {
    return block_last_steps_.empty() ? kNoStep : block_last_steps_.back();
  }
  // A run that goes on from step `from` (its restart file's): blocks the file holds beyond it
  // would count those steps twice (a continuation from a restart file older than the file's last
  // block). Refused with a RunFileError naming both steps; with `rewind`, they (and the raw frames
  // after `from`) are dropped instead, when the first new block is written (until then the file
  // is as it was). Returns the number of blocks dropped.
  long continue_from(std::int64_t from, bool rewind);
  // A file attribute that the run updates (e.g. stationarity_verdict): written with each block.
  void set_number(const std::string &name, double v) { updated_numbers_[name] = v; }
  // One that says the most of something ever seen (grains_below_base_max): written with each
  // block as the larger of v and what the file holds, so that a run appending to a file keeps
  // an earlier run's alarm.
  void raise_number(const std::string &name, double v) { raised_numbers_[name] = v; }

 private:
  void write_frame(long file, const LayerFrameRecord &f);
  RunFileLock lock_;  // first: taken before anything else, released even if the constructor throws
  std::string path_;
  long nblocks_ = 0;
  long nframes_ = 0, nframe_rows_ = 0;
  std::vector<std::int64_t> block_last_steps_;  // of every block, held or written
  // of an appended file: each frame's step and its first row after it
  std::vector<double> held_frame_steps_, held_frame_row_ends_;
  bool shrink_index_ = false;  // blocks were dropped: the block index shrinks before new rows
  BlockShape shape_;
  std::vector<LayerFrameRecord> pending_frames_;
  double pending_frame_values_ = 0;  // what they will write (counted as they come: asked per frame)
  std::vector<Block> pending_blocks_;
  std::map<std::string, double> updated_numbers_, raised_numbers_;
};

struct RunFile {
  int schema = 0;
  BlockShape shape;
  RunMetadata meta;
  std::vector<Block> blocks;
  bool has_u2_inst = true;  // false for files written before layer/u2_inst existed
  Block total() const;      // all blocks added
};

// Reads a whole run file; throws RunFileError with a clear message (missing file, not HDF5,
// other schema version, inconsistent shapes).
RunFile read_run_file(const std::string &path);
// A reader's check, before any open: an existing path that is not a regular file is refused,
// naming what it is (a FIFO blocked the open until something wrote into it: a hang).
void require_regular_file(const std::string &path);
// The path a run file is written to: a device, FIFO, socket or folder is refused (the finished
// file is renamed onto its path: `-o /dev/null` replaced the device with a file, for the whole
// machine when run as root); a symbolic link is followed, so that its target is written and the
// link stays (it was replaced by a file).
std::string run_file_destination(const std::string &path);
// The file a path names through its symbolic links (a link to a file not there yet included), for
// writers that rename a finished file onto it: renamed onto the link, the file replaced the link.
std::string follow_links(const std::string &path);

// The raw layer frames of a run file (empty if it has none).
std::vector<LayerFrameRecord> read_layer_frames(const std::string &path);

}  // namespace chutecorr
