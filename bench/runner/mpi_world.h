// This process's place in MPI_COMM_WORLD, and MPI's lifetime (init to finalize).
//
// Why not MPI_Comm_rank and MPI_Finalize directly: the sequential MUMPS libraries that
// Debian's Ipopt links (libdmumps_seq, libmumps_common_seq) export dummy MPI_Init,
// MPI_Comm_rank, MPI_Finalize and MPI_Wtime, and the dynamic linker finds them before
// libmpi's, so every rank would be rank 0 and MPI would never be finalised. The profiling
// entry points (PMPI_*) of those two are libmpi's alone; every other MPI call is not shadowed.
#pragma once

namespace trajlab {

// MPI_Init_thread(MPI_THREAD_FUNNELED) on construction, finalize on destruction.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  // The library gives at least MPI_THREAD_FUNNELED (MPI calls from the main thread only).
  bool funneled() const { return funneled_; }

 private:
  bool funneled_ = false;
};

int MpiWorldRank();
int MpiWorldSize();

}  // namespace trajlab
