#include "bench/runner/mpi_world.h"

#include <mpi.h>

namespace trajlab {

MpiSession::MpiSession() {
  int provided = MPI_THREAD_SINGLE;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  funneled_ = provided >= MPI_THREAD_FUNNELED;
}

MpiSession::~MpiSession() { PMPI_Finalize(); }

int MpiWorldRank() {
  int rank = 0;
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

int MpiWorldSize() {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

}  // namespace trajlab
