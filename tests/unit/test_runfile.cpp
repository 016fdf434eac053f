#include <fcntl.h>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "analysis.h"
#include "run_description.h"
#include "runfile.h"
#include "synthetic_run.h"

using namespace chutecorr;

namespace {
std::string temp_path(const std::string &name) {
  return std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") + "/chutecorr-" +
         std::to_string(getpid()) + "-" + name;
}
}  // namespace

TEST(RunFile, RoundTripKeepsEveryNumber) {
  SyntheticRun s;
  s.blocks = 3;
  std::string path = temp_path("roundtrip.h5");
  s.write(path);
  RunFile rf = read_run_file(path);
  EXPECT_EQ(rf.schema, kRunFileSchema);
  ASSERT_EQ(rf.blocks.size(), 3u);
  EXPECT_EQ(rf.shape.nlags, 4);
  EXPECT_EQ(rf.meta.string("components"), "xx,xy,xz,yx,yy,yz");
  EXPECT_EQ(rf.meta.number("dr"), 0.25);
  EXPECT_EQ(rf.meta.array("lags_tau")[2], 1.0);
  // numerator / denominator of block 1, lag 2, component yy, r index 3: C = c0 exp(-r / lambda);
  // indexed by hand, as docs/run-file.md lays the arrays out ([lag][comp][r], [lag][alpha][r])
  const Block &b = rf.blocks[1];
  int c = 4, l = 2, k = 3;
  double ratio =
      b.corr_numerator[(l * 6 + c) * s.nr + k] / b.corr_denominator[(l * 2 + 1) * s.nr + k];
  EXPECT_NEAR(ratio, s.c0 * std::exp(-k * s.dr / s.lambda(c, l)), 1e-15);
  EXPECT_EQ(rf.total().samples, 3 * s.samples_per_block);
  std::remove(path.c_str());
}

TEST(RunFile, CreateRefusesAnExistingFileAndAppendContinuesIt) {
  SyntheticRun s;
  s.blocks = 2;
  std::string path = temp_path("append.h5");
  s.write(path);
  const BlockShape shape = s.shape();
  EXPECT_THROW(RunFileWriter(path, RunFileWriter::Mode::create, shape, {}), RunFileError);
  {
    RunFileWriter w(path, RunFileWriter::Mode::append, shape, {});
    EXPECT_EQ(w.blocks(), 2);
    Block b;
    b.resize(shape);
    b.samples = 7;
    w.append(b);
  }
  RunFile rf = read_run_file(path);
  ASSERT_EQ(rf.blocks.size(), 3u);
  EXPECT_EQ(rf.blocks[2].samples, 7);
  BlockShape other = shape;
  other.nr = 5;
  EXPECT_THROW(RunFileWriter(path, RunFileWriter::Mode::append, other, {}), RunFileError);
  std::remove(path.c_str());
}

