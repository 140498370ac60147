// bench_backends: ADMM against the Ceres reference on the standard problem
// (standard_problem.h; w_fair = 0.1, closeness 1, γmax = π/4): wall time for
// each backend to reach max edge error < 1% with shear violation < 1°, and
// the ratio. Both run on the identical problem (same grid, guide, distance
// field, start) through the registry, as `wiremesh-cli compare` does.
//
//   build/release/bin/bench_backends [--threads T] [N ...]   (default sizes: 45 122 → 2k, 15k vertices)

#include <QCoreApplication>

#include <chrono>
#include <cstdio>
#include <string>

#include "solvers/backend/solver_backend.h"
#include "spatial/guide_bvh.h"
#include "standard_problem.h"

using namespace wm;
using namespace wm::bench;

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  std::vector<int> sizes;
  int threads = 2;
  for (int k = 1; k < argc; ++k) {
    if (std::string(argv[k]) == "--threads" && k + 1 < argc) threads = std::stoi(argv[++k]);
    else sizes.push_back(std::stoi(argv[k]));
  }
  if (sizes.empty()) sizes = {45, 122};
  const SolverRegistry& registry = SolverRegistry::global();
  for (const std::string& p : registry.pluginProblems()) std::fprintf(stderr, "warning: %s\n", p.c_str());
  if (!registry.find("ceres")) {
    std::fprintf(stderr, "bench_backends: the Ceres plugin is not available\n");
    return 1;
  }
  const StandardGuide standard;
  std::printf("threads %d; tolerance: max edge error < 1%% and shear violation < 1 deg\n\n", threads);
  std::printf("| N | vertices | backend | set-up (s) | iterations to tol | s to tol | ms / iteration | final edge err %% | final mean dev | Ceres / ADMM |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n : sizes) {
    const ChebyshevNet net = sphereGridNet(n);
    std::vector<Vec3> start;
    const WireMeshProblem p = standardProblem(net, standard, &start);
    double admmSeconds = 0;
    for (const char* name : {"admm", "ceres"}) {
      SolverOptions o;
      o.maxIterations = 2000;
      o.edgeTolerance = 1e-2;
      o.shearToleranceDeg = 1.0;
      o.stepTolerance = 1e9;  // stop at the constraint tolerances alone
      o.threads = threads;
      int it = -1;
      double secs = -1;
      const SolveResult r = registry.get(name)->solve(p, start, o, [&](const SolverMetrics& m, const std::vector<Vec3>&) {
        if (it < 0 && m.maxEdgeError < 1e-2 && m.maxShearViolationDeg < 1) it = m.iteration, secs = m.seconds;
        return true;
      });
      if (it < 0 && r.converged) it = r.iterations, secs = r.solveSeconds;
      // Time to tolerance includes the backend's set-up (factorization, problem building).
      const double total = secs < 0 ? -1 : secs + r.setupSeconds;
      if (std::string(name) == "admm") admmSeconds = total;
      const SolverMetrics& m = r.history.back();
      char ratio[32] = "";
      if (std::string(name) == "ceres" && admmSeconds > 0 && total > 0) std::snprintf(ratio, sizeof ratio, "%.1f×", total / admmSeconds);
      std::printf("| %d | %d | %s | %.3f | %d | %.3f | %.2f | %.3g | %.3g | %s |\n", n, net.vertexCount(), name, r.setupSeconds,
                  it, total, 1e3 * r.solveSeconds / std::max(1, r.iterations), 100 * m.maxEdgeError, m.meanDeviation, ratio);
      std::fflush(stdout);
    }
  }
  return 0;
}
