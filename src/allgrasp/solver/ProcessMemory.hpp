// How the process's allocator treats freed memory: a setting for executables to make once at
// start (it is process-wide, so the library never makes it on its own).
#pragma once

namespace allgrasp {

// Keeps freed memory in the process for reuse instead of returning it to the system at once.
// CLP allocates its factorization's work areas anew at each refactorization (CoinFactorization::
// getAreas), and with glibc's defaults a worker thread's arena is trimmed after each free
// (madvise) and grows again through page faults, which can take half a search's time
// (docs/benchmarks.md, "Allocator"). Programs that embed the solver should call it too.
// Returns false where the allocator has no such setting.
bool keep_freed_memory_for_reuse();

}  // namespace allgrasp