// A run continued from a restart file older than the file's last block (the documented
// recovery after a kill, from ${out}.restart.a or .b) appended its blocks after those the file
// already held for the same steps: they were counted twice, without a word. The writer now
// refuses it, naming both steps; mode rewind drops the blocks (and raw frames) after the run's
// start instead, once the run writes, and leaves no row of them in any dataset.
TEST(RunFile, AnAppendFromAnOlderStepIsRefusedOrRewound) {
  SyntheticRun s;
  s.blocks = 4;  // steps 0..999, ..., 3000..3999
  s.frames = true;
  std::string path = temp_path("rewind.h5");
  s.write(path);
  const RunFile before = read_run_file(path);
  const BlockShape shape = s.shape();
  {
    RunFileWriter w(path, RunFileWriter::Mode::append, shape, {});
    EXPECT_EQ(w.continue_from(3999, false), 0);  // goes on after the last block: nothing to do
    try {
      w.continue_from(2000, false);
      ADD_FAILURE() << "an append from step 2000 onto blocks up to 3999 was accepted";
    } catch (const RunFileError &e) {
      EXPECT_NE(std::string(e.what()).find("holds blocks up to step 3999, but this run goes on "
                                           "from step 2000"),
                std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("mode rewind"), std::string::npos) << e.what();
    }
    EXPECT_EQ(w.continue_from(2000, true), 2);
    // nothing is dropped before the run writes
    EXPECT_EQ(read_run_file(path).blocks.size(), 4u);
    Block b;
    b.resize(shape);
    b.step_first = 2001;
    b.step_last = 2500;
    b.samples = 7;
    w.append_frame({2500, 0, {1, 2}, {0.5, 1.5}, {2, 3}, {9, 9}, {0, 0}, {0, 0}});
    w.append(b);
  }
  const RunFile after = read_run_file(path);
  ASSERT_EQ(after.blocks.size(), 3u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(after.blocks[k].step_last, before.blocks[k].step_last);
    EXPECT_EQ(after.blocks[k].corr_numerator, before.blocks[k].corr_numerator);
  }
  EXPECT_EQ(after.blocks[2].step_first, 2001);
  EXPECT_EQ(after.blocks[2].samples, 7);
  // the frames at 999 and 1999 kept, those at 2999 and 3999 gone, the new one after them
  const std::vector<LayerFrameRecord> frames = read_layer_frames(path);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[1].step, 1999);
  EXPECT_EQ(frames[2].step, 2500);
  EXPECT_EQ(frames[2].ux, (std::vector<double>{9, 9}));
  // no dataset keeps a row of the dropped blocks (a reader reading one whole saw them)
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  auto rows = [f](const char *name) {
    hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    hid_t space = H5Dget_space(d);
    hsize_t dims[8] = {0};
    H5Sget_simple_extent_dims(space, dims, nullptr);
    H5Sclose(space);
    H5Dclose(d);
    return dims[0];
  };
  for (const BlockArray &a : Block::arrays(shape)) EXPECT_EQ(rows(a.name), 3u) << a.name;
  EXPECT_EQ(rows("frames/index"), 3u);
  EXPECT_EQ(rows("frames/data"), 6u);  // two grains a frame
  H5Fclose(f);
  std::remove(path.c_str());
}

// A run appending to a file rewrote grains_below_base_max with its own count, so that an earlier
// run's leaking base (or grains thrown above the profiles) was no longer in the file, nor in
// fitcorr's warning. A raised number keeps the most the file ever held.
TEST(RunFile, ARaisedNumberKeepsAnEarlierRunsAlarmWhenAppendedTo) {
  SyntheticRun s;
  s.blocks = 1;
  std::string path = temp_path("raised.h5");
  s.write(path);
  const BlockShape shape = s.shape();
  auto append_with = [&](double v) {
    RunFileWriter w(path, RunFileWriter::Mode::append, shape, {});
    Block b;
    b.resize(shape);
    b.samples = 1;
    w.raise_number("grains_below_base_max", v);
    w.set_number("stationarity_verdict", v);
    w.append(b);
  };
  append_with(3);
  append_with(0);  // a later run without a leak: the 3 stays, a set number follows the run
  RunFile rf = read_run_file(path);
  EXPECT_EQ(rf.meta.number("grains_below_base_max"), 3);
  EXPECT_EQ(rf.meta.number("stationarity_verdict"), 0);
  append_with(5);
  EXPECT_EQ(read_run_file(path).meta.number("grains_below_base_max"), 5);
  EXPECT_TRUE(RunDescription::is_running_max("grains_below_base_max"));
  EXPECT_TRUE(RunDescription::is_running_max("grains_above_profiles_max"));
  EXPECT_FALSE(RunDescription::is_running_max("stationarity_verdict"));
  std::remove(path.c_str());
}

