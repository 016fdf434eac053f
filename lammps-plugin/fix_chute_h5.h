/* fix chute/h5: the run file. Every N steps it takes one sample of a compute chute/corr (and
   its compute chute/layer), of velocity histograms and of depth profiles, sums M samples into a
   block and appends each finished block to an HDF5 file (docs/run-file.md), flushed at once.
   One writer (rank 0). See docs/fix_chute_h5.md. */
#ifdef FIX_CLASS
// clang-format off
FixStyle(chute/h5,FixChuteH5);
// clang-format on
#else

#ifndef LMP_FIX_CHUTE_H5_H
#define LMP_FIX_CHUTE_H5_H

#include <memory>
#include <optional>
#include <string>

#include "core/profile.h"
#include "core/run_description.h"
#include "core/runfile.h"
#include "fix.h"

namespace LAMMPS_NS {

class FixChuteH5 : public Fix {
 public:
  FixChuteH5(class LAMMPS *, int, char **);
  ~FixChuteH5() override;
  int setmask() override;
  void init() override;
  void end_of_step() override;
  void post_run() override;

 private:
  // blocks kept in memory while another program holds the file, at most (a day of blocks of
  // ~10 s, tens of KB each), and at most 1 GiB of them (a block with raw frames or a 2-D map is
  // megabytes: 10 000 of them would exhaust the memory first): then the run stops, naming the
  // reader as the cause
  static constexpr size_t kMaxKeptBlocks = 10000;
  static constexpr double kMaxKeptBytes = 1024.0 * 1024 * 1024;
  // raw frames kept for the next block are written once they exceed this, without waiting for the
  // block's end: a block of many samples (M is the user's) kept them all in memory (a 400-grain
  // layer with 5 lags: 96 kB a sample, 10 GB for M = 100 000)
  static constexpr double kFrameFlushBytes = 16.0 * 1024 * 1024;
  void refuse_a_file_in_use() const;
  void open_file();
  void sample();
  void write_block();
  void fail_together(int ok, std::string message, const std::string &prefix);
  chutecorr::RunMetadata metadata() const;        // scene_metadata() and the user's attr
  chutecorr::RunMetadata scene_metadata() const;  // what the run file says of the scene
  chutecorr::BlockShape request_shape() const;    // a block's shape for the computes' request
  void check_request_unchanged() const;
  // grains above the profiles' top (rank 0): said once, their most in a sample kept for the file
  void note_grains_above_profiles(long long count);
  chutecorr::RunDescription block_attributes() const;  // the per-block attributes, as of now
  void note_block_attributes(const chutecorr::RunDescription &now);  // for the next block
  bool first_empty_layer();  // the block's layer held no grain, and no block's before it
  std::string empty_layer_message(bigint step) const;
  std::optional<chutecorr::RunDescription> last_run_attributes_;  // rank 0
  double above_profiles_max_ = 0;
  bool above_profiles_reported_ = false;
  double dt_at_open_ = 0;
  chutecorr::RunMetadata opened_;  // metadata() when the file was opened

  int per_block_;
  std::string path_, corr_id_;
  class ComputeChuteCorr *corr_ = nullptr;
  class ComputeChuteLayer *layer_ = nullptr;
  chutecorr::RunFileWriter::Mode mode_ = chutecorr::RunFileWriter::Mode::create;
  bool rewind_ = false;            // mode rewind
  chutecorr::HistogramSpec hist_;  // histogram of u / sqrt(<u^2>) over [-range, range)
  double profile_bin_ = 0.9;
  bool frames_ = false;
  bool empty_layer_reported_ = false;
  bool layer_group_empty_ = false;  // the layer compute's group held no atom at init
  chutecorr::ProfileGrid grid_;
  chutecorr::BlockShape shape_;
  chutecorr::Block block_;
  chutecorr::RunMetadata user_attrs_;
  std::unique_ptr<chutecorr::RunFileWriter> writer_;
  bigint last_sample_ = -1;
  // the last step of the file's blocks when it was opened (an appended file's; none: kNoStep)
  std::int64_t measured_up_to_ = chutecorr::RunFileWriter::kNoStep;
};

}  // namespace LAMMPS_NS

#endif
#endif
