#pragma once
// Solver backends (§4.2.4's problem, solved different ways): the interface
// every backend implements, the options and result they share, and the
// registry that finds them by name — built like Ceres' linear-solver factory:
// asking for a backend that is not there is an error that lists what is.
//
// Every backend solves the same WireMeshProblem and reports the same
// SolverMetrics per iteration, so runs compare term by term
// (analysis/solver_comparison.h, docs/solvers.md).

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "solvers/problem/wire_mesh_problem.h"

namespace wm {

// An option a backend reads beyond the common ones, for the GUI to offer and
// for `optimize`/`compare` to pass through by key.
struct BackendOption {
  std::string key;       // e.g. "anderson"
  std::string label;     // e.g. "Anderson acceleration"
  double defaultValue = 0;
  double minimum = 0, maximum = 1;
  bool isSwitch = false;  // 0/1
  std::string help;
  bool isInteger = false;  // a count or a choice: whole numbers only (the dock shows no decimals)
};

struct BackendCapabilities {
  bool hardPins = false;              // pinned vertices stay exactly put
  bool shearLimitIsInequality = false;  // |γ| ≤ γmax exactly (else a penalty)
  bool edgeLengthIsConstraint = false;  // ‖xi − xj‖ = ℓ exactly at a fixed point (else a penalty)
  bool multiThreaded = false;
  bool timeLimit = false;             // honours SolverOptions::timeLimitSeconds
  std::vector<BackendOption> options;  // backend-specific keys it reads
};

// What every backend understands; backend-specific keys in `backendOptions`.
struct SolverOptions {
  int maxIterations = 200;         // 0: measure the start only
  double edgeTolerance = 1e-3;     // feasible: max relative edge error ≤ this …
  double shearToleranceDeg = 0.1;  // … and shear violation ≤ this (degrees)
  double stepTolerance = 1e-4;     // converged: feasible, no vertex moved more than this × ℓ in the last iteration …
  double objectiveTolerance = 1e-3;  // … and the objective's estimated remaining decrease ≤ this × it
  double timeLimitSeconds = 0;     // 0: none
  int threads = 0;                 // 0: every core (ADMM: one below 2000 variables); more than the machine has: as many as it has
  // After the backend: a Gauss–Newton constraint polish of a slightly
  // infeasible result (solvers/backend/constraint_polish.h; runOptimization).
  bool polish = true;
  std::map<std::string, double> backendOptions;

