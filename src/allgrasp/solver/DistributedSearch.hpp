// The search over the ranks of an MPI job (mpirun -np N allgrasp ...): every rank runs its
// own Search (with threads) and rank 0 also coordinates. Ranks report their load to rank 0;
// an idle rank gets boxes from the most loaded one (rank 0 tells that rank to send half of
// its queue, oldest boxes first, as plain doubles). Rank 0 ends the search when every rank is
// idle and no boxes are on the way, or stops it at a limit or on a signal, then gathers every
// rank's solutions and open boxes and merges them as one process would.
#pragma once

#include <optional>

#include "allgrasp/solver/BranchAndPrune.hpp"

namespace allgrasp {

// MPI for this process: initialised only when started by an MPI launcher (so that the
// program without mpirun behaves as a plain program), finalised on destruction.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  bool distributed() const { return size_ > 1; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Ends every rank of the job with this exit code (after an error on one of them).
  [[noreturn]] void abort(int code) const;

 private:
  bool initialised_ = false;
  int rank_ = 0, size_ = 1;
};

// Runs the search over all ranks (every rank calls it, with the same system and options).
// Rank 0 returns the merged result and writes the checkpoints (options.output.checkpoint, with the
// state of every rank); other ranks return an empty result. `resumed` (rank 0 only): the
// checkpoint to continue from.
SolveResult solve_distributed(const LiftedSystem& system, const SolverOptions& options,
                              const std::optional<SearchState>& resumed);

}  // namespace allgrasp
