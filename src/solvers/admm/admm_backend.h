#pragma once
// The built-in backend: the ADMM projection solver of §4.2.4 with Anderson
// acceleration (solvers/admm/admm_solver.h), behind the SolverBackend interface.
// The registry adds it first; it is not a plugin, so the product runs with
// none.

#include <memory>

#include "solvers/backend/solver_backend.h"

namespace wm {

std::shared_ptr<const SolverBackend> makeAdmmBackend();

}  // namespace wm
