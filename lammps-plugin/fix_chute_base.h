/* fix chute/base: the rough-base chute scene of Silbert et al. (2001) as used by Baran et al.
   (2006): creates a sealed rough base of immobile grains and the flowing grains above it,
   applies gravity tilted by theta, keeps the base immobile, and reports the state of the flow.
   See docs/fix_chute_base.md. */
#ifdef FIX_CLASS
// clang-format off
FixStyle(chute/base,FixChuteBase);
// clang-format on
#else

#ifndef LMP_FIX_CHUTE_BASE_H
#define LMP_FIX_CHUTE_BASE_H

#include <cmath>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "core/base_file.h"
#include "core/breathing.h"
#include "core/packing.h"
#include "core/stationarity.h"
#include "core/steady_state.h"
#include "fix.h"

namespace LAMMPS_NS {

class FixChuteBase : public Fix {
 public:
  // The global vector, element by element (f_ID[i] is element i - 1; docs/fix_chute_base.md
  // "Output" and the thermo line of inputs/chute.in follow this order).
  enum Element {
    kHeight,              // 1: flow height h = 2 <z - z0>
    kFlowing,             // 2: flowing grains
    kVx,                  // 3: <v_x>
    kFroude,              // 4: <v_x> / sqrt(g h)
    kKineticEnergy,       // 5: kinetic energy per flowing grain
    kDriftKeHalves,       // 6: flow-state window: newer against older half, kinetic energy
    kDriftVxHalves,       // 7: the same for <v_x>
    kFlowState,           // 8: 0 undetermined, 1 steady, 2 accelerating, 3 decelerating, 4 stopped
    kBreathingPeriod,     // 9
    kBreathingAmplitude,  // 10
    kBreathingSignificance,  // 11
    kBelowBase,              // 12: flowing grains below the lowest base centre
    kStationarity,           // 13: 0 unknown, 1 stationary, 2 relaxing
    kDriftVx,                // 14: relative drift per 1e6 steps, and its error (15)
    kDriftVxError,
    kDriftKe,  // 16, 17
    kDriftKeError,
    kDriftHeight,  // 18, 19 (phi of the pile drifts by minus this)
    kDriftHeightError,
    kElements
  };
  // The stationarity monitor's series, in the order it is given them.
  enum MonitorQuantity { kMonitorHeight, kMonitorVx, kMonitorKe };

  FixChuteBase(class LAMMPS *, int, char **);
  ~FixChuteBase() override;
  int setmask() override;
  void post_constructor() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void end_of_step() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  // For other chutecorr styles: base top, tilt and gravity of this scene.
  double zbase() const { return zbase_; }
  double theta_degrees() const { return theta_deg_; }
  double gravity() const { return g_; }
  double diameter() const { return diameter_; }         // of the flowing grains
  int base_groupbit() const { return base_groupbit_; }  // the frozen base grains' group
  // Most flowing grains seen below the lowest base-grain centre at once (a leaking base).
  double below_base_max() const { return below_base_max_; }
  // The stationarity verdict (0 unknown, 1 stationary, 2 relaxing) and, for quantity q = 0 (h),
  // 1 (<v_x>), 2 (kinetic energy per grain), the relative drift per 10^6 steps and its error.
  int stationarity() const;
  double drift_per_million(int q, bool error) const;

 private:
  struct Diagnostics {
    double nflow = 0, height = 0, vx = 0, froude = 0, ke = 0, below_base = 0;
    bool finite = true;
  };
  void check_box() const;    // orthogonal, x and y periodic, z not
  void check_plane() const;  // the box as check_box says, and its plane the fix's
  void check_stability(double max_transverse) const;
  void parse(int narg, char **arg);  // parse_keywords, errors as LAMMPS errors
  void parse_keywords(int narg, char **arg);
  void check_combinations();
  void create_scene();
  std::vector<chutecorr::Sphere> read_base_file(const chutecorr::PeriodicPlane &plane) const;
  void check_base_in_box(const std::vector<chutecorr::Sphere> &base, double lowest,
                         const std::string &of = "") const;
  bigint count_type(int t) const;
  std::vector<chutecorr::Sphere> gather_type(int t) const;
  void insert_local(const std::vector<chutecorr::Sphere> &grains, int t, int extra_groupbit,
                    double density, bool bagnold, double zlo, double zhi);
  Diagnostics measure() const;
  void watch_breathing(double height);
  void restart_monitors_after_a_time_jump();
  void check_restored_scene();

  // scene
  double theta_deg_, g_ = 1.0;
  double gvec_[3];
  int flow_type_ = 1, base_type_ = 2;
  double diameter_ = 1.0, density_;
  chutecorr::GeneratedBaseOptions generated_;  // bdiameter bthick bcover probe
  double zbase_ = 0.0;
  chutecorr::BaseFileOptions base_file_;  // bfile: the base of a data file, tiled, in its z frame
  chutecorr::FillOptions fill_;           // fill/height, count, packing, bagnold
  int seed_ = -1;
  std::string base_group_ = "chute_base";
  int base_groupbit_ = 0;
  std::string freeze_id_;
  double base_lowest_ = -INFINITY;  // lowest base-grain centre (set up at each run)
  double below_base_max_ = 0;
  bool leak_reported_ = false;
  bigint base_grains_ = 0;  // base grains at the first run's setup: fewer later means deleted
  bool short_window_reported_ = false;  // a window from h too short for a verdict, said once

  // flow-state monitor
  chutecorr::SteadyStateOptions steady_;
  int steady_every_ = 1000;
  double local_vt2max_ = 0.0;
  double stop_speed_ = -1, unstable_speed_ = -1, box_height_ = 0;
  double plane_lx_ = 0, plane_ly_ = 0;  // the box in x and y when the fix was defined
  std::unique_ptr<chutecorr::SteadyStateMonitor> monitor_;
  // stationarity verdict over a window of 200 tau0 (h/20)^2 (or keyword stationary)
  std::unique_ptr<chutecorr::StationarityMonitor> stationarity_;
  chutecorr::StationarityOptions stationary_;
  bigint diag_step_ = -1;
  Diagnostics diag_;
  double last_sample_step_ = -1;  // of the monitors (a gap other than nevery: a time jump)
  bool time_jump_reported_ = false;
  double restored_dt_ = -1;  // the timestep of a restart file's window, until the first setup
  std::uint64_t restored_contact_law_ = 0;  // its contact law (contact_law_hash), 0: not recorded

  // breathing-mode detector on the flow height
  chutecorr::BreathingOptions breathing_options_;
  std::deque<double> heights_;
  int breathing_countdown_ = 0;
  bool breathing_reported_ = false;
  chutecorr::Oscillation breathing_;
};

}  // namespace LAMMPS_NS

#endif
#endif
