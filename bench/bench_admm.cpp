// bench_admm: the optimizer's standard problem (docs/performance.md), so that
// results compare with other solvers: an N×N grid over (u, v) ∈ [−0.69, 0.69]²
// lifted onto the unit sphere z = √(1 − u² − v²), ℓ = the mean starting edge
// length, γmax = π/4, the guide a triangulated unit sphere, w_fair = 0.1,
// closeness weight 1.
//
//   build/release/bin/bench_admm [--mu M] [--max-iterations K] [--fairness-in-matrix] [--clearance C] [N ...]
//   (default sizes: 122 245 480)
//
// Reports per-iteration time with 1 and 2 threads, set-up and factorization,
// iterations and wall time to max edge error < 1% and < 0.1% with shear
// violation < 1°, with and without Anderson acceleration, and peak memory.

#include <QCoreApplication>

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "design/example_guides.h"
#include "solvers/admm/admm_solver.h"
#include "spatial/guide_bvh.h"
#include "core/resident_memory.h"
#include "standard_problem.h"

using namespace wm;
using namespace wm::bench;

namespace {

double peakMiB() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss / 1024.0;
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  std::vector<int> sizes;
  double penalty = 0;    // --mu M: override the ADMM penalty (default: the solver's)
  int maxIterations = 1000;  // --max-iterations K: cap each run (per-iteration timing at large N)
  bool inMatrix = false;     // --fairness-in-matrix: the paper's global step (w_fair·FᵀF in the matrix)
  double clearance = AdmmSettings{}.clearance;  // --clearance C: the wire clearance (× ℓ; 0: off)
  for (int k = 1; k < argc; ++k) {
    if (std::string(argv[k]) == "--mu" && k + 1 < argc) penalty = std::stod(argv[++k]);
    else if (std::string(argv[k]) == "--max-iterations" && k + 1 < argc) maxIterations = std::stoi(argv[++k]);
    else if (std::string(argv[k]) == "--fairness-in-matrix") inMatrix = true;
    else if (std::string(argv[k]) == "--clearance" && k + 1 < argc) clearance = std::stod(argv[++k]);
    else sizes.push_back(std::stoi(argv[k]));
  }
  if (sizes.empty()) sizes = {122, 245, 480};

  const StandardGuide standard;
  const GuideSurface& guide = standard.guide;
  std::printf("guide: unit sphere, %d triangles; exact closest points (BVH, warm-started)\n\n", guide.faceCount());
  std::printf("| N | vertices | threads | Anderson | setup+factor (s) | ms / iteration | iters to 1%% | s to 1%% | iters to 0.1%% | s to 0.1%% | peak MiB | solver MiB |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n : sizes) {
    const ChebyshevNet net = sphereGridNet(n);
    std::vector<Vec3> start;
    const WireMeshProblem p = standardProblem(net, standard, &start);
    for (int threads : {1, 2}) {
      for (bool anderson : {true, false}) {
        if (threads == 1 && !anderson) continue;
        AdmmSettings s;
        s.threads = threads;
        s.anderson = anderson;
        s.maxIterations = maxIterations;
        s.clearance = clearance;
        s.fairnessInMatrix = inMatrix;
        s.edgeTolerance = 1e-3;
        s.shearToleranceDeg = 1.0;
        s.stepTolerance = 1e9;  // stop on the constraint tolerances alone
        s.penalty = penalty;
        // The solver's own share: its peak above what the problem already holds.
        const bool peakReset = resetPeakResident();
        const double base = residentMiB("VmRSS");
        const auto t0 = std::chrono::steady_clock::now();
        AdmmSolver solver(p, s);
        const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        int it1 = -1, it01 = -1;
        double s1 = 0, s01 = 0;
        const AdmmResult r = solver.solve(start, [&](const SolverMetrics& m, const std::vector<Vec3>&) {
          if (it1 < 0 && m.maxEdgeError < 1e-2 && m.maxShearViolationDeg < 1) it1 = m.iteration, s1 = m.seconds;
          if (it01 < 0 && m.maxEdgeError < 1e-3 && m.maxShearViolationDeg < 1) it01 = m.iteration, s01 = m.seconds;
          return true;
        });
        if (it01 < 0 && r.converged) it01 = r.iterations, s01 = r.solveSeconds;
        const double perIt = 1e3 * r.solveSeconds / std::max(1, r.iterations);
        const double own = peakReset ? residentMiB("VmHWM") - base : -1;
        std::printf("| %d | %d | %d | %s | %.2f | %.2f | %d | %.3f | %d | %.3f | %.0f | %.0f |\n", n, net.vertexCount(), threads,
                    anderson ? "yes" : "no", setup + r.setupSeconds, perIt, it1, s1, it01, s01, peakMiB(), own);
        const double k = 1e3 / std::max(1, r.iterations);
        std::fprintf(stderr, "    N=%d threads=%d AA=%d per iteration (ms): project+dual %.2f, rhs+targets %.2f, back-solve %.2f, metrics %.2f, Anderson %.2f, separation %.2f (%d lists)\n",
                     n, threads, anderson, k * r.tProject, k * r.tTargets, k * r.tBacksolve, k * r.tMeasure, k * r.tAnderson,
                     k * r.tSeparation, r.separationRebuilds);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
