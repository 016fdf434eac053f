#include "fix_chute_h5.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <thread>

#include "atom.h"
#include "chutecorr_version.h"
#include "comm.h"
#include "compute_chute_corr.h"
#include "compute_chute_layer.h"
#include "contact_law.h"
#include "core/run_description.h"
#include "domain.h"
#include "error.h"
#include "fix_chute_base.h"
#include "force.h"
#include "group.h"
#include "keyword_args.h"
#include "lammps.h"
#include "lammps_compat.h"
#include "modify.h"
#include "update.h"
#include "utils.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr double kMaxProfileBins = 1.0e6;
}  // namespace

FixChuteH5::FixChuteH5(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg) {
  // fix ID group chute/h5 N M file corr CORR-ID keyword value ...
  if (narg < 8) error->all(FLERR, "Illegal fix chute/h5 command: expected N M file corr ID");
  path_ = arg[5];
  if (path_.empty()) error->all(FLERR, "Fix chute/h5: the file name is empty");
  try {
    // N and M said by name (LAMMPS's utils::inumeric named neither, and 2^31 wrapped to a
    // negative N: "N must be positive")
    const auto positional = [](const char *text, const std::string &name) {
      const long long v = chutecorr::KeywordArgs::integer_of(text, name);
      if (v <= 0 || v > std::numeric_limits<int>::max())
        chutecorr::KeywordArgs::fail(name + " must be in 1.." +
                                     std::to_string(std::numeric_limits<int>::max()) + ", got " +
                                     text);
      return static_cast<int>(v);
    };
    nevery = positional(arg[3], "N (sample every N steps)");
    per_block_ = positional(arg[4], "M (samples per block)");
    chutecorr::KeywordArgs a(narg, arg, 6);
    chutecorr::ProfileGrid profile;  // its bin, or 0 for none
    profile.bin = profile_bin_;
    while (a.next()) {
      if (hist_.parse_keyword(a) || profile.parse_keyword(a)) continue;
      if (a.is("corr", 1)) {
        corr_id_ = a.text(1);
      } else if (a.is("mode", 1)) {
        using Mode = chutecorr::RunFileWriter::Mode;
        // rewind: append, dropping the blocks after this run's start (an older restart file)
        const int m = a.choice(1, {"create", "append", "overwrite", "rewind"});
        mode_ = std::array<Mode, 4>{Mode::create, Mode::append, Mode::overwrite, Mode::append}[m];
        rewind_ = m == 3;
      } else if (a.is("frames", 1)) {
        frames_ = a.yes_no(1);
      } else if (a.is("attr", 2)) {
        // a name fitcorr and h5py can take as a word; given twice, the first value was lost
        const std::string name = a.text(1);
        const bool word = !name.empty() &&
                          (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_') &&
                          std::all_of(name.begin(), name.end(), [](char c) {
                            return std::isalnum(static_cast<unsigned char>(c)) || c == '_' ||
                                   c == '-' || c == '.';
                          });
        if (!word)
          a.fail("attr name must be a word (a letter or _, then letters, digits, _ - .), got '" +
                 name + "'");
        if (user_attrs_.numbers.count(name)) a.fail("attr " + name + " is given twice");
        user_attrs_.numbers[name] =
            a.number_or(2, std::string("attr ") + name + " must be finite, got " + a.text(2));
      } else {
        a.unknown();
      }
    }
    // profile 0.9 is in grain diameters (hist is of u / sqrt(<u^2>): in no unit)
    a.require_unless_lj(update->unit_style, {{"profile"}});
    profile_bin_ = profile.bin;
  } catch (const chutecorr::ArgumentError &e) {
    error->all(FLERR, "Fix chute/h5: {}", e.what());
  }
  if (corr_id_.empty())
    error->all(FLERR, "Fix chute/h5: keyword corr (a compute chute/corr ID) is required");
  int ic = modify->find_compute(corr_id_);
  if (ic < 0) error->all(FLERR, "Fix chute/h5: no compute with ID {}", corr_id_);
  corr_ = dynamic_cast<ComputeChuteCorr *>(modify->compute[ic]);
  if (!corr_) error->all(FLERR, "Fix chute/h5: compute {} is not of style chute/corr", corr_id_);
  layer_ = corr_->layer();
  if (nevery % layer_->every())
    error->all(FLERR, "Fix chute/h5: N = {} must be a multiple of the layer compute's every ({})",
               nevery, layer_->every());

  if (profile_bin_ > 0) {
    grid_.zlo = 0.0;
    grid_.bin = profile_bin_;
    // bounded as a double before the cast (a tiny bin would overflow the int)
    const double bins = std::ceil((domain->boxhi[2] - layer_->zbase()) / profile_bin_);
    if (!(bins <= kMaxProfileBins))
      error->all(FLERR,
                 "Fix chute/h5: profile bin {} gives {:.3g} bins up to the box top, more "
                 "than {:.0f}",
                 profile_bin_, bins, kMaxProfileBins);
    grid_.nbins = std::max(1, static_cast<int>(bins));
  }
  {
    // user attributes may add to the run file's description, never contradict the scene's
    const chutecorr::RunMetadata scene = scene_metadata();
    for (const auto &[k, v] : user_attrs_.numbers)
      if (scene.has(k) || k == "schema_version" || k == "shape")
        error->all(FLERR,
                   "Fix chute/h5: attr {}: the run file's {} is written from the scene itself "
                   "(keyword attr may only add other names)",
                   k, k);
  }
  shape_ = request_shape();
  block_.resize(shape_);
  // the volume-fraction profile weighs each grain by its volume: atom_style sphere's radius
  if (shape_.nz > 0 && !atom->radius_flag)
    error->all(FLERR,
               "Fix chute/h5: the profiles need each grain's radius (atom_style sphere); "
               "without it use profile none");
  dt_at_open_ = update->dt;
  refuse_a_file_in_use();
  open_file();
}

// Two fix chute/h5 on one file would each write their blocks at their own row count: the second
// replaced the first's file (mode overwrite) or wrote over its rows (mode append), exit 0.
void FixChuteH5::refuse_a_file_in_use() const {
  std::error_code ec;
  const std::filesystem::path mine = std::filesystem::weakly_canonical(path_, ec);
  for (int i = 0; i < modify->nfix; ++i) {
    auto *other = dynamic_cast<FixChuteH5 *>(modify->fix[i]);
    if (!other || other == this || std::strcmp(other->id, id) == 0) continue;
    if (other->path_ == path_ ||
        (!ec && std::filesystem::weakly_canonical(other->path_, ec) == mine))
      error->all(FLERR, "Fix chute/h5: fix {} writes {} already: give each fix its own file",
                 other->id, path_);
  }
}

FixChuteH5::~FixChuteH5() {
  if (!writer_) return;
  // a destructor cannot stop LAMMPS; a loss is at least said (the earlier blocks are safe)
  auto say = [&](const std::string &text) {
    const std::string line = "WARNING: Fix chute/h5: " + text + "\n";
    if (screen) fputs(line.c_str(), screen);
    if (logfile) fputs(line.c_str(), logfile);
  };
  try {
    // a partial block is kept too: its sample count says how many it holds, and the attributes
    // say the pile's state at the last run's end (a leak, or a grain thrown up, in it included)
    if (last_run_attributes_) note_block_attributes(*last_run_attributes_);
    if (first_empty_layer()) say(empty_layer_message(block_.step_last));
    bool written = block_.samples > 0 ? writer_->append(block_) : writer_->flush();
    // blocks kept while another program held the file: wait for it a little (10 s)
    for (int tries = 0; !written && tries < 20; ++tries) {
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      written = writer_->flush();
    }
    if (!written)
      say(
          fmt::format("{} is still held by another program (a reader that keeps it open?): the "
                      "{} blocks kept for it are lost",
                      path_, writer_->pending()));
  } catch (const chutecorr::RunFileError &e) {
    say(fmt::format("the last, partial block ({:.0f} of {} samples) could not be written to {}: {}",
                    block_.samples, per_block_, path_, e.what()));
  }
}

// A layer whose z range lies outside the pile holds no grain in any sample of a block (its
// instantaneous statistics count the samples with a grain in it, and need no lag: a block shorter
// than every lag is not empty). Said once, for the first such block, the last, partial one too.
bool FixChuteH5::first_empty_layer() {
  const bool empty = block_.samples > 0 && block_.layer_u2_inst[3] == 0;
  const bool first = empty && !empty_layer_reported_;
  empty_layer_reported_ = empty_layer_reported_ || empty;
  return first;
}

std::string FixChuteH5::empty_layer_message(bigint step) const {
  // a layer compute of an empty group (group none empty) was said to lie outside the pile
  if (layer_group_empty_)
    return fmt::format(
        "the layer held no grain in the block ending at step {}: the group of compute {} "
        "({}) holds no atom",
        step, layer_->id, group->names[layer_->igroup]);
  return fmt::format(
      "the layer held no grain in the block ending at step {}: its z range (compute "
      "chute/layer bulk or surface) lies outside the pile",
      step);
}

chutecorr::BlockShape FixChuteH5::request_shape() const {
  chutecorr::BlockShape shape;
  shape.nlags = layer_->nlags();
  shape.ncomp = static_cast<int>(corr_->spec().components.size());
  shape.nr = corr_->spec().nr;
  shape.nhist = hist_.bins;
  shape.nz = grid_.nbins;
  shape.time_mean = corr_->spec().mixed_sums;
  if (corr_->spec().map_half > 0) {
    const chutecorr::MapGrid g = chutecorr::map_grid(corr_->spec());
    shape.map_nx = g.nx();
    shape.map_ny = g.ny();
  }
  return shape;
}

// The computes are looked up again at every run's init: one redefined under the same ID between
// runs (uncompute, compute anew) would put blocks of another measurement into the file under the
// attributes it was opened with (another lag, say: a silent wrong lag), or blocks of another
// shape (read past the end of the block's arrays).
void FixChuteH5::check_request_unchanged() const {
  const std::string since = fmt::format(" since {} was opened", path_);
  const std::string mix =
      ": its blocks would mix two measurements. Start a new run file (unfix, fix anew)";
  const std::string anew = fmt::format(" (compute {} or its layer defined anew?)", corr_id_);
  const chutecorr::RunMetadata now = metadata();
  // theta and g come from fix chute/base: removed (unfix, plugin unload) the flow runs on
  // without gravity or a frozen base; defined after the file was opened, its blocks had neither
  for (const std::string &k : chutecorr::RunDescription::measurement_names()) {
    if (opened_.has(k) && !now.has(k))
      error->all(FLERR, "Fix chute/h5: the scene's {} is gone (fix chute/base removed?){}{}", k,
                 since, mix);
    if (!opened_.has(k) && now.has(k))
      error->all(FLERR,
                 "Fix chute/h5: the scene's {} is new{}, which lacks it: define fix chute/base "
                 "before fix chute/h5",
                 k, since);
  }
  if (const auto d = chutecorr::measurement_difference(opened_, now)) {
    // the file is opened when the fix is defined: its blocks' contact law must be known then
    if (d.name == "contact_law" && d.first == "none")
      error->all(FLERR,
                 "Fix chute/h5: the pair style {} is new{}, which was opened without one: "
                 "define the pair style before fix chute/h5",
                 force->pair_style ? force->pair_style : "", since);
    if (d.is_array)
      error->all(FLERR, "Fix chute/h5: the {}{} changed{}{}{}", d.name,
                 d.name == "lags_steps" ? " (the lags)" : "", since, anew, mix);
    error->all(FLERR, "Fix chute/h5: {} changed from {} to {}{}{}{}", d.name, d.first, d.second,
               since, d.name == "contact_law" ? " (pair_style or pair_coeff given anew?)" : anew,
               mix);
  }
  if (!(request_shape() == shape_))
    error->all(FLERR, "Fix chute/h5: the request's block shape changed{}{}{}", since, anew, mix);
}

int FixChuteH5::setmask() {
  return END_OF_STEP;
}

chutecorr::RunMetadata FixChuteH5::metadata() const {
  chutecorr::RunMetadata m = scene_metadata();
  for (const auto &[k, v] : user_attrs_.numbers) m.numbers[k] = v;  // none collides (constructor)
  return m;
}

chutecorr::RunMetadata FixChuteH5::scene_metadata() const {
  chutecorr::RunDescription d;
  const auto &spec = corr_->spec();
  d.creator = std::string("chutecorr ") + CHUTECORR_VERSION + " fix chute/h5";
  d.lammps_version = lmp->version;
  d.plugin_version = CHUTECORR_VERSION;
  for (size_t c = 0; c < spec.components.size(); ++c)
    d.components += (c ? "," : "") + spec.components[c].name();
  d.layer = layer_->layer().describe();
  d.method = corr_->method_name();
  d.mean = corr_->mean_name();  // what the correlations subtracted (the compute may override)
  d.pair_style = force->pair_style ? force->pair_style : "none";
  d.contact_law = chutecorr::contact_law_name(lmp);  // collective
  d.dt = update->dt;
  d.every = nevery;
  d.samples_per_block = per_block_;
  d.dr = spec.dr;
  d.nr = spec.nr;
  d.width = spec.width;
  d.tolerance = spec.tolerance;
  d.fft_tolerance = spec.fft_tolerance;
  if (spec.map_half > 0) {
    const chutecorr::MapGrid g = chutecorr::map_grid(spec);
    d.map_dx = g.hx;
    d.map_dy = g.hy;
  }
  d.zbase = layer_->zbase();
  d.layer_half = layer_->layer().half;
  d.layer_zcenter = layer_->layer().zcenter;
  d.layer_surface_count = static_cast<double>(layer_->layer().surface_count);
  d.layer_is_surface = layer_->layer().kind == chutecorr::LayerSpec::Kind::surface;
  d.snapshots = layer_->snapshots();
  d.hist_range = hist_.range;
  d.frames = frames_ ? 1 : 0;
  d.profile_bin = grid_.bin;
  d.profile_zlo = grid_.zlo;
  d.area = domain->xprd * domain->yprd;
  for (int l = 0; l < layer_->nlags(); ++l) {
    d.lags_steps.push_back(static_cast<double>(layer_->lag_steps(l)));
    d.lags_tau.push_back(layer_->lag_steps(l) * update->dt);
  }
  d.box = {domain->boxlo[0], domain->boxhi[0], domain->boxlo[1],
           domain->boxhi[1], domain->boxlo[2], domain->boxhi[2]};
  int ib = chutecorr::compat::first_fix_by_style(modify, "^chute/base");
  if (auto *base = ib >= 0 ? dynamic_cast<FixChuteBase *>(modify->fix[ib]) : nullptr) {
    d.theta = base->theta_degrees();
    d.g = base->gravity();
    d.diameter = base->diameter();
  }
  return d.to_metadata();
}

// Only rank 0 touches the file: it tells the others, and all stop with its message.
void FixChuteH5::fail_together(int ok, std::string message, const std::string &prefix) {
  MPI_Bcast(&ok, 1, MPI_INT, 0, world);
  if (ok) return;
  int n = static_cast<int>(message.size());
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  message.resize(n);
  MPI_Bcast(&message[0], n, MPI_CHAR, 0, world);
  error->all(FLERR, "Fix chute/h5: {}{}", prefix, message);
}

void FixChuteH5::open_file() {
  int ok = 1;
  std::string message;
  opened_ = metadata();
  if (comm->me == 0) {
    try {
      writer_ = std::make_unique<chutecorr::RunFileWriter>(path_, mode_, shape_, opened_);
      // the file's blocks must end where this run starts: from an older restart file they
      // counted the steps after it twice (silently, before)
      const long dropped = writer_->continue_from(update->ntimestep, rewind_);
      if (dropped > 0)
        error->warning(FLERR,
                       "Fix chute/h5 (mode rewind): the {} blocks of {} after step {} are "
                       "dropped when this run's first block is written",
                       dropped, path_, update->ntimestep);
      measured_up_to_ = writer_->last_step();
    } catch (const chutecorr::RunFileError &e) {
      ok = 0;
      message = e.what();
    }
  }
  fail_together(ok, message, "");
  MPI_Bcast(&measured_up_to_, 1, MPI_INT64_T, 0, world);
}

void FixChuteH5::init() {
  chutecorr::compat::keep_last_words(lmp);  // a measured run's error->one, said to a pipe too
  int ic = modify->find_compute(corr_id_);
  if (ic < 0) error->all(FLERR, "Fix chute/h5: compute {} no longer exists", corr_id_);
  corr_ = dynamic_cast<ComputeChuteCorr *>(modify->compute[ic]);
  if (!corr_) error->all(FLERR, "Fix chute/h5: compute {} is no longer a chute/corr", corr_id_);
  corr_->find_layer();  // the computes' own init comes after the fixes'
  layer_ = corr_->layer();
  layer_group_empty_ = group->count(layer_->igroup) == 0;  // collective: here, not at a block
  // the file says what dt its lags are in (lags_tau): a changed timestep would make them wrong
  if (std::fabs(update->dt - dt_at_open_) > 1e-12 * dt_at_open_)
    error->all(FLERR,
               "Fix chute/h5: the timestep changed from {} to {} since {} was opened; its lags "
               "in tau0 and strains would be wrong. Start a new run file (unfix, fix anew)",
               dt_at_open_, update->dt, path_);
  check_request_unchanged();  // after the timestep's own, clearer message
  // the blocks' steps go forward: after reset_timestep to an earlier step the file's steps went
  // back (4010 ... 5000, then 10 ... 1000), a block unfinished at a run's end would span the
  // reset, and a later continuation's step check could not read the file (a run only: init also
  // comes with write_restart, which writes no block)
  const std::int64_t measured = std::max<std::int64_t>(measured_up_to_, last_sample_);
  if (update->whichflag == 1 && update->ntimestep < measured)
    error->all(FLERR,
               "Fix chute/h5: the run starts at step {}, before step {} already measured into "
               "{} (reset_timestep to an earlier step?): its blocks' steps would go back. Use "
               "a new run file (unfix, fix anew), or reset_timestep to {} or later",
               update->ntimestep, measured, path_, measured);
}

void FixChuteH5::end_of_step() {
  if (update->ntimestep % nevery == 0) sample();
}

void FixChuteH5::sample() {
  const bigint now = update->ntimestep;
  if (now == last_sample_) return;
  last_sample_ = now;
  corr_->ensure_current();
  block_.begin_sample(now);
  block_.add_instant(layer_->instantaneous());  // needs no lag: every sample counts
  for (int l = 0; l < shape_.nlags; ++l) {
    if (!layer_->valid(l)) continue;
    const auto &s = corr_->sums(l);
    if (!s.finite()) {
      block_.samples = 0;  // nothing of this block reaches the file
      error->all(FLERR,
                 "Fix chute/h5: non-finite correlation sums at step {}: the integration is "
                 "unstable; the unfinished block is discarded",
                 now);
    }
    const auto &v = layer_->velocities(l);
    block_.add_frame(l, s, v);
    block_.add_time_mean_terms(l, s, v, corr_->spec().components);
    if (frames_ && comm->me == 0) {
      // every rank holds the whole layer; rank 0 writes it
      const auto &f = layer_->frame(l);
      const auto &ids = layer_->tags(l);
      chutecorr::LayerFrameRecord rec;
      rec.step = now;
      rec.lag = l;
      for (size_t i = 0; i < ids.size(); ++i) {
        rec.ids.push_back(static_cast<double>(ids[i]));
        rec.x.push_back(f.x[i]);
        rec.y.push_back(f.y[i]);
        rec.ux.push_back(f.u[i][0]);
        rec.uy.push_back(f.u[i][1]);
        rec.uz.push_back(f.u[i][2]);
      }
      try {
        writer_->append_frame(rec);
        // written now if they are many (while a reader holds the file they wait, up to the
        // bound on what is kept)
        if (writer_->pending_bytes() > kFrameFlushBytes && !writer_->flush() &&
            writer_->pending_bytes() > kMaxKeptBytes)
          throw chutecorr::RunFileError(fmt::format(
              "the file is held by another program, and {:.0f} MiB of frames wait in memory",
              writer_->pending_bytes() / (1024.0 * 1024)));
      } catch (const chutecorr::RunFileError &e) {
        frames_ = false;
        error->warning(FLERR, "Fix chute/h5: could not write a layer frame ({}); frames are off",
                       e.what());
      }
    }
    // every rank holds the whole layer; rank 0 bins it
    if (shape_.nhist > 0 && comm->me == 0)
      block_.add_velocity_histogram(l, layer_->frame(l).u, v.mean_square, hist_.range);
  }
  if (shape_.nz > 0) {
    // exact integer sums (ProfileSample): the profiles are the same bits on any number of ranks
    // (a rank whose grains leave the range stops the run alone: error->one, no collective per
    // sample for a case that only a blown-up flow reaches)
    chutecorr::ProfileSample p(grid_);
    const long long limit = chutecorr::ProfileSample::partial_limit(comm->nprocs);
    try {
      for (int i = 0; i < atom->nlocal; ++i)
        if (atom->mask[i] & groupbit)
          p.add(atom->x[i][2] - layer_->zbase(), atom->radius[i], atom->v[i]);
      for (long long r : p.raw())
        if (r > limit || r < -limit) throw std::overflow_error("partial sum");
    } catch (const std::overflow_error &) {
      const std::string message =
          "Fix chute/h5: a grain's velocity (above ~1400 sqrt(g d)) or a profile bin's sum is "
          "beyond the profiles' exact fixed-point range; the flow has blown up (or use "
          "profile none)";
      // error->one ends in MPI_Abort; with LAMMPS_EXCEPTIONS (as setup.sh builds LAMMPS) main()
      // aborts without flushing, and a piped screen and the log file lose the message (seen):
      // it goes to the unbuffered standard error first
      std::fprintf(stderr, "ERROR on proc %d: %s\n", comm->me, message.c_str());
      error->one(FLERR, message);
    }
    std::vector<long long> total(p.raw().size());
    MPI_Reduce(p.raw().data(), total.data(), static_cast<int>(total.size()), MPI_LONG_LONG, MPI_SUM,
               0, world);
    if (comm->me == 0) {
      p.raw() = total;
      block_.add_profile(p);
      note_grains_above_profiles(p.above_top());
    }
  }
  if (block_.samples >= per_block_) write_block();
}

// A grain thrown above the profiles' top (the box top when the fix was defined, about 2 h; the
// shrink-wrapped box rises with such a grain, the grid does not) is in no bin: its volume and
// velocity are missing from phi(z), v_x(z) and the weight the analysis takes for the pressure.
void FixChuteH5::note_grains_above_profiles(long long count) {
  above_profiles_max_ = std::max(above_profiles_max_, static_cast<double>(count));
  if (count == 0 || above_profiles_reported_) return;
  above_profiles_reported_ = true;
  error->warning(FLERR,
                 "Fix chute/h5: {} grains above the profiles' top at step {} (z = {:.4g} above "
                 "the base, the box top when the fix was defined) are in no profile bin; the run "
                 "file records the most in one sample (grains_above_profiles_max)",
                 count, update->ntimestep, grid_.zlo + grid_.nbins * grid_.bin);
}

// The pile's state as of now: the description's per-block attributes. A leaking base and grains
// above the profiles are noted in the file, so that fitcorr can warn of them; without fix
// chute/base its attributes are not known (NaN: not written).
chutecorr::RunDescription FixChuteH5::block_attributes() const {
  chutecorr::RunDescription now;
  if (shape_.nz > 0) now.grains_above_profiles_max = above_profiles_max_;
  now.grains_below_base_max = now.stationarity_verdict = NAN;
  int ib = chutecorr::compat::first_fix_by_style(modify, "^chute/base");
  if (auto *base = ib >= 0 ? dynamic_cast<FixChuteBase *>(modify->fix[ib]) : nullptr) {
    now.grains_below_base_max = base->below_base_max();
    now.stationarity_verdict = base->stationarity();
    using Q = FixChuteBase::MonitorQuantity;
    now.drift_h = base->drift_per_million(Q::kMonitorHeight, false);
    now.drift_h_err = base->drift_per_million(Q::kMonitorHeight, true);
    now.drift_vx = base->drift_per_million(Q::kMonitorVx, false);
    now.drift_vx_err = base->drift_per_million(Q::kMonitorVx, true);
    now.drift_ke = base->drift_per_million(Q::kMonitorKe, false);
    now.drift_ke_err = base->drift_per_million(Q::kMonitorKe, true);
  }
  return now;
}

void FixChuteH5::note_block_attributes(const chutecorr::RunDescription &now) {
  const chutecorr::RunMetadata m = now.to_metadata();
  for (const std::string &name : chutecorr::RunDescription::per_block_names()) {
    if (!m.numbers.count(name)) continue;
    if (chutecorr::RunDescription::is_running_max(name))
      writer_->raise_number(name, m.numbers.at(name));
    else
      writer_->set_number(name, m.numbers.at(name));
  }
}

// The partial block that the destructor writes gets the attributes as of the last run's end:
// then fix chute/base still exists (at LAMMPS's exit it may be deleted before this fix).
void FixChuteH5::post_run() {
  if (comm->me == 0 && writer_) last_run_attributes_ = block_attributes();
}

void FixChuteH5::write_block() {
  int ok = 1;
  std::string message;
  if (comm->me == 0) {
    try {
      note_block_attributes(block_attributes());
      const size_t kept_before = writer_->pending();
      if (!writer_->append(block_)) {
        // a reader holds the file (h5py, say): no reason to stop the run; the blocks wait
        if (kept_before == 0)
          error->warning(FLERR,
                         "Fix chute/h5: {} is held by another program (a reader that keeps it "
                         "open, h5py?): its blocks are kept in memory from step {} and written "
                         "once it is free",
                         path_, update->ntimestep);
        if (writer_->pending() > kMaxKeptBlocks || writer_->pending_bytes() > kMaxKeptBytes)
          throw chutecorr::RunFileError(fmt::format(
              "the file has been held by another program for {} blocks ({:.0f} MiB kept in "
              "memory); close the reader (or open it with HDF5_USE_FILE_LOCKING=FALSE)",
              writer_->pending(), writer_->pending_bytes() / (1024.0 * 1024)));
      } else if (kept_before > 0) {
        utils::logmesg(lmp, "Fix chute/h5: {} is free again: the {} blocks kept were written\n",
                       path_, kept_before + 1);
      }
      if (first_empty_layer())
        error->warning(FLERR, "Fix chute/h5: {}", empty_layer_message(update->ntimestep));
    } catch (const chutecorr::RunFileError &e) {
      ok = 0;
      message = e.what();
    }
  }
  fail_together(ok, message, "writing " + path_ + ": ");
  block_ = chutecorr::Block{};
  block_.resize(shape_);
}
