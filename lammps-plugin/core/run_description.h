// The run file's description of its run: the one place that knows the root attributes' names,
// types and defaults (docs/run-file.md, "Root attributes"). fix chute/h5 fills it and writes it,
// fitcorr's import and the synthetic test files make it, the analysis reads it. Adding an
// attribute is a member and a row of fields() below, in this file (and a line in the docs).
#pragma once
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "runfile.h"

namespace chutecorr {

struct RunDescription {
  // provenance
  std::string creator, lammps_version, plugin_version, pair_style;
  std::string contact_law;  // contact_law.h: the pair style and a hash of its coefficients
  // the scene (fix chute/base), in the run file's z frame
  double theta = NAN, g = NAN, zbase = 0, area = NAN;  // g NaN: not given (readers take 1)
  double diameter = NAN;    // of the flowing grains; NaN: not given (readers take 1, units lj)
  std::vector<double> box;  // xlo xhi ylo yhi zlo zhi
  // sampling
  double dt = NAN, every = NAN, samples_per_block = NAN;
  std::vector<double> lags_steps, lags_tau;
  // the layer (compute chute/layer)
  std::string layer;  // e.g. "bulk z 11.5 half 0.5"
  double layer_zcenter = NAN, layer_half = NAN, layer_surface_count = 0, layer_is_surface = 0;
  double snapshots = NAN;
  // the correlations (compute chute/corr)
  std::string components, method, mean;
  double dr = NAN, nr = NAN, width = NAN, tolerance = NAN, fft_tolerance = NAN;
  double map_dx = NAN, map_dy = NAN;  // the 2-D map's grid spacing (compute chute/corr map)
  // histograms, profiles, frames (fix chute/h5)
  double hist_range = 6.0, profile_bin = 0, profile_zlo = 0, frames = 0;
  // updated with every block (fix chute/h5 from fix chute/base)
  double grains_below_base_max = 0, stationarity_verdict = 0;
  // ... and from its profiles: the most grains in one sample above their top (NaN: not known)
  double grains_above_profiles_max = NAN;
  double drift_h = NAN, drift_h_err = NAN, drift_vx = NAN, drift_vx_err = NAN, drift_ke = NAN,
         drift_ke_err = NAN;  // relative, per 1e6 steps (fix chute/base elements 14-19)
  // the user's `attr NAME value` (e.g. h, kn, gamman, mu): never one of the names above
  std::map<std::string, double> user;

  RunMetadata to_metadata() const;  // NaN numbers and empty strings/arrays are left out
  static RunDescription from_metadata(const RunMetadata &m);  // absent: the defaults above
  double user_number(const std::string &name, double missing = NAN) const;