// One writer per file: a second writer (another LAMMPS run on the same file, mode append) put
// its blocks at its own row count, over the first's, both ending without a word (400 blocks of
// 800 in the file). It is refused while the first lives, and free again once it is gone.
// A run file whose name is within 12 characters of NAME_MAX has no room for ".writer-lock": the
// lock's open() failed (ENAMETOOLONG) and no lock was taken, so a second writer was let in. Its
// lock is now a shorter name (the name cut, a hash of it), the same for every writer of the file.
TEST(RunFile, ASecondWriterIsRefusedAlsoForANameWithNoRoomForTheLockSuffix) {
  SyntheticRun s;
  s.blocks = 1;
  const std::string prefix = temp_path("");
  const std::size_t taken = prefix.size() - prefix.rfind('/') - 1;
  const std::string stem = std::string(250 - taken - 3, 'n');  // names of 250 of NAME_MAX 255
  const std::string path = temp_path(stem + ".h5"), other = temp_path(stem + ".h6");
  s.write(path);
  const BlockShape shape = s.shape();
  {
    RunFileWriter first(path, RunFileWriter::Mode::append, shape, {});
    EXPECT_THROW(RunFileWriter(path, RunFileWriter::Mode::append, shape, {}), RunFileError);
    // another long name that differs only past the cut has a lock of its own
    s.write(other);
    RunFileWriter beside(other, RunFileWriter::Mode::append, shape, {});
  }
  { RunFileWriter again(path, RunFileWriter::Mode::append, shape, {}); }  // released
  std::remove(path.c_str());
  std::remove(other.c_str());
}

TEST(RunFile, ASecondWriterOfOneFileIsRefusedWhileTheFirstLives) {
  SyntheticRun s;
  s.blocks = 2;
  const std::string path = temp_path("two_writers.h5");
  s.write(path);
  const BlockShape shape = s.shape();
  Block b;
  b.resize(shape);
  b.samples = 3;
  {
    RunFileWriter first(path, RunFileWriter::Mode::append, shape, {});
    try {
      RunFileWriter second(path, RunFileWriter::Mode::append, shape, {});
      ADD_FAILURE() << "a second writer of one file was let in";
    } catch (const RunFileError &e) {
      EXPECT_NE(std::string(e.what()).find("is being written by another writer"), std::string::npos)
          << e.what();
    }
    EXPECT_TRUE(first.append(b));
  }
  // a writer refused for another reason (create on an existing file) holds no lock afterwards
  EXPECT_THROW(RunFileWriter(path, RunFileWriter::Mode::create, shape, {}), RunFileError);
  {
    RunFileWriter again(path, RunFileWriter::Mode::append, shape, {});
    EXPECT_EQ(again.blocks(), 3);
    EXPECT_TRUE(again.append(b));
  }
  EXPECT_EQ(read_run_file(path).blocks.size(), 4u);
  EXPECT_FALSE(std::ifstream(path + ".writer-lock").good()) << "the lock file is left behind";
  std::remove(path.c_str());
}

TEST(RunFile, SurvivesSigkillWithEveryFinishedBlock) {
  std::string path = temp_path("killed.h5");
  const int finished = 5;
  pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    // child: write blocks, then die by SIGKILL with the file still open (no close, no flush
    // beyond what append() does)
    BlockShape shape{2, 2, 8, 4, 3};
    RunMetadata m;
    m.strings["components"] = "xx,yy";
    RunFileWriter w(path, RunFileWriter::Mode::overwrite, shape, m);
    for (int i = 0; i < finished; ++i) {
      Block b;
      b.resize(shape);
      b.samples = i + 1;
      b.corr_numerator.assign(b.corr_numerator.size(), i);
      w.append(b);
    }
    raise(SIGKILL);
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  RunFile rf = read_run_file(path);
  ASSERT_EQ(static_cast<int>(rf.blocks.size()), finished);
  for (int i = 0; i < finished; ++i) {
    EXPECT_EQ(rf.blocks[i].samples, i + 1);
    EXPECT_EQ(rf.blocks[i].corr_numerator[0], i);
  }
  std::remove(path.c_str());
  std::remove((path + ".writer-lock").c_str());  // a killed writer's, its flock gone with it
}

