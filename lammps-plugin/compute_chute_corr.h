/* compute chute/corr: per-frame numerator and denominator sums of C_ab(r) (Baran et al. 2006,
   Sec. II.B, Eq. (8)) for the layers and lags of a compute chute/layer. Global array: row k is r_k;
   column 1 is r, then for each lag its numerators (one per component) and its denominators (one
   per separation direction used). fix ave/time ... mode vector sums them over time; the ratio
   is taken at the end. See docs/compute_chute_corr.md. */
#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(chute/corr,ComputeChuteCorr);
// clang-format on
#else

#ifndef LMP_COMPUTE_CHUTE_CORR_H
#define LMP_COMPUTE_CHUTE_CORR_H

#include <memory>
#include <string>
#include <vector>

#include "compute.h"
#include "core/correlation.h"

namespace LAMMPS_NS {

class ComputeChuteCorr : public Compute {
 public:
  ComputeChuteCorr(class LAMMPS *, int, char **);
  ~ComputeChuteCorr() override;
  void init() override;
  void compute_array() override;

  // For fix chute/h5: this step's sums per lag, valid after compute_array().
  const chutecorr::CorrelationSpec &spec() const { return spec_; }
  const chutecorr::CorrelationSums &sums(int lag) const { return sums_[lag]; }
  class ComputeChuteLayer *layer() const {
    return layer_;
  }
  // The layer compute looked up again by its ID (it may have been defined anew between runs);
  // an error if it is gone, of another style, or has another lag count than the array's
  // columns. At init; fix chute/h5's init calls it too (fixes are initialised before computes).
  void find_layer();
  std::string method_name() const;
  // the mean subtracted from the velocities: instant, none or time (instant, with the sums for
  // the time-averaged mean); as the layer compute's when the keyword is not given
  std::string mean_name() const;
  void ensure_current();

 private:
  chutecorr::Correlator &correlator(int lag, long n);
  void check_plane() const;  // the box's x and y lengths still those of the spec
  void deal_lags();          // this sample's valid lags over the ranks (owner_)
  bool owns(int lag) const;  // is this rank the lag's owner this sample?

  std::string layer_id_;
  class ComputeChuteLayer *layer_ = nullptr;
  chutecorr::CorrelationSpec spec_;
  // in the order of the keyword's values: auto, direct, fft
  enum class Method { automatic, direct, fft } method_ = Method::automatic;
  enum class Mean { as_layer, instant, none, time } mean_ = Mean::as_layer;
  chutecorr::CorrelationColumns columns_{{}};
  std::vector<chutecorr::CorrelationSums> sums_;
  std::vector<int> owner_;  // the rank of each valid lag this sample (-1: not valid)
  std::unique_ptr<chutecorr::Correlator> direct_, fft_;
  double **array_storage_ = nullptr;
};

}  // namespace LAMMPS_NS

#endif
#endif
