/* fix chute/history: internal per-atom store of compute chute/layer.
   Keeps, for every atom of the group (NaN for others), its exactly unwrapped position (advanced
   by minimum-image increments every N steps from its image-unwrapped one when it joined the
   group, so it never depends on image flags afterwards, which wrap after 512 box lengths) and,
   for each lag dt_l, a ring of K_l + 1 snapshots taken every dt_l / K_l steps.
   Arrays migrate with their atoms between ranks and go into restart files. Stored slot-major:
   one array of xyz per snapshot slot (and one of the positions), so that a snapshot is a
   streaming copy of the positions, not a write into every grain's scattered row; each atom
   holds a row number, so that LAMMPS moving an atom (sorting, exchange) moves one int. */
#ifdef FIX_CLASS
// clang-format off
FixStyle(chute/history,FixChuteHistory);
// clang-format on
#else

#ifndef LMP_FIX_CHUTE_HISTORY_H
#define LMP_FIX_CHUTE_HISTORY_H

#include <vector>

#include "fix.h"

namespace LAMMPS_NS {

class FixChuteHistory : public Fix {
 public:
  // args: ID group chute/history every lag1 ... lagn snapshots K
  FixChuteHistory(class LAMMPS *, int, char **);
  ~FixChuteHistory() override;
  int setmask() override;
  void setup(int) override;
  void post_run() override;
  void end_of_step() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

  // Its bounds (compute chute/layer checks its keywords against them before making the fix) and
  // the values it keeps per grain: 3 + 3 sum_l (min(lag_l / every, snapshots) + 1).
  static constexpr int kMaxLags = 64;
  static constexpr int kMaxSnapshots = 1000;
  static constexpr double kMaxValuesPerGrain = 4096;  // 32 kB a grain
  static double values_per_grain(const std::vector<bigint> &lags, bigint every, int snapshots);

  int nlags() const { return static_cast<int>(lags_.size()); }
  bigint lag(int l) const { return lags_[l]; }
  int every() const { return every_; }
  int slots(int l) const { return slots_[l]; }
  bigint stride(int l) const { return stride_[l]; }
  // Unwrapped position of local atom i now (as of the last update).
  const double *unwrapped(int i) const { return &arrays_[0][3 * static_cast<size_t>(row_[i])]; }
  // Snapshot of local atom i taken lag(l) steps before `now`, or nullptr if none was taken then
  // (the atom did not exist yet, or the run is younger than the lag). Valid only when
  // now % stride(l) == 0.
  const double *snapshot_before(int i, int l, bigint now) const;
  bool lag_ready(int l, bigint now) const;

 private:
  void advance(bigint now, bool integrating);  // integrating: not a setup, not a rerun frame
  // the positions brought to `now` (no snapshot); whether a grain moved too far to be followed
  bool follow(bigint now, bool integrating);
  void stop_if_too_far(bool too_far, bigint steps, bool rerun_hint);
  void restart_moved_grains();  // grains moved between runs, not by the dynamics
  void forget_snapshots(const std::string &why);
  bool has_snapshots() const;
  void follow_newcomers();  // grains that joined the group between runs
  // the array of lag l's snapshot slot (array 0 holds the unwrapped positions)
  int slot_array(int l, int slot) const { return 1 + offset_[l] + slot; }
  int take_row();
  void start_row(int i);                  // atom i's position from its image flags, no snapshots
  void gather(int i, double *out) const;  // atom i's ncols_ values, positions first
  void scatter(int i, const double *in);  // the inverse

  int every_;
  std::vector<bigint> lags_, stride_;
  std::vector<int> slots_, offset_;
  std::vector<std::vector<bigint> > stamp_;  // time stamp of each slot, -1 if empty
  int ncols_;
  bigint last_update_ = -1;
  bool gap_reported_ = false;                     // a sample step skipped (rerun): said once
  double dt_ = -1;                                // the timestep of the snapshots
  bigint expected_from_ = -1, expected_to_ = -1;  // where the next run's setup should be
  bigint positions_step_ = -1;                    // the positions' step (-1: not known)
  std::vector<std::vector<double> > arrays_;      // [array][3 row + a]
  std::vector<int> row_;                          // local atom -> its row in every array
  std::vector<int> free_rows_;                    // rows known to be no atom's
  size_t rows_ = 0;                               // rows in every array
};

}  // namespace LAMMPS_NS

#endif
#endif
