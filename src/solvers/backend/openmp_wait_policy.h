#pragma once
// The solvers' parallel regions (OpenMP) must not degrade when anything else
// competes for the cores, the workbench's own UI thread included. libgomp's
// default waiting spins between regions; beside one busy process that made a
// 55k-vertex ADMM run 1.35× slower than passive waiting (40 iterations on
// the bull: 4.84 s against 3.58 s), at a cost of 6% on an idle machine
// (2.35 against 2.50 s). libgomp reads OMP_WAIT_POLICY once, when it is
// loaded, so a program that wants passive waiting sets it and executes itself
// again before doing anything else. A user's own OMP_WAIT_POLICY is kept.

#include <cstdlib>

#include <unistd.h>

namespace wm {

// Call first thing in main(). Returns only if no re-execution was needed or
// it failed (then the program runs on with the default policy).
inline void ensurePassiveOpenMpWaiting(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY")) return;
  ::setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
  ::execv("/proc/self/exe", argv);
}

}  // namespace wm
