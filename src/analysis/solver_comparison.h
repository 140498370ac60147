#pragma once
// Side-by-side validation of solver backends: every chosen backend runs on the
// identical problem (same net, guide, distance grid, weights and start), and
// the comparison collects what a report needs — final terms and constraint
// errors, wall time, iterations, peak memory, when each met the constraint
// tolerances, the full per-iteration history, and how far apart the results
// lie. The GUI's "Compare backends" panel and `wiremesh-cli compare` share it.

#include <QString>

#include <functional>
#include <string>
#include <vector>

#include "solvers/backend/optimize_net.h"

namespace wm {

struct ComparisonRequest {
  OptimizeRequest base;               // net, problem, common options (its backend is ignored)
  std::vector<std::string> backends;  // e.g. {"admm", "ceres"}
  // The constraint tolerances whose first crossing is reported (edge error
  // < 1%, shear violation < 1°, as the benchmarks use).
  double reportEdgeTolerance = 0.01, reportShearToleranceDeg = 1.0;
};

struct BackendRun {
  std::string backend, title, version;
  SolveResult result;
  ChebyshevNet net;                      // the net with the result's positions
  double peakMemoryMiB = 0;              // resident memory above the run's start
  int toleranceIteration = -1;           // first iteration within the report tolerances
  double toleranceSeconds = -1;
  std::vector<std::string> notHonoured;  // options this backend ignored
  bool stopped = false;                  // cancelled part way: the result is where it got
  Stationarity stationarity;             // of the result, corners within the options' shear tolerance held
};

struct ResultDistance {
  std::string a, b;
  double maxDistance = 0, meanDistance = 0;  // over the net's vertices (in SolverComparison::unit)
};

struct SolverComparison {
  int net = 0;
  int vertices = 0;
  double edgeLength = 0;
  std::string unit;  // the guide's length unit ("mm", …): ℓ, deviations and distances are in it
  double reportEdgeTolerance = 0.01, reportShearToleranceDeg = 1.0;
  std::vector<BackendRun> runs;
  std::vector<ResultDistance> distances;  // every pair of runs
  // Cancelled: the runs that finished, then the one that was stopped
  // (`stopped`); the backends after it did not run.
  bool cancelled = false;
};

// Called per iteration of each run; returning false stops the comparison:
// what ran is returned, marked (cancelling is not an error).
using ComparisonProgress = std::function<bool(const std::string& backend, const SolverMetrics& m)>;

// Throws WireMeshError: Usage (no guide, no net, unknown backend — the message
// lists the registered ones), Numerical (a backend failed).
SolverComparison compareBackends(const DocumentState& state, const ComparisonRequest& request,
                                 const SolverRegistry& registry, const ComparisonProgress& progress = {});

// The summary as a fixed-width text table (one row per backend).
std::string comparisonTable(const SolverComparison& c);

// Writes into `dir` (created if needed; files replaced atomically):
//   summary.txt, summary.csv   the table
//   distances.csv              the distance between every pair of results
//   history.csv                every iteration of every backend
//   comparison.json            all of the above
// Throws WireMeshError(Io) naming the file that could not be written.
void writeComparisonData(const SolverComparison& c, const QString& dir);

}  // namespace wm
