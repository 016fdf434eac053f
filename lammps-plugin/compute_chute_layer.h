/* compute chute/layer: per-layer displacement velocities over one or more lags (Baran et al.
   2006, Eqs. vel, mv, ua). Global array, one row per lag: N_layer, vbar_x, vbar_y, vbar_z,
   <u_x^2>, <u_y^2>, <u_z^2>, valid. Per-atom u of the first lag only with "peratom yes".
   See docs/compute_chute_layer.md. */
#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(chute/layer,ComputeChuteLayer);
// clang-format on
#else

#ifndef LMP_COMPUTE_CHUTE_LAYER_H
#define LMP_COMPUTE_CHUTE_LAYER_H

#include <string>
#include <vector>

#include "compute.h"
#include "core/correlation.h"
#include "core/layer.h"

namespace LAMMPS_NS {

class ComputeChuteLayer : public Compute {
 public:
  ComputeChuteLayer(class LAMMPS *, int, char **);
  ~ComputeChuteLayer() override;
  void init() override;
  void compute_array() override;
  void compute_peratom() override;
  double memory_usage() override;

  // For compute chute/corr and fix chute/h5, valid after compute_array() at this step.
  int nlags() const { return static_cast<int>(lags_.size()); }
  bigint lag_steps(int l) const { return lags_[l]; }
  int every() const { return every_; }
  bool valid(int l) const { return valid_[l]; }
  const chutecorr::LayerFrame &frame(int l) const { return frames_[l]; }
  const std::vector<tagint> &tags(int l) const { return tags_[l]; }
  const chutecorr::LayerVelocities &velocities(int l) const { return velocities_[l]; }
  const chutecorr::LayerSpec &layer() const { return layer_; }
  // The layer's grains now, from their velocities: count and <(u^inst)^2> (Table I).
  // Computed on the first call at a step (only fix chute/h5 asks: nothing else pays for it).
  const chutecorr::LayerVelocities &instantaneous();
  bool subtracts_instant_mean() const { return subtract_mean_; }
  double zbase() const { return zbase_; }
  int snapshots() const { return snapshots_; }
  void ensure_current();

 private:
  void check_box() const;             // orthogonal, z not periodic
  void check_no_base_grains() const;  // of fix chute/base, in a bulk layer
  void gather_layers(bigint now, bool with_velocities);
  void set_instantaneous(std::vector<chutecorr::Vec3> v);
  std::vector<const double *> gather_by_tag(const std::vector<double> &mine, int per,
                                            std::vector<double> &storage);
  double surface_threshold(int count);

  int every_ = 100;
  std::vector<bigint> lags_;
  int snapshots_ = 50;
  chutecorr::LayerSpec layer_;
  double zbase_ = 0.0;
  bool subtract_mean_ = true;
  bool peratom_ = false;
  std::string history_id_;
  class FixChuteHistory *history_ = nullptr;

  std::vector<bool> valid_;
  std::vector<chutecorr::LayerFrame> frames_;
  std::vector<std::vector<tagint> > tags_;  // atom IDs of each frame, in frame order
  std::vector<chutecorr::LayerVelocities> velocities_;
  chutecorr::LayerVelocities instantaneous_;
  bigint instantaneous_step_ = -1;
  bool instantaneous_wanted_ = false;  // set by the first instantaneous() call
  double **array_storage_ = nullptr;
  double **peratom_u_ = nullptr;
  int nmax_ = 0;
};

}  // namespace LAMMPS_NS

#endif
#endif
