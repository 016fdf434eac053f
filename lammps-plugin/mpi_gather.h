// Every rank's doubles, concatenated in rank order, on every rank (MPI_Allgatherv).
#pragma once
#include <mpi.h>

#include <vector>

namespace chutecorr {

inline std::vector<double> allgather(const std::vector<double> &mine, MPI_Comm world) {
  int nprocs = 1;
  MPI_Comm_size(world, &nprocs);
  int n = static_cast<int>(mine.size());
  std::vector<int> counts(nprocs), offsets(nprocs, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < nprocs; ++p) offsets[p] = offsets[p - 1] + counts[p - 1];
  std::vector<double> all(offsets.back() + counts.back());
  MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE,
                 world);
  return all;
}

}  // namespace chutecorr
