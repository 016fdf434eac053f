// A fix's sealed restart record (restart_record.h): read back as written, and every change of
// one of its values told as damage (or, for its mark, as an older layout) without a read past
// the record. Each record is given in a buffer of exactly its size, as LAMMPS holds it, so a
// read beyond it is a fault under AddressSanitizer.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "restart_record.h"

using namespace chutecorr;

namespace {

struct Exact {  // a record in a heap block of its exact size
  std::unique_ptr<double[]> values;
  explicit Exact(const std::vector<double> &r) : values(new double[r.size()]) {
    std::copy(r.begin(), r.end(), values.get());
  }
};

const std::vector<double> kBody{3e6, 1000, 20.5, 9.25, 64.0, 2000, 20.51, 9.3, 64.2, 25, 1, 1e-4};

}  // namespace

TEST(RestartRecord, ASealedRecordOpensAsItsBody) {
  const std::vector<double> sealed = seal_record(kBody);
  ASSERT_EQ(sealed.size(), kRecordHeadValues + kBody.size() + 2);  // head, body, hash
  const Exact raw(sealed);
  const OpenedRecord r = open_record(raw.values.get(), 100);
  ASSERT_EQ(r.kind, OpenedRecord::Kind::sealed) << r.why;
  EXPECT_EQ(r.body, kBody);
  // an empty body is a record too
  const Exact empty(seal_record({}));
  const OpenedRecord e = open_record(empty.values.get(), 100);
  EXPECT_EQ(e.kind, OpenedRecord::Kind::sealed);
  EXPECT_TRUE(e.body.empty());
}

TEST(RestartRecord, EveryChangedValueIsDamageOrAnOlderLayoutNeverAReadBeyond) {
  const std::vector<double> sealed = seal_record(kBody);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  int damaged = 0, older = 0;
  for (size_t k = 0; k < sealed.size(); ++k) {
    for (double v : {nan, inf, -1.0, 0.0, 1e12, 1e300, sealed[k] + 1, sealed[k] * 2,
                     std::nextafter(sealed[k], inf)}) {
      if (v == sealed[k]) continue;  // (0 * 2)
      std::vector<double> changed = sealed;
      changed[k] = v;
      const Exact raw(changed);
      const OpenedRecord r = open_record(raw.values.get(), 100);
      if (k == 1) {
        EXPECT_EQ(r.kind, OpenedRecord::Kind::older) << "mark changed to " << v;
        ++older;
      } else {
        EXPECT_EQ(r.kind, OpenedRecord::Kind::damaged) << "value " << k << " changed to " << v;
        EXPECT_FALSE(r.why.empty());
        ++damaged;
      }
    }
  }
  EXPECT_GT(damaged, 100);
  EXPECT_GT(older, 5);
}

TEST(RestartRecord, ACountBeyondTheFixsBoundIsDamageEvenWhenRepeated) {
  std::vector<double> sealed = seal_record(kBody);
  // both counts changed alike (one pattern damage does not make): the fix's bound still holds
  sealed[0] = sealed[2] = 1e9;
  const Exact raw(sealed);
  const OpenedRecord r = open_record(raw.values.get(), 100);
  EXPECT_EQ(r.kind, OpenedRecord::Kind::damaged);
  EXPECT_NE(r.why.find("not a whole number from 4 to 104"), std::string::npos) << r.why;
}

TEST(RestartRecord, AnOlderRecordIsToldFromItsHeadAlone) {
  // fix chute/base's records before the seal: count, window, samples..., scene, mark
  const std::vector<double> older{9, 3e6, 1000, 20.5, 9.25, 64.0, 25, 1, 1e-4, 7.0e300};
  const Exact raw(older);
  EXPECT_EQ(open_record(raw.values.get(), 100).kind, OpenedRecord::Kind::older);
}
