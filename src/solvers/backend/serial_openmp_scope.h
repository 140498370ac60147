#pragma once
// Debian's CHOLMOD (SuiteSparse 5.12) runs parts of its supernodal
// factorization in OpenMP regions of CHOLMOD_OMP_NUM_THREADS = 4 threads,
// whatever the machine has and whatever `threads` the user chose. On our 2
// cores those regions oversubscribe and wait on one another: the mushroom's
// Newton stage spent 35 s of its 41 s in 117 factorizations and made 1.3
// million futex calls; with CHOLMOD's regions on the calling thread the same
// factorizations take 15 s (its serial OpenBLAS does the dense work either
// way, so its regions gained nothing even on 2 threads: 15.1 against 14.6 s).
//
// libgomp's max-active-levels is a per-thread setting, so a scope that sets
// it to 0 makes the parallel regions this thread opens run on it alone and
// leaves every other thread (the UI, a second solve) as it was.

namespace wm {

// This thread's max-active-levels: what a ParallelOpenMpScope gives back.
int openMpActiveLevels();

class SerialOpenMpScope {
 public:
  SerialOpenMpScope();
  ~SerialOpenMpScope();
  SerialOpenMpScope(const SerialOpenMpScope&) = delete;
  SerialOpenMpScope& operator=(const SerialOpenMpScope&) = delete;

 private:
  int outerLevels_;
};

// Inside a SerialOpenMpScope, gives this thread's parallel regions back (a
// Ceres callback measuring the net runs inside Solve's serial scope).
class ParallelOpenMpScope {
 public:
  explicit ParallelOpenMpScope(int levels);
  ~ParallelOpenMpScope();
  ParallelOpenMpScope(const ParallelOpenMpScope&) = delete;
  ParallelOpenMpScope& operator=(const ParallelOpenMpScope&) = delete;

 private:
  int innerLevels_;
};

}  // namespace wm
