// The run file's reader (read_run_file, read_layer_frames) and the checks of its paths; the
// writer is runfile_writer.cpp.
#include "runfile.h"

#include <hdf5.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "file_kind.h"
#include "hdf5_io.h"
#include "keyword_args.h"
#include "run_description.h"

namespace chutecorr {

using namespace h5io;

namespace {

struct AttrCollector {
  RunMetadata *meta;
};

herr_t collect_attr(hid_t obj, const char *name, const H5A_info_t *, void *op) {
  auto *meta = static_cast<AttrCollector *>(op)->meta;
  hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  hid_t type = H5Aget_type(a);
  hid_t space = H5Aget_space(a);
  const H5T_class_t kind = H5Tget_class(type);
  const hssize_t points = H5Sget_simple_extent_npoints(space);
  if (kind == H5T_STRING && points != 1) {
    // an array of strings (h5py writes a list so): no attribute of ours; read as one of the wrong
    // kind (check_description names it), never into a one-string buffer
    meta->arrays[name] = {};
  } else if (kind == H5T_STRING && H5Tis_variable_str(type) > 0) {
    // h5py's default for a str: variable length, read as a pointer HDF5 allocates
    hid_t mem = H5Tcopy(type);  // its character set too (h5py's is UTF-8)
    char *p = nullptr;
    meta->strings[name] = H5Aread(a, mem, &p) >= 0 && p ? std::string(p) : std::string();
    if (p) H5free_memory(p);
    H5Tclose(mem);
  } else if (kind == H5T_STRING) {
    size_t size = H5Tget_size(type);
    std::string s(size, '\0');
    hid_t mem = H5Tcopy(H5T_C_S1);
    H5Tset_size(mem, size);
    H5Aread(a, mem, s.data());
    H5Tclose(mem);
    s.erase(std::find(s.begin(), s.end(), '\0'), s.end());
    meta->strings[name] = s;
  } else if (kind != H5T_FLOAT && kind != H5T_INTEGER) {
    meta->strings[name] = "";  // a compound, enum, reference...: not a number (checked by name)
  } else if (H5Sget_simple_extent_type(space) == H5S_SCALAR) {
    double v = 0;
    H5Aread(a, H5T_NATIVE_DOUBLE, &v);
    meta->numbers[name] = v;
  } else {
    std::vector<double> v(H5Sget_simple_extent_npoints(space));
    if (!v.empty()) H5Aread(a, H5T_NATIVE_DOUBLE, v.data());
    meta->arrays[name] = v;
  }
  H5Sclose(space);
  H5Tclose(type);
  H5Aclose(a);
  return 0;
}

}  // namespace

double RunMetadata::number(const std::string &key) const {
  auto it = numbers.find(key);
  if (it == numbers.end()) throw RunFileError("run file has no attribute '" + key + "'");
  return it->second;
}
const std::vector<double> &RunMetadata::array(const std::string &key) const {
  auto it = arrays.find(key);
  if (it == arrays.end()) throw RunFileError("run file has no array attribute '" + key + "'");
  return it->second;
}
const std::string &RunMetadata::string(const std::string &key) const {
  auto it = strings.find(key);
  if (it == strings.end()) throw RunFileError("run file has no string attribute '" + key + "'");
  return it->second;
}

Block RunFile::total() const {
  Block t;
  t.resize(shape);
  for (const Block &b : blocks) t.add(b);
  return t;
}

namespace {

// The largest entry of the shape attribute, and of the values of one block: sizes are checked
// as doubles before any is cast or allocated (a NaN, a negative or a 1e30 is undefined in the
// cast; a product beyond 2^40 doubles is no block fix chute/h5 writes).
constexpr double kMaxShapeEntry = 1e9;
constexpr double kMaxBlockValues = 1099511627776.0;  // 2^40

// The shape attribute as a BlockShape, every entry checked first.
BlockShape shape_of(const std::vector<double> &sh, const std::string &path) {
  if (sh.size() != 5 && sh.size() != 6 && sh.size() != 8)
    throw RunFileError(path + ": attribute shape must have 5, 6 or 8 entries");
  static const char *const names[] = {"lags",           "components",   "r points",
                                      "histogram bins", "profile bins", "time-mean flag",
                                      "map nx",         "map ny"};
  for (size_t i = 0; i < sh.size(); ++i) {
    const double lo = i < 3 ? 1 : 0, hi = i == 5 ? 1 : kMaxShapeEntry;
    if (!(sh[i] >= lo && sh[i] <= hi && sh[i] == std::floor(sh[i])))
      throw RunFileError(path + ": attribute shape: " + names[i] + " must be a whole number in " +
                         KeywordArgs::show(lo) + " .. " + KeywordArgs::show(hi) + ", got " +
                         KeywordArgs::show(sh[i]));
  }
  BlockShape shape{int(sh[0]), int(sh[1]), int(sh[2]),
                   int(sh[3]), int(sh[4]), sh.size() >= 6 && sh[5] != 0};
  if (sh.size() == 8) {
    shape.map_nx = int(sh[6]);
    shape.map_ny = int(sh[7]);
    // the map's points are centred on dx = dy = 0, (n - 1) / 2 either side (MapGrid): an even
    // count put every point half a spacing off, silently
    if ((shape.map_nx > 0 || shape.map_ny > 0) && (shape.map_nx % 2 == 0 || shape.map_ny % 2 == 0))
      throw RunFileError(path +
                         ": attribute shape: the map's points must be odd counts (centred "
                         "on zero), got " +
                         std::to_string(shape.map_nx) + " x " + std::to_string(shape.map_ny));
  }
  double values = 0;
  for (const BlockArray &f : Block::arrays(shape)) {
    double n = 1;
    for (size_t d : f.dims) n *= static_cast<double>(d);
    values += n;
  }
  if (values > kMaxBlockValues)
    throw RunFileError(path + ": attribute shape asks for " + KeywordArgs::show(values) +
                       " values per block, more than any run writes: the file is damaged");
  return shape;
}

}  // namespace

void require_regular_file(const std::string &path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw RunFileError(path + " is " + kind_of(st) + ", not a run file (an HDF5 file on disk)");
}

namespace {
std::string follow_links(const std::string &path, int links_followed) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return path;
  if (links_followed >= 40)  // the kernel's own limit for a path (ELOOP): a loop of links
    throw RunFileError("cannot write to " + path + ": too many symbolic links");
  if (char *target = ::realpath(path.c_str(), nullptr)) {
    std::string resolved(target);
    std::free(target);
    return resolved;
  }
  // a link to a file not there yet (or a loop): the file it names, beside the link if relative
  std::string target(4096, '\0');
  const ssize_t n = ::readlink(path.c_str(), target.data(), target.size());
  if (n <= 0 || static_cast<size_t>(n) >= target.size()) return path;
  target.resize(static_cast<size_t>(n));
  const size_t slash = path.rfind('/');
  if (target[0] != '/' && slash != std::string::npos) target = path.substr(0, slash + 1) + target;
  return follow_links(target, links_followed + 1);
}
}  // namespace