  // True for a name this description (or the file's own schema_version, shape) owns.
  static bool is_reserved(const std::string &name);
  // The attributes that say what the blocks measure: a file's blocks must agree on them
  // (appending checks them).
  static const std::vector<std::string> &measurement_names();
  // Attributes rewritten with each block (fix chute/h5's set_number); those named *_max say the
  // most ever seen, so that a run appending to a file keeps an earlier run's (raise_number).
  static const std::vector<std::string> &per_block_names();
  static bool is_running_max(const std::string &name) {
    return name.size() > 4 && name.compare(name.size() - 4, 4, "_max") == 0;
  }
};

// Throws RunFileError naming the first root attribute that cannot describe blocks of `shape`:
// a reserved name of the wrong kind (a string theta), a number that is not finite (any name),
// lags_steps or lags_tau not one entry per lag or not lags_steps x dt, an nr other than the
// shape's, a size, time or length that is not positive (dt, every, dr, width, area, g, ...), a
// count that is not whole (every, samples_per_block, ...), an area other than the box's x y
// extent, a theta outside (-90, 90). Absent attributes are not checked (the analysis says what
// it lacks). read_run_file calls it: no reader sees such a file.
void check_description(const RunMetadata &m, const BlockShape &shape);

// The first measurement attribute (RunDescription::measurement_names(), less `except`) on which
// two files' attributes differ; an attribute that either lacks is not compared. Appending to a
// run file and fitcorr's --replicas both refuse on one.
struct MeasurementDifference {
  std::string name;           // empty: none
  std::string first, second;  // the two values as text (arrays: empty)
  bool is_array = false;
  explicit operator bool() const { return !name.empty(); }
};
MeasurementDifference measurement_difference(const RunMetadata &first, const RunMetadata &second,
                                             const std::vector<std::string> &except = {});

// The table behind to_metadata and from_metadata: a new attribute is a member above and a row
// here (this file), plus its line in docs/run-file.md and the code that sets it.
namespace run_description_detail {
enum class Kind { number, string, array };
struct Field {
  const char *name;
  Kind kind;
  double RunDescription::*number;
  std::string RunDescription::*string;
  std::vector<double> RunDescription::*array;
  bool measurement;  // must agree between the blocks of one file
};
using R = RunDescription;
inline constexpr bool kMeasures = true, kDescribes = false;
inline Field num(const char *n, double R::*m, bool meas) {
  return {n, Kind::number, m, nullptr, nullptr, meas};
}
inline Field str(const char *n, std::string R::*m, bool meas) {
  return {n, Kind::string, nullptr, m, nullptr, meas};
}
inline Field arr(const char *n, std::vector<double> R::*m, bool meas) {
  return {n, Kind::array, nullptr, nullptr, m, meas};
}

// Every root attribute of the run file, once.
inline const std::vector<Field> &fields() {
  static const std::vector<Field> f = {
      str("creator", &R::creator, kDescribes),
      str("lammps_version", &R::lammps_version, kDescribes),
      str("plugin_version", &R::plugin_version, kDescribes),
      str("pair_style", &R::pair_style, kDescribes),
      str("contact_law", &R::contact_law, kMeasures),
      num("theta", &R::theta, kMeasures),
      num("g", &R::g, kMeasures),
      num("diameter", &R::diameter, kMeasures),
      num("zbase", &R::zbase, kMeasures),
      num("area", &R::area, kMeasures),
      arr("box", &R::box, kDescribes),
      num("dt", &R::dt, kMeasures),
      num("every", &R::every, kMeasures),
      num("samples_per_block", &R::samples_per_block, kMeasures),
      arr("lags_steps", &R::lags_steps, kMeasures),
      arr("lags_tau", &R::lags_tau, kDescribes),
      str("layer", &R::layer, kMeasures),
      num("layer_zcenter", &R::layer_zcenter, kMeasures),
      num("layer_half", &R::layer_half, kMeasures),
      num("layer_surface_count", &R::layer_surface_count, kMeasures),
      num("layer_is_surface", &R::layer_is_surface, kMeasures),
      num("snapshots", &R::snapshots, kDescribes),
      str("components", &R::components, kMeasures),
      str("method", &R::method, kDescribes),
      str("mean", &R::mean, kMeasures),
      num("dr", &R::dr, kMeasures),
      num("nr", &R::nr, kMeasures),
      num("width", &R::width, kMeasures),
      num("tolerance", &R::tolerance, kDescribes),
      num("fft_tolerance", &R::fft_tolerance, kDescribes),
      num("map_dx", &R::map_dx, kMeasures),
      num("map_dy", &R::map_dy, kMeasures),
      num("hist_range", &R::hist_range, kMeasures),
      num("profile_bin", &R::profile_bin, kMeasures),
      num("profile_zlo", &R::profile_zlo, kMeasures),
      num("frames", &R::frames, kDescribes),
      num("grains_below_base_max", &R::grains_below_base_max, kDescribes),
      num("grains_above_profiles_max", &R::grains_above_profiles_max, kDescribes),
      num("stationarity_verdict", &R::stationarity_verdict, kDescribes),
      num("drift_per_1e6_h", &R::drift_h, kDescribes),
      num("drift_per_1e6_h_err", &R::drift_h_err, kDescribes),
      num("drift_per_1e6_vx", &R::drift_vx, kDescribes),
      num("drift_per_1e6_vx_err", &R::drift_vx_err, kDescribes),
      num("drift_per_1e6_ke", &R::drift_ke, kDescribes),
      num("drift_per_1e6_ke_err", &R::drift_ke_err, kDescribes),
  };
  return f;
}

}  // namespace run_description_detail

}  // namespace chutecorr
