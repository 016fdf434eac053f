#include "import_text.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "correlation.h"
#include "keyword_args.h"
#include "number_word.h"
#include "run_description.h"
#include "text_file.h"

namespace fitcorr {

namespace {

// fix ave/time's and fix ave/chunk's text, opened as fitcorr opens any text input
std::ifstream text_input(const std::string &path) {
  try {
    return open_text_input(path);
  } catch (const std::runtime_error &e) {
    throw chutecorr::RunFileError(e.what());
  }
}

std::vector<std::vector<double>> read_rows(std::ifstream &f, int n, const std::string &file,
                                           long &line_no) {
  std::vector<std::vector<double>> rows;
  std::string line;
  while (static_cast<int>(rows.size()) < n && std::getline(f, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::vector<double> v;
    // word by word (number_word.h): >> stopped at a 'nan' or '1e400' (LAMMPS prints nan and inf
    // as such), and the row was then said to have too few columns
    std::string word;
    while (s >> word) {
      const std::optional<double> x = chutecorr::number_word(word.c_str());
      if (!x || !std::isfinite(*x))
        throw chutecorr::RunFileError(file + ":" + std::to_string(line_no) + ": column " +
                                      std::to_string(v.size() + 1) + " is '" + word +
                                      "', not a finite number");
      v.push_back(*x);
    }
    if (v.empty())
      throw chutecorr::RunFileError(file + ":" + std::to_string(line_no) +
                                    ": not a row of numbers");
    rows.push_back(v);
  }
  if (static_cast<int>(rows.size()) < n)
    throw chutecorr::RunFileError(file + ": ends in the middle of an output");
  return rows;
}

// The bin of a profile whose chunk centres are `centre`: their even spacing, which a given bin
// (not NAN) must match; a profile of one chunk needs the given one.
double profile_bin_from_centres(const std::vector<double> &centre, double given,
                                const std::string &file) {
  if (centre.size() < 2) {
    if (std::isfinite(given)) return given;
    throw chutecorr::RunFileError(file + ": a profile of one chunk: give its bin size (--bin)");
  }
  const double spacing = (centre.back() - centre.front()) / static_cast<double>(centre.size() - 1);
  const double rounding = 1e-5 * std::max(std::fabs(centre.front()), std::fabs(centre.back()));
  for (size_t i = 0; i < centre.size(); ++i)
    if (!(spacing > 0) ||
        std::fabs(centre[i] - (centre.front() + static_cast<double>(i) * spacing)) >
            rounding + 1e-3 * spacing)
      throw chutecorr::RunFileError(
          file + ": the chunk centres (Coord1) are not evenly spaced upwards (chunk " +
          std::to_string(i + 1) + " at " + chutecorr::KeywordArgs::show(centre[i]) +
          "): not a profile over bin/1d z");
  if (std::isfinite(given) && std::fabs(given - spacing) > 1e-3 * spacing)
    throw chutecorr::RunFileError("--bin " + chutecorr::KeywordArgs::show(given) +
                                  " is not the profile's bin: its chunk centres (Coord1) are " +
                                  chutecorr::KeywordArgs::show(spacing) + " apart");
  return spacing;
}

}  // namespace

chutecorr::RunFile import_text(const TextImport &in) {
  std::vector<chutecorr::Component> comps;
  try {
    comps = chutecorr::parse_components(in.components);
  } catch (const std::invalid_argument &e) {
    throw chutecorr::RunFileError(e.what());
  }
  const chutecorr::CorrelationColumns columns(comps);
  const int nc = static_cast<int>(comps.size()), nl = static_cast<int>(in.lags_steps.size());
  if (nl == 0) throw chutecorr::RunFileError("give the lags of the compute chute/layer (--lags)");
  std::ifstream f = text_input(in.corr_file);

  chutecorr::RunFile rf;
  rf.schema = chutecorr::kRunFileSchema;
  std::string line;
  long line_no = 0;
  std::vector<double> r;  // the first output's r column, and its spacing
  double dr = 1.0;
  while (std::getline(f, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream head(line);
    long step;
    int nrows;
    if (!(head >> step >> nrows) || nrows < 1 || step < 0)
      throw chutecorr::RunFileError(
          in.corr_file + ":" + std::to_string(line_no) +
          ": expected 'TimeStep Number-of-rows' (fix ave/time mode vector), a step of 0 or more");
    auto rows = read_rows(f, nrows, in.corr_file, line_no);
    if (rf.blocks.empty()) {
      rf.shape = {nl, nc, nrows, 0, 0};
      for (const auto &row : rows) r.push_back(row.size() > 1 ? row[1] : NAN);
      if (nrows > 1) dr = r[1] - r[0];
    }
    if (nrows != rf.shape.nr)
      throw chutecorr::RunFileError(in.corr_file + ": outputs differ in their number of rows");
    chutecorr::Block b;
    b.resize(rf.shape);
    b.step_first = b.step_last = step;
    b.samples = 1;
    for (int k = 0; k < nrows; ++k) {
      // fix ave/time's row index, then the compute's array columns
      const auto &row = rows[k];
      if (static_cast<int>(row.size()) != 1 + columns.count(nl))
        throw chutecorr::RunFileError(in.corr_file + ": a row has " + std::to_string(row.size()) +
                                      " columns; " + std::to_string(nl) + " lags of " +
                                      std::to_string(nc) + " components need " +
                                      std::to_string(1 + columns.count(nl)));
      const double *columns_of_row = &row[1];
      for (int l = 0; l < nl; ++l) {
        for (int c = 0; c < nc; ++c) b.numerator(l, c, k) = columns_of_row[columns.numerator(l, c)];
        for (int a = 0; a < 2; ++a)
          if (columns.denominator(l, a) >= 0)
            b.denominator(l, a, k) = columns_of_row[columns.denominator(l, a)];
      }
    }
    // the second column is compute chute/corr's r = k dr: dr is taken from it, and another grid
    // (a damaged row, another compute's output) gave correlations at other distances, exit 0
    for (int k = 0; k < nrows; ++k)
      if (!(dr > 0) || !(std::fabs(rows[k][1] - k * dr) <= 2e-5 * dr * std::max(1, k)))
        throw chutecorr::RunFileError(
            in.corr_file + ": the output of step " + std::to_string(step) + ", row " +
            std::to_string(k + 1) + ": its r is not " + std::to_string(k) +
            " x dr, the grid 0, dr, 2 dr, ... of compute chute/corr's first column");
    // At r = 0 Eq. (8) of Sec. II is the same sum along x and along y: components of one
    // velocity component (xx and yx, say) have the same C there, and so have the two
    // denominators. Text output does not name its columns, so this is what tells a --components
    // list in another order than the compute's (or another compute's columns) from the right one.
    // (1e-3 of the value: fix ave/time prints 6 digits, and a format of 4 passes; the velocity
    // components' variances differ by 10-50 % in a chute flow.)
    const auto differ = [](double a, double b) {
      return !(std::fabs(a - b) <= 1e-3 * std::max(std::fabs(a), std::fabs(b)) + 1e-300);
    };
    for (int l = 0; l < nl; ++l) {
      if (columns.denominator(l, 0) >= 0 && columns.denominator(l, 1) >= 0 &&
          differ(b.denominator(l, 0, 0), b.denominator(l, 1, 0)))
        throw chutecorr::RunFileError(
            in.corr_file + ": the output of step " + std::to_string(step) +
            ": its two denominators differ at r = 0, where Eq. (8) makes them the same: not "
            "compute chute/corr's columns for --components " +
            in.components + "?");
      for (int c = 0; c < nc; ++c)
        for (int e = c + 1; e < nc; ++e)
          if (comps[c].beta == comps[e].beta && comps[c].alpha != comps[e].alpha &&
              differ(b.numerator(l, c, 0), b.numerator(l, e, 0)))
            throw chutecorr::RunFileError(
                in.corr_file + ": the output of step " + std::to_string(step) + ": components " +
                comps[c].name() + " and " + comps[e].name() +
                " share a velocity component, so Eq. (8) gives them the same value at r = 0, but "
                "they hold " +
                chutecorr::KeywordArgs::show(b.numerator(l, c, 0)) + " and " +
                chutecorr::KeywordArgs::show(b.numerator(l, e, 0)) +
                ": is --components the compute chute/corr's list, in its order?");
    }
    for (int l = 0; l < nl; ++l) b.corr_frames[l] = 1;
    rf.blocks.push_back(b);
  }
  if (rf.blocks.empty())
    throw chutecorr::RunFileError(in.corr_file + " holds no output of fix ave/time");

  chutecorr::RunDescription d;
  for (int c = 0; c < nc; ++c) d.components += (c ? "," : "") + comps[c].name();
  d.creator = "fitcorr import of fix ave/time text";
  d.dr = dr;
  d.theta = in.theta;
  d.g = in.g;
  d.layer_zcenter = in.z_layer;
  d.area = in.area;
  d.dt = in.dt;
  d.lags_steps = in.lags_steps;
  for (double s : in.lags_steps) d.lags_tau.push_back(s * in.dt);

  if (!in.profile_file.empty()) {
    if (!(in.area > 0)) throw chutecorr::RunFileError("profiles need the base area (--area)");
    std::ifstream p = text_input(in.profile_file);
    std::vector<double> count, vx;
    std::vector<double> centre;  // each chunk's Coord1: the same in every output
    int outputs = 0;
    line_no = 0;
    while (std::getline(p, line)) {
      ++line_no;
      if (line.empty() || line[0] == '#') continue;
      std::istringstream head(line);
      long step;
      int nchunks;
      if (!(head >> step >> nchunks) || nchunks < 1)
        throw chutecorr::RunFileError(in.profile_file + ":" + std::to_string(line_no) +
                                      ": expected 'Timestep Number-of-chunks ...' (fix ave/chunk)");
      auto rows = read_rows(p, nchunks, in.profile_file, line_no);
      // bin/1d chunks of a box whose top moves (boundary fm, the chute's) come and go with the
      // pile: a chunk an output lacks held no grain then. (The chunks beyond the first output's
      // were dropped, and with them the grains of a pile that grew.)
      if (nchunks > static_cast<int>(count.size())) count.resize(nchunks, 0), vx.resize(nchunks, 0);
      for (int i = 0; i < nchunks; ++i) {
        if (static_cast<int>(rows[i].size()) < std::max(4, in.profile_vx_column))
          throw chutecorr::RunFileError(in.profile_file + ": a chunk row lacks the v_x column");
        if (i == static_cast<int>(centre.size())) centre.push_back(rows[i][1]);
        // bins that move (a chunk/atom origin at the box's moving top or centre) are not one
        // profile: their average would mix depths
        if (std::fabs(rows[i][1] - centre[i]) > 1e-5 * std::max(1.0, std::fabs(centre[i])))
          throw chutecorr::RunFileError(
              in.profile_file + ":" + std::to_string(line_no) + ": chunk " + std::to_string(i + 1) +
              " is centred at " + chutecorr::KeywordArgs::show(rows[i][1]) +
              ", an earlier output's at " + chutecorr::KeywordArgs::show(centre[i]) +
              ": bins that move cannot be averaged (bin/1d z lower keeps them in place)");
        if (rows[i][2] < 0)
          throw chutecorr::RunFileError(in.profile_file + ": a chunk row counts " +
                                        chutecorr::KeywordArgs::show(rows[i][2]) + " grains");
        count[i] += rows[i][2];
        vx[i] += rows[i][2] * rows[i][in.profile_vx_column - 1];
      }
      ++outputs;
    }
    if (outputs == 0)
      throw chutecorr::RunFileError(in.profile_file + " holds no output of fix ave/chunk");
    rf.shape.nz = static_cast<int>(count.size());
    // The bins and their bottom from the chunks' centres (Coord1, as fix ave/chunk prints them,
    // to about 6 digits): a --bin or an origin assumed at z = 0 that the file contradicts put
    // every depth, phi_bulk and the shear rate at the layer somewhere else without a word.
    const double bin = profile_bin_from_centres(centre, in.profile_bin, in.profile_file);
    const double zlo = centre.front() - bin / 2, zhi = zlo + rf.shape.nz * bin;
    if (!(in.z_layer >= zlo && in.z_layer <= zhi))
      throw chutecorr::RunFileError(
          "--z-layer " + chutecorr::KeywordArgs::show(in.z_layer) +
          " is outside the profile (its bins span z = " + chutecorr::KeywordArgs::show(zlo) +
          " to " + chutecorr::KeywordArgs::show(zhi) + "): the shear rate is taken there");
    // Centre counting: phi of a bin = (grains with centres in it) x grain volume / bin volume.
    const double grain = M_PI / 6 * in.diameter * in.diameter * in.diameter;
    for (auto &b : rf.blocks) {
      b.profile_volume.assign(rf.shape.nz, 0.0);
      b.profile_count.assign(rf.shape.nz, 0.0);
      b.profile_vx.assign(rf.shape.nz, 0.0);
      b.profile_v2.assign(3 * rf.shape.nz, 0.0);
      for (int i = 0; i < rf.shape.nz; ++i) {
        b.profile_count[i] = count[i] / outputs;
        b.profile_volume[i] = count[i] / outputs * grain;
        b.profile_vx[i] = vx[i] / outputs;
      }
    }
    d.profile_bin = bin;
    d.profile_zlo = zlo;
  }
  rf.meta = d.to_metadata();
  // what the run-file reader would refuse is refused here, before a file is written
  chutecorr::check_description(rf.meta, rf.shape);
  return rf;
}

}  // namespace fitcorr
