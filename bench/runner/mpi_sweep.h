// `mpirun -np R trajlab bench SUITE --out DIR --mpi`: one sweep over R ranks
// (docs/cluster.md). Every rank loads the suite, builds its maps and lists its runs, the
// same list on every rank; rank 0 alone touches the output folder (resume, sweep.json),
// selects the runs to do (resume, --filter, --shard) and broadcasts them; every rank
// prepares the maps those runs need (once per rank: cheaper than broadcasting them, see
// docs/cluster.md) and runs what rank 0 hands it (mpi_dispatch.h) on `jobs` threads; rank
// 0 appends each row to runs.jsonl as it arrives, flushed per row, as the local sweep does.
// Rows record meta.rank and meta.hostname.
#pragma once

#include <ostream>

#include "bench/runner/suite.h"
#include "bench/runner/sweep_runner.h"

namespace trajlab {

// Initialises MPI (MPI_THREAD_FUNNELED) and finalises it before returning: once per
// process. Collective. result.rank / ranks say which rank this is; only rank 0's counts are
// the sweep's, and only rank 0 should report. A setup error on any rank is a kInvalidInput
// result on every rank; `message` is set on the rank(s) that found it (and on rank 0).
SweepResult RunMpiSweep(const Suite& suite, const SweepOptions& options, std::ostream& log);

}  // namespace trajlab
