#include "solvers/backend/serial_openmp_scope.h"

#include <omp.h>

namespace wm {

int openMpActiveLevels() { return omp_get_max_active_levels(); }

SerialOpenMpScope::SerialOpenMpScope() : outerLevels_(omp_get_max_active_levels()) { omp_set_max_active_levels(0); }

SerialOpenMpScope::~SerialOpenMpScope() { omp_set_max_active_levels(outerLevels_); }

ParallelOpenMpScope::ParallelOpenMpScope(int levels) : innerLevels_(omp_get_max_active_levels()) {
  omp_set_max_active_levels(levels);
}

ParallelOpenMpScope::~ParallelOpenMpScope() { omp_set_max_active_levels(innerLevels_); }

}  // namespace wm