TEST(RunFile, AWriteThatRunsOutOfRoomSaysWhyAndKeepsEveryFinishedBlock) {
  // A file size limit (RLIMIT_FSIZE, SIGXFSZ ignored) makes the disk "full" for this process
  // only: each write beyond it fails with EFBIG, as one on a full disk fails with ENOSPC. Before,
  // the writer ignored a failed flush and left identifiers open on a failed close: the
  // run stopped with "close failed" and then died in HDF5's exit handler (a segmentation fault).
  const std::string path = temp_path("full.h5"), said = temp_path("full.txt");
  const int before = 3;
  BlockShape shape{2, 2, 64, 0, 0};
  RunMetadata m;
  m.strings["components"] = "xx,yy";
  auto block = [&](int i) {
    Block b;
    b.resize(shape);
    b.samples = i + 1;
    b.corr_numerator.assign(b.corr_numerator.size(), i + 0.5);
    return b;
  };
  std::fflush(nullptr);
  pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    signal(SIGXFSZ, SIG_IGN);
    int written = 0;
    std::string message = "no error";
    try {
      RunFileWriter w(path, RunFileWriter::Mode::overwrite, shape, m);
      for (; written < before; ++written) w.append(block(written));
      struct stat st {};
      stat(path.c_str(), &st);
      std::ofstream(said) << "";  // made before the limit
      struct rlimit lim {};
      lim.rlim_cur = lim.rlim_max = static_cast<rlim_t>(st.st_size) + 4096;
      setrlimit(RLIMIT_FSIZE, &lim);
      for (; written < 1000; ++written) w.append(block(written));
    } catch (const RunFileError &e) {
      message = e.what();
    }
    std::ofstream(said, std::ios::app) << message;
    std::exit(written);  // exit, not _exit: HDF5's exit handler runs, and must not crash
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "the writer's process died by signal " << WTERMSIG(status);
  const int written = WEXITSTATUS(status);
  ASSERT_GE(written, before);
  ASSERT_LT(written, 1000);
  std::ifstream in(said);
  const std::string message((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(message.find("no room to write block " + std::to_string(written + 1) + " to " + path +
                         " (File too large; it reserves"),
            std::string::npos)
      << message;
  // every block whose append returned is in the file, intact; the failed one is not
  RunFile rf;
  ASSERT_NO_THROW(rf = read_run_file(path)) << "after " << written << " blocks: " << message;
  ASSERT_EQ(static_cast<int>(rf.blocks.size()), written);
  for (int i = 0; i < written; ++i) {
    EXPECT_EQ(rf.blocks[i].samples, i + 1);
    EXPECT_EQ(rf.blocks[i].corr_numerator.back(), i + 0.5);
  }
  std::remove(path.c_str());
  std::remove(said.c_str());
}

TEST(RunFile, ANewFileWithoutRoomIsRefusedAndLeavesNothingBehind) {
  // before, HDF5's close of the new file failed and its exit handler then crashed
  const std::string path = temp_path("noroom.h5");
  std::fflush(nullptr);  // the child's exit flushes its copies of the buffers
  pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    signal(SIGXFSZ, SIG_IGN);
    struct rlimit lim {};
    lim.rlim_cur = lim.rlim_max = 1024;  // below what the new file's header needs
    setrlimit(RLIMIT_FSIZE, &lim);
    RunMetadata m;
    m.strings["components"] = "xx";
    try {
      RunFileWriter w(path, RunFileWriter::Mode::create, BlockShape{1, 1, 8, 0, 0}, m);
    } catch (const RunFileError &e) {
      const std::string said = e.what();
      // exit, not _exit: HDF5's exit handler runs, and must not crash
      std::exit(said.find("cannot create run file " + path + " (File too large)") == 0 ? 3 : 4);
    }
    std::exit(5);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "died by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 3);
  EXPECT_FALSE(std::ifstream(path));
  EXPECT_FALSE(std::ifstream(path + ".part"));
}

TEST(RunFile, AReaderHoldingTheFileDelaysTheBlocksAndLosesNone) {
  // Another program that keeps the file open (h5py in a notebook) holds HDF5's shared lock, and
  // the writer's open failed: fix chute/h5 stopped the run ("cannot open FILE to write a
  // block"). Now the writer keeps the blocks and writes them, in order, once the file is free.
  const std::string path = temp_path("held.h5");
  BlockShape shape{1, 1, 8, 0, 0};
  RunMetadata m;
  m.strings["components"] = "xx";
  RunFileWriter w(path, RunFileWriter::Mode::overwrite, shape, m);
  auto block = [&](int i) {
    Block b;
    b.resize(shape);
    b.samples = i + 1;
    b.step_first = b.step_last = 100 * i;
    b.corr_numerator.assign(b.corr_numerator.size(), i + 0.25);
    return b;
  };
  ASSERT_TRUE(w.append(block(0)));
  int ready[2], release[2];
  ASSERT_EQ(pipe(ready), 0);
  ASSERT_EQ(pipe(release), 0);
  std::fflush(nullptr);
  pid_t reader = fork();
  ASSERT_GE(reader, 0);
  if (reader == 0) {  // the other program: opens the file with HDF5 and keeps it open
    hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    char c = f >= 0 ? 'y' : 'n';
    if (write(ready[1], &c, 1) != 1) _exit(2);
    if (read(release[0], &c, 1) != 1) _exit(3);
    H5Fclose(f);
    _exit(0);
  }
  char c = 0;
  ASSERT_EQ(read(ready[0], &c, 1), 1);
  ASSERT_EQ(c, 'y');
  EXPECT_FALSE(w.append(block(1)));  // held: kept, the run goes on
  // the memory they hold (fix chute/h5 stops the run beyond a bound of it, as of kept blocks):
  // at least the block's correlation sums (8 numerators, 16 denominators), each block once
  const double one = w.pending_bytes();
  EXPECT_GE(one, (8 + 16) * sizeof(double));
  EXPECT_FALSE(w.append(block(2)));
  EXPECT_EQ(w.pending(), 2u);
  EXPECT_EQ(w.pending_bytes(), 2 * one);
  EXPECT_EQ(w.blocks(), 1);
  ASSERT_EQ(write(release[1], "x", 1), 1);
  int status = 0;
  waitpid(reader, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_TRUE(w.append(block(3)));  // free: the kept blocks first, then this one
  EXPECT_EQ(w.pending(), 0u);
  EXPECT_EQ(w.pending_bytes(), 0.0);
  RunFile rf = read_run_file(path);
  ASSERT_EQ(rf.blocks.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(rf.blocks[i].step_first, 100 * i);
    EXPECT_EQ(rf.blocks[i].corr_numerator[0], i + 0.25);
  }
  std::remove(path.c_str());
}

TEST(RunFile, AReaderWaitsForTheBlockBeingWritten) {
  // while a run writes a block it holds the file's exclusive lock (a few ms); HDF5 refused a
  // reader then, and fitcorr said "cannot open run file" of a file that was fine
  SyntheticRun s;
  s.blocks = 2;
  const std::string path = temp_path("busy.h5");
  s.write(path);
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  std::fflush(nullptr);
  pid_t writer = fork();
  ASSERT_GE(writer, 0);
  if (writer == 0) {  // the writer's lock, held for 0.5 s
    const int fd = ::open(path.c_str(), O_RDONLY);
    const char c = fd >= 0 && flock(fd, LOCK_EX) == 0 ? 'y' : 'n';
    if (write(ready[1], &c, 1) != 1) _exit(2);
    usleep(500000);
    _exit(0);
  }
  char c = 0;
  ASSERT_EQ(read(ready[0], &c, 1), 1);
  ASSERT_EQ(c, 'y');
  RunFile rf;
  EXPECT_NO_THROW(rf = read_run_file(path));
  EXPECT_EQ(rf.blocks.size(), 2u);
  int status = 0;
  waitpid(writer, &status, 0);
  std::remove(path.c_str());
}

TEST(RunFile, ClearErrorsForMissingForeignAndOtherSchemaFiles) {
  EXPECT_THROW(read_run_file("/nonexistent/run.h5"), RunFileError);
  std::string text = temp_path("text.h5");
  {
    std::FILE *f = std::fopen(text.c_str(), "w");
    std::fputs("not hdf5", f);
    std::fclose(f);
  }
  try {
    read_run_file(text);
    FAIL();
  } catch (const RunFileError &e) {
    EXPECT_NE(std::string(e.what()).find("not an HDF5 file"), std::string::npos);
  }
  SyntheticRun s;
  s.blocks = 1;
  std::string path = temp_path("schema.h5");
  s.write(path);
  {
    hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    hid_t a = H5Aopen(f, "schema_version", H5P_DEFAULT);
    double v = 99;
    H5Awrite(a, H5T_NATIVE_DOUBLE, &v);
    H5Aclose(a);
    H5Fclose(f);
  }
  try {
    read_run_file(path);
    FAIL();
  } catch (const RunFileError &e) {
    EXPECT_NE(std::string(e.what()).find("schema version 99"), std::string::npos) << e.what();
  }
  std::remove(text.c_str());
  std::remove(path.c_str());
}

// A file written before layer/u2_inst existed (the dataset removed here) still reads, says so,
// gives NaN (not zero) instantaneous fluctuations with a warning, and refuses to be appended to.
TEST(RunFile, FilesWithoutInstantaneousFluctuationsReadAndWarn) {
  SyntheticRun s;
  std::string path = temp_path("old.h5");
  s.write(path);
  RunFile fresh = read_run_file(path);
  EXPECT_TRUE(fresh.has_u2_inst);
  AnalysisOptions opt;
  opt.bootstrap = 0;
  EXPECT_NEAR(analyse(fresh, opt).u2_inst[0], 0.2, 1e-12);  // the synthetic run's value
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  ASSERT_GE(H5Ldelete(f, "layer/u2_inst", H5P_DEFAULT), 0);
  H5Fclose(f);
  RunFile old = read_run_file(path);
  EXPECT_FALSE(old.has_u2_inst);
  EXPECT_EQ(old.blocks.size(), fresh.blocks.size());
  RunAnalysis a = analyse(old, opt);
  EXPECT_TRUE(std::isnan(a.u2_inst[0]));
  bool warned = false;
  for (const auto &w : a.warnings) warned = warned || w.find("instantaneous") != std::string::npos;
  EXPECT_TRUE(warned);
  EXPECT_THROW(RunFileWriter(path, RunFileWriter::Mode::append, old.shape, old.meta), RunFileError);
  std::remove(path.c_str());
}

// The run description is the one owner of the attribute names: what it writes, it reads back, a
// user attribute stays a user attribute, and the names it owns are reserved.
TEST(RunDescription, RoundTripsThroughARunFileAndKeepsUserAttributesApart) {
  RunDescription d;
  d.theta = 23;
  d.dt = 1e-4;
  d.dr = 0.25;
  d.components = "yy,xx";
  d.layer = "bulk z 11.5 half 0.5";
  d.lags_steps = {200, 2000};
  d.lags_tau = {0.02, 0.2};
  d.stationarity_verdict = 1;
  d.drift_vx = 0.003;
  d.user["h"] = 20;
  d.user["kn"] = 2e5;
  BlockShape shape{2, 2, 5, 0, 0};
  const std::string path = temp_path("rundesc.h5");
  {
    RunFileWriter w(path, RunFileWriter::Mode::overwrite, shape, d.to_metadata());
    Block b;
    b.resize(shape);
    b.samples = 1;
    w.append(b);
  }
  RunDescription back = RunDescription::from_metadata(read_run_file(path).meta);
  std::remove(path.c_str());
  EXPECT_EQ(back.theta, 23);
  EXPECT_EQ(back.dt, 1e-4);
  EXPECT_EQ(back.components, "yy,xx");
  EXPECT_EQ(back.layer, d.layer);
  EXPECT_EQ(back.lags_steps, d.lags_steps);
  EXPECT_EQ(back.stationarity_verdict, 1);
  EXPECT_EQ(back.drift_vx, 0.003);
  EXPECT_TRUE(std::isnan(back.width));  // not given: not written, NaN again
  EXPECT_TRUE(std::isnan(back.g));
  EXPECT_EQ(back.user_number("h"), 20);
  EXPECT_EQ(back.user.size(), 2u);  // h and kn, nothing the description owns
  EXPECT_TRUE(RunDescription::is_reserved("theta"));
  EXPECT_TRUE(RunDescription::is_reserved("schema_version"));
  EXPECT_FALSE(RunDescription::is_reserved("kn"));
  const auto &m = RunDescription::measurement_names();
  EXPECT_NE(std::find(m.begin(), m.end(), "dt"), m.end());
  EXPECT_EQ(std::find(m.begin(), m.end(), "creator"), m.end());
}