std::string follow_links(const std::string &path) {
  return follow_links(path, 0);
}

std::string run_file_destination(const std::string &path) {
  // an empty name made the file ".part", renamed onto "" (which fails, the .part left behind)
  if (path.empty()) throw RunFileError("a run file needs a name: the file name given is empty");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw RunFileError("cannot write a run file to " + path + ": it is " + kind_of(st) +
                       " (a run file is an HDF5 file on disk, written under a temporary name and "
                       "renamed onto its path, which would replace it)");
  return follow_links(path);
}

RunFile read_run_file(const std::string &path) {
  QuietHdf5 quiet;
  require_regular_file(path);  // before any open: a FIFO's open blocks until something writes it
  if (!std::ifstream(path)) throw RunFileError("cannot open run file " + path + ": no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw RunFileError(path + " is not an HDF5 file");
  Hid file(open_for_reading(path), H5Fclose);
  if (!file.valid()) throw RunFileError("cannot open run file " + path);
  RunFile rf;
  AttrCollector col{&rf.meta};
  hsize_t idx = 0;
  H5Aiterate2(file, H5_INDEX_NAME, H5_ITER_NATIVE, &idx, collect_attr, &col);
  auto it = rf.meta.numbers.find("schema_version");
  if (it == rf.meta.numbers.end())
    throw RunFileError(path + " is not a chutecorr run file (no schema_version)");
  if (it->second != kRunFileSchema)
    throw RunFileError(path + " has run-file schema version " + KeywordArgs::show(it->second) +
                       "; this fitcorr reads version " + std::to_string(kRunFileSchema));
  rf.schema = kRunFileSchema;
  rf.shape = shape_of(rf.meta.array("shape"), path);
  try {
    check_description(rf.meta, rf.shape);
  } catch (const RunFileError &e) {
    throw RunFileError(path + ": " + e.what());
  }
  // the block index (its last dataset is written last: a block is complete once it is there)
  const long nb = std::min({count_rows(file, path, "blocks/step_last", 1),
                            count_rows(file, path, "blocks/step_first", 1),
                            count_rows(file, path, "blocks/samples", 1)});
  // every array holds a row per block of the index (rows after them are of a block a killed
  // writer had begun); what the blocks take, read and then copied into Block, is checked first
  const std::vector<BlockArray> fields = Block::arrays(rf.shape);
  std::vector<bool> present(fields.size(), true);
  double values_per_block = 3;  // the index's
  for (size_t k = 0; k < fields.size(); ++k) {
    const BlockArray &f = fields[k];
    if (f.optional && H5Lexists(file, f.name, H5P_DEFAULT) <= 0) {
      present[k] = false;
      continue;
    }
    if (count_rows(file, path, f.name, static_cast<double>(f.size())) < nb)
      throw RunFileError(path + ": dataset " + f.name + " has fewer blocks than the index");
    values_per_block += 2.0 * static_cast<double>(f.size());
  }
  require_memory(path, "its " + std::to_string(nb) + " blocks",
                 static_cast<double>(nb) * values_per_block * sizeof(double));
  const Rows last = read_rows(file, path, "blocks/step_last", 1, nb);
  const Rows first = read_rows(file, path, "blocks/step_first", 1, nb);
  const Rows samples = read_rows(file, path, "blocks/samples", 1, nb);
  const auto every = rf.meta.numbers.find("every");
  for (long b = 0; b < nb; ++b) {
    const std::string row = " (row " + std::to_string(b) + "): the file is damaged";
    if (samples.values[b] < 0)
      throw RunFileError(path + ": dataset blocks/samples is negative" + row);
    if (samples.values[b] != std::floor(samples.values[b]))
      throw RunFileError(path + ": dataset blocks/samples holds a fractional count" + row);
    for (const Rows *steps : {&first, &last}) {  // steps are cast to 64-bit integers
      if (!(std::fabs(steps->values[b]) < 4.6e18))
        throw RunFileError(path + ": a block's step is beyond 64-bit range" + row);
      if (steps->values[b] < 0 || steps->values[b] != std::floor(steps->values[b]))
        throw RunFileError(path + ": a block's step is negative or fractional" + row);
    }
    if (samples.values[b] > 0 && first.values[b] > last.values[b])
      throw RunFileError(path + ": a block ends before it begins (steps " +
                         KeywordArgs::show(first.values[b]) + " to " +
                         KeywordArgs::show(last.values[b]) + ")" + row);
    // samples fall on multiples of `every` between the block's first and last step: more of
    // them (blocks/samples 1e300) divided every sum by a count no run took
    if (every != rf.meta.numbers.end() && every->second > 0 && samples.values[b] > 0 &&
        samples.values[b] > std::floor((last.values[b] - first.values[b]) / every->second) + 1)
      throw RunFileError(path + ": a block holds " + KeywordArgs::show(samples.values[b]) +
                         " samples, more than steps " + KeywordArgs::show(first.values[b]) +
                         " to " + KeywordArgs::show(last.values[b]) + " give at every " +
                         KeywordArgs::show(every->second) + row);
  }
  // every array read (and checked) before the blocks are allocated
  std::vector<Rows> arrays;
  for (size_t k = 0; k < fields.size(); ++k) {
    const BlockArray &f = fields[k];
    if (!present[k]) {
      rf.has_u2_inst = false;  // the only optional field so far
      arrays.emplace_back();
      continue;
    }
    arrays.push_back(read_rows(file, path, f.name, static_cast<double>(f.size()), nb));
    const Rows &r = arrays.back();
    if (f.non_negative)
      for (size_t i = 0; i < static_cast<size_t>(nb) * f.size(); ++i)
        if (r.values[i] < 0)
          throw RunFileError(path + ": dataset " + f.name + " holds a negative count or sum " +
                             "of squares (row " + std::to_string(i / f.size()) +
                             "): the file is damaged");
  }
  // a lag's frames and layer samples are counted once per sample of the block: more of them,
  // or sums in a block of no samples, would be divided by the samples of other blocks (one
  // block of a 20-block file set to 0 samples gave phi_bulk 0.553 for 0.525, exit 0)
  for (size_t k = 0; k < fields.size(); ++k) {
    if (arrays[k].values.empty()) continue;
    const std::string name = fields[k].name;
    const bool per_sample = name == "corr/frames" || name == "layer/samples";
    const size_t per = fields[k].size();
    for (long b = 0; b < nb; ++b)
      for (size_t i = 0; i < per; ++i) {
        const double v = arrays[k].values[b * per + i], n = samples.values[b];
        if ((per_sample && (v > n || v != std::floor(v))) || (n == 0 && v != 0))
          throw RunFileError(path + ": dataset " + name + " holds " +
                             (per_sample ? (v > n ? "more frames than the block's samples"
                                                  : "a fractional count of frames")
                                         : "sums in a block of no samples") +
                             " (row " + std::to_string(b) + "): the file is damaged");
      }
  }
  rf.blocks.resize(nb);
  for (long b = 0; b < nb; ++b) {
    Block &block = rf.blocks[b];
    block.resize(rf.shape);
    block.step_first = static_cast<std::int64_t>(first.values[b]);
    block.step_last = static_cast<std::int64_t>(last.values[b]);
    block.samples = samples.values[b];
    for (size_t k = 0; k < fields.size(); ++k) {
      if (arrays[k].values.empty()) continue;  // an optional field the file lacks: zeros
      const size_t per = fields[k].size();
      std::copy(arrays[k].values.begin() + b * per, arrays[k].values.begin() + (b + 1) * per,
                (block.*fields[k].member).begin());
    }
  }
  return rf;
}

std::vector<LayerFrameRecord> read_layer_frames(const std::string &path) {
  QuietHdf5 quiet;
  require_regular_file(path);
  std::vector<LayerFrameRecord> out;
  Hid file(open_for_reading(path), H5Fclose);
  if (!file.valid()) throw RunFileError("cannot open run file " + path);
  if (H5Lexists(file, "frames", H5P_DEFAULT) <= 0) return out;  // a run file without frames
  const long nindex = count_rows(file, path, "frames/index", 4);
  const long ndata = count_rows(file, path, "frames/data", 6);
  // the rows, and the frames made of them
  require_memory(path, "its " + std::to_string(nindex) + " frames",
                 (4.0 * nindex + 2 * 6.0 * ndata) * sizeof(double));
  const Rows index = read_rows(file, path, "frames/index", 4, nindex);
  const Rows data = read_rows(file, path, "frames/data", 6, ndata);
  for (long k = 0; k < index.count; ++k) {
    const double *e = &index.values[4 * k];
    // step, lag, first row, rows: whole numbers, the rows inside frames/data
    for (int i = 0; i < 4; ++i)
      if (!(e[i] >= 0 && e[i] < 4.6e18 && e[i] == std::floor(e[i])))
        throw RunFileError(path + ": dataset frames/index holds an entry that is no row or " +
                           "step (row " + std::to_string(k) + "): the file is damaged");
    if (e[2] + e[3] > static_cast<double>(data.count)) break;  // rows not all flushed
    LayerFrameRecord f;
    f.step = static_cast<std::int64_t>(e[0]);
    f.lag = static_cast<int>(std::min(e[1], 1e9));
    for (auto i = static_cast<size_t>(e[2]); i < static_cast<size_t>(e[2] + e[3]); ++i) {
      const double *r = &data.values[6 * i];
      f.ids.push_back(r[0]);
      f.x.push_back(r[1]);
      f.y.push_back(r[2]);
      f.ux.push_back(r[3]);
      f.uy.push_back(r[4]);
      f.uz.push_back(r[5]);
    }
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace chutecorr
