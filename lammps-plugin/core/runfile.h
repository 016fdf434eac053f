// The chutecorr run file (HDF5), schema version 1. Documented in docs/run-file.md.
//
// A run file is a sequence of blocks; each block holds sums over the samples taken in it, so
// that blocks can be combined (and resampled for error bars) without the raw frames. Every
// finished block is flushed; the file is opened in SWMR mode, so a run that is killed leaves a
// readable file with all finished blocks.
#pragma once
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace chutecorr {

constexpr int kRunFileSchema = 1;

struct RunFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Sizes of everything a block holds.
struct BlockShape {
  int nlags = 1;  // lags
  int ncomp = 1;  // correlation components
  int nr = 1;     // r grid points
  int nhist = 0;  // velocity-histogram bins (0: none)
  int nz = 0;     // depth-profile bins (0: none)
  bool operator==(const BlockShape &o) const {
    return nlags == o.nlags && ncomp == o.ncomp && nr == o.nr && nhist == o.nhist && nz == o.nz;
  }
};

// Attributes of the run: numbers, arrays of numbers and strings, stored on the root group.
struct RunMetadata {
  std::map<std::string, double> numbers;
  std::map<std::string, std::vector<double>> arrays;
  std::map<std::string, std::string> strings;
  double number(const std::string &key) const;
  const std::vector<double> &array(const std::string &key) const;
  const std::string &string(const std::string &key) const;
};

struct Block {
  std::int64_t step_first = 0, step_last = 0;
  double samples = 0;  // samples taken in the block
  // correlation sums over the block's frames
  std::vector<double> corr_numerator;    // [nlags][ncomp][nr]
  std::vector<double> corr_denominator;  // [nlags][2][nr]  (alpha = x, y)
  std::vector<double> corr_frames;       // [nlags] frames with a valid layer
  // layer statistics, summed over the valid samples
  std::vector<double> layer_samples;  // [nlags] valid samples
  std::vector<double> layer_count;    // [nlags] sum of N_layer
  std::vector<double> layer_vbar;     // [nlags][3] sum of vbar
  std::vector<double> layer_u2;       // [nlags][3] sum of <u^2>
  std::vector<double> hist;           // [nlags][3][nhist] counts of u in bins
  // instantaneous velocity fluctuations of the layer (grain velocities, not displacements):
  // sums of <u_x^2>, <u_y^2>, <u_z^2> and the number of samples with a non-empty layer. Files
  // written before it existed read as zeros (RunFile::has_u2_inst false).
  std::vector<double> layer_u2_inst;  // [4]
  // depth profiles, summed over samples
  std::vector<double> profile_volume;  // [nz] grain volume inside each bin
  std::vector<double> profile_count;   // [nz] grain centres in each bin
  std::vector<double> profile_vx;      // [nz] sum of v_x of those grains
  std::vector<double> profile_v2;      // [nz][3] sum of (v_a - <v_a>_bin,sample)^2 (temperature)
  void resize(const BlockShape &s);    // zero-filled
  void add(const Block &o);            // sums; steps span both
};

// One raw layer frame (optional in the file): atom IDs, positions in the plane and u.
struct LayerFrameRecord {
  std::int64_t step = 0;
  int lag = 0;  // index into lags_steps
  std::vector<double> ids, x, y, ux, uy, uz;
};

class RunFileWriter {
 public:
  enum class Mode { create, append, overwrite };
  // create: error if the file exists; append: continue an existing file of the same shape
  // (new metadata is ignored) or create it; overwrite: replace.
  RunFileWriter(const std::string &path, Mode mode, const BlockShape &shape,
                const RunMetadata &meta);
  ~RunFileWriter();
  RunFileWriter(const RunFileWriter &) = delete;
  RunFileWriter &operator=(const RunFileWriter &) = delete;
  // Opens the file, writes the frames since the last block and the block, and closes it: between
  // blocks the file is closed and consistent, so a killed run keeps every finished block in a
  // file that h5dump and h5py open as it is.
  void append(const Block &b);
  // Raw frames go to frames/index and frames/data, which exist if the metadata number "frames"
  // was non-zero when the file was created; they are written with the next block.
  void append_frame(const LayerFrameRecord &f);
  long blocks() const { return nblocks_; }
  // A file attribute that the run updates (e.g. grains_below_base_max): written with each block.
  void set_number(const std::string &name, double v) { updated_numbers_[name] = v; }

 private:
  void write_frame(long file, const LayerFrameRecord &f);
  std::string path_;
  long nblocks_ = 0;
  long nframes_ = 0, nframe_rows_ = 0;
  BlockShape shape_;
  std::vector<LayerFrameRecord> pending_frames_;
  std::map<std::string, double> updated_numbers_;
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

// The raw layer frames of a run file (empty if it has none).
std::vector<LayerFrameRecord> read_layer_frames(const std::string &path);

}  // namespace chutecorr