  double option(const std::string& key, double fallback) const {
    const auto it = backendOptions.find(key);
    return it == backendOptions.end() ? fallback : it->second;
  }
};

struct SolveResult {
  std::string backend;                 // the name it was registered under
  std::vector<Vec3> positions;         // per net vertex (non-variables unchanged)
  std::vector<SolverMetrics> history;  // one entry per iteration, seconds since the solve began
  int iterations = 0;
  bool converged = false;
  // "tolerances met", "iteration budget spent", "cancelled", … A run the
  // callback stopped says so first: "cancelled", "cancelled (in the coarse
  // levels)" (wasCancelled below).
  std::string stopReason;
  // Wall time: setting up (building and factoring matrices, ADMM's coarse
  // levels) and solving; together, the backend's whole call.
  double setupSeconds = 0, solveSeconds = 0;
  // Net vertices where a step would have crossed wires and was refused
  // (ADMM's Newton stage): there the result is balanced by that guard,
  // a constraint of the problem it solved that has no row (optimize_net.h).
  std::vector<int> guardHeldVertices;
  // Backend-specific facts worth a line in a report ("Anderson steps
  // rejected", "penalty stages"), in order.
  std::vector<std::pair<std::string, double>> details;
};

// Whether the run was stopped by its callback (the user's Stop), wherever it
// was: its stop reason begins with "cancelled". Such a result is kept as it
// was, neither polished nor measured (optimize_net.h).
inline bool wasCancelled(const SolveResult& r) { return r.stopReason.rfind("cancelled", 0) == 0; }

// The detail a backend that keeps wires apart reports: crossing cell pairs of
// its result that are neither the start's nor between sheets that overlapped
// at the start (those slide over each other and cross in other pairs).
inline constexpr const char* kNewCrossingsDetail = "new self-intersections outside the start's overlaps";

// Called after each iteration with its metrics and the current positions;
// returning false stops the run (the best iterate so far is kept).
using IterationCallback = std::function<bool(const SolverMetrics&, const std::vector<Vec3>&)>;

class SolverBackend {
 public:
  virtual ~SolverBackend() = default;
  virtual std::string name() const = 0;     // registry key, lower case: "admm", "ceres"
  virtual std::string title() const = 0;    // for people: "ADMM projection solver"
  virtual std::string version() const = 0;
  virtual BackendCapabilities capabilities() const = 0;
  // Runs from `start` (one position per net vertex). Throws WireMeshError:
  // Usage for bad options, Numerical when the run fails (nothing changes then).
  virtual SolveResult solve(const WireMeshProblem& problem, const std::vector<Vec3>& start, const SolverOptions& options,
                            const IterationCallback& callback) const = 0;
};

// Throws WireMeshError(Usage) naming the setting and its range when an option
// is out of range: iterations outside 0…10⁷, a time limit negative or not a
// number, threads outside 0…1024, tolerances not positive and finite, a
// backend option that is not a finite number.
void validateSolverOptions(const SolverOptions& options);

// Throws WireMeshError(Usage) naming the option, its key and its range when a
// backend option `backend` declares (BackendCapabilities::options) lies
// outside [minimum, maximum], or a switch is neither 0 nor 1. Keys the backend
// does not declare are not its business (optionsNotHonoured lists them).
void validateBackendOptions(const SolverBackend& backend, const SolverOptions& options);

// The thread count a run uses for `requested` (SolverOptions::threads):
// every core for 0, never more than the machine has.
int effectiveThreads(int requested);

// Whether a result meets the options' constraint tolerances, and if not, what
// failed by how much ("edge error 0.85% > 0.1%; shear 1.2° over γmax >
// 0.1°"), for the CLI's exit line, the GUI and recipes.
bool isFeasible(const SolverMetrics& m, const SolverOptions& options);
std::string infeasibilityText(const SolverMetrics& m, const SolverOptions& options);

// The options set in `options` (common or backend-specific) that `backend`
// cannot honour, as labels for a message: e.g. a time limit for a backend
// without one, or "Anderson acceleration" for Ceres.
std::vector<std::string> optionsNotHonoured(const SolverBackend& backend, const SolverOptions& options);

// Why a plugin did or did not load, reported once.
struct PluginReport {
  std::string file;     // the plugin file, or the expected plugin's name when it is missing
  bool loaded = false;
  std::string backend;  // the backend it registered (when loaded)
  std::string reason;   // why not (when not loaded)
};

class SolverRegistry {
 public:
  SolverRegistry();  // ADMM is built in

  // The process-wide registry; plugins are loaded into it once, on first use,
  // from defaultPluginDirectories().
  static SolverRegistry& global();

  void add(std::shared_ptr<const SolverBackend> backend);  // replaces one of the same name
  std::vector<std::string> names() const;
  std::shared_ptr<const SolverBackend> find(const std::string& name) const;  // null if absent
  // Throws WireMeshError(Usage): "no solver backend 'x' (available: admm, ceres)".
  std::shared_ptr<const SolverBackend> get(const std::string& name) const;

  // Loads every solver plugin in `directories` (plugins/solver_plugins.cpp)
  // and records a report per file, and one per expected plugin not found.
  void loadPlugins(const std::vector<std::string>& directories);
  const std::vector<PluginReport>& pluginReports() const { return reports_; }
  // The reports that describe a problem, one line each, for a log.
  std::vector<std::string> pluginProblems() const;

 private:
  std::vector<std::shared_ptr<const SolverBackend>> backends_;
  std::vector<PluginReport> reports_;
};

// Where plugins are looked for: $WIREMESH_PLUGIN_PATH (colon-separated; set
// but empty means nowhere) if set, else <executable>/../lib/wiremesh/plugins,
// which is the plugin folder both in the build tree and in the install tree.
std::vector<std::string> defaultPluginDirectories();

}  // namespace wm
