// Runs a suite on MPI ranks (`mpirun -np N zsonbench run SUITE --mpi`):
// rank 0 plans the run as RunSuite does (resume, settings, shard), hands out
// one row at a time to whichever of ranks 1..N-1 is ready, appends each
// finished row to the partial files as it arrives and writes the same result
// files as `-j` (episodes.csv, summary.csv, trajectories.jsonl byte for byte;
// timing.csv's seconds are the machines'). Rank 0 only coordinates: N ranks
// run N-1 rows at a time. With one rank, it runs the rows itself (RunSuite).
// Killed and run again, it resumes from the partial files like RunSuite.
#pragma once

#include <string>

#include "benchmark/harness/runner.h"

namespace zsn::bench {

// MPI_Init on construction (unless already initialised), MPI_Finalize on destruction.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
  bool owned_ = false;
};

// Rank 0 returns the run's report (and throws the run's errors: a changed
// configuration without --force, a worker that cannot read the data, a full
// disk); the other ranks return an empty report once told to stop.
RunReport RunSuiteMpi(const Suite& suite, const RunOptions& options, const MpiSession& session);

// The MPI library's name and version ("Open MPI v4.1.4").
std::string MpiLibraryVersion();

}  // namespace zsn::bench
