// CeresBackend: the reference solver for the problem of §4.2.4, used to
// validate the ADMM solver term by term (docs/solvers.md, "Ceres").
//
//   min_x  Σ_E λ·((‖xi − xj‖ − ℓ)/ℓ)²                       edge length
//        + Σ_A λ·(h(γ − γmax)² + h(−γ − γmax)²)               shear limit, γ = π/2 − ∠
//        + w_fair·Σ_F ‖xi − 2xj + xk‖²                          fairness
//        + Σ_V W(P(xi))·‖D(xi)‖²                                closeness, D = x − P(x)
//
// h(t) = (t + √(t² + ε²))/2 is a smooth hinge (≈ max(t, 0)). The hard
// constraints of the ADMM problem are penalties here, under a continuation
// schedule: λ starts at the ADMM penalty's scale and grows ×10 per stage
// until the constraint tolerances hold. Closeness uses the same exact P(x)
// as ADMM (solvers/problem/guide_projection.h), with the Jacobian of the piecewise
// linear guide's closest-point displacement; W is read at the current foot.
// Pins are parameter blocks held constant, so they hold exactly.

#include <ceres/ceres.h>
#include <ceres/version.h>

#include <QObject>

#include <chrono>
#include <cmath>
#include <thread>

#include <atomic>

#include "core/error.h"
#include "solvers/problem/guide_projection.h"
#include "solvers/backend/serial_openmp_scope.h"
#include "solvers/backend/solver_plugin.h"

namespace wm {
namespace {

constexpr double kHingeSmoothing = 1e-3;  // ε (radians): h(0) = ε/2 ≈ 0.03°

template <typename T>
T smoothHinge(const T& t) {
  return (t + ceres::sqrt(t * t + T(kHingeSmoothing * kHingeSmoothing))) * T(0.5);
}

// (‖a − b‖ − ℓ)/ℓ, scaled by √λ (λ read at each evaluation: the schedule raises it).
struct EdgeLengthResidual {
  double ell;
  const double* sqrtPenalty;
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    const T d0 = a[0] - b[0], d1 = a[1] - b[1], d2 = a[2] - b[2];
    const T len = ceres::sqrt(d0 * d0 + d1 * d1 + d2 * d2 + T(1e-30 * ell * ell));
    r[0] = T(*sqrtPenalty) * (len - T(ell)) / T(ell);
    return true;
  }
};

// The shear at corner j of (i, j, k): γ = π/2 − ∠(xi − xj, xk − xj); two
// hinges, one per side of the limit, scaled by √λ.
struct ShearLimitResidual {
  double gammaMax;
  const double* sqrtPenalty;
  template <typename T>
  bool operator()(const T* xi, const T* xj, const T* xk, T* r) const {
    T a[3], b[3];
    for (int d = 0; d < 3; ++d) a[d] = xi[d] - xj[d], b[d] = xk[d] - xj[d];
    const T cx = a[1] * b[2] - a[2] * b[1], cy = a[2] * b[0] - a[0] * b[2], cz = a[0] * b[1] - a[1] * b[0];
    const T sinPart = ceres::sqrt(cx * cx + cy * cy + cz * cz + T(1e-300));
    const T cosPart = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    const T gamma = T(kPi / 2) - ceres::atan2(sinPart, cosPart);
    r[0] = T(*sqrtPenalty) * smoothHinge(gamma - T(gammaMax));
    r[1] = T(*sqrtPenalty) * smoothHinge(-gamma - T(gammaMax));
    return true;
  }
};

// √w_fair·(xi − 2xj + xk).
struct FairnessResidual {
  double sqrtWeight;
  template <typename T>
  bool operator()(const T* xi, const T* xj, const T* xk, T* r) const {
    for (int d = 0; d < 3; ++d) r[d] = T(sqrtWeight) * (xi[d] - T(2) * xj[d] + xk[d]);
    return true;
  }
};

// √(W·W(P(x)))·D(x), D(x) = x − P(x) with P the exact closest point, and
// ∂D/∂x of the piecewise-linear guide (nnᵀ on a face, I − ttᵀ on an edge, I
// at a corner); W(P(x)) is read at the foot and held constant in the
// derivative. The foot's face warm-starts the next query (an atomic: Ceres
// may evaluate different blocks on different threads).
class ClosenessResidual final : public ceres::SizedCostFunction<3, 3> {
 public:
  ClosenessResidual(const GuideProjection* projection, double weight, int hint)
      : projection_(projection), weight_(weight), hint_(hint) {}
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const Vec3 x(parameters[0][0], parameters[0][1], parameters[0][2]);
    if (!isFinite(x)) return false;
    const GuideFoot foot = projection_->project(x, hint_.load(std::memory_order_relaxed));
    hint_.store(foot.face, std::memory_order_relaxed);
    const double s = std::sqrt(weight_ * foot.weight);
    const Vec3 d = x - foot.point;
    for (int k = 0; k < 3; ++k) residuals[k] = s * d[k];
    if (jacobians && jacobians[0]) {
      const Eigen::Matrix3d J = projection_->displacementJacobian(foot);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) jacobians[0][3 * r + c] = s * J(r, c);  // row-major
    }
    return true;
  }

 private:
  const GuideProjection* projection_;
  double weight_;
  mutable std::atomic<int> hint_;
};

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

class CeresBackend final : public SolverBackend {
 public:
  std::string name() const override { return "ceres"; }
  std::string title() const override { return "Ceres nonlinear least squares (reference)"; }
  std::string version() const override { return std::string("1.0 (Ceres Solver ") + CERES_VERSION_STRING + ")"; }
  BackendCapabilities capabilities() const override {
    BackendCapabilities c;
    c.hardPins = true;
    c.shearLimitIsInequality = false;  // a smooth-hinge penalty
    c.edgeLengthIsConstraint = false;  // a penalty under continuation
    c.multiThreaded = true;
    c.timeLimit = true;
    c.options = {
        {"initialPenalty", "Initial penalty λ₀", 0, 0, 1e12, false,
         "weight of the constraint residuals at the first stage; 0: ℓ²·10·(closeness weight + w_fair), the ADMM scale"},
        {"penaltyGrowth", "Penalty growth per stage", 10, 1.5, 1000, false, "λ is multiplied by this between stages"},
        {"maxStages", "Continuation stages", 8, 1, 30, false, "at most this many penalty stages", true},
    };
    return c;
  }

  SolveResult solve(const WireMeshProblem& p, const std::vector<Vec3>& start, const SolverOptions& o,
                    const IterationCallback& callback) const override {
    const auto tStart = Clock::now();
    if (!p.projection.valid()) throw WireMeshError(ErrorKind::Usage, "ceres: the problem has no guide projection");
    if (static_cast<int>(start.size()) != p.vertexCount)
      throw WireMeshError(ErrorKind::Usage, "ceres: one start position per net vertex is needed");
    for (const Vec3& v : start)
      if (!isFinite(v))
        throw WireMeshError(ErrorKind::Numerical, "ceres: the start positions contain NaN or infinite coordinates; the net is unchanged");
    const double ell = p.edgeLength;
    const double w = p.settings.fairnessWeight, W = p.settings.closenessWeight;
    const double lambda0 = o.option("initialPenalty", 0) > 0 ? o.option("initialPenalty", 0) : ell * ell * 10 * (W + w);
    const double growth = o.option("penaltyGrowth", 10);
    const int maxStages = static_cast<int>(o.option("maxStages", 8));
    if (!(growth > 1) || maxStages < 1)
      throw WireMeshError(ErrorKind::Usage, "ceres: the penalty growth must exceed 1 and the stage count be ≥ 1");

    std::vector<Vec3> x = start;
    double sqrtPenalty = std::sqrt(lambda0);
    ceres::Problem::Options po;
    po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    auto block = [&](int v) { return x[v].data(); };
    for (const auto& e : p.edges)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<EdgeLengthResidual, 1, 3, 3>(
                                   new EdgeLengthResidual{ell, &sqrtPenalty}),
                               nullptr, block(e[0]), block(e[1]));
    for (const auto& c : p.corners)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<ShearLimitResidual, 2, 3, 3, 3>(
                                   new ShearLimitResidual{p.settings.shearLimit, &sqrtPenalty}),
                               nullptr, block(c[0]), block(c[1]), block(c[2]));
    if (w > 0)
      for (const auto& f : p.triples)
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<FairnessResidual, 3, 3, 3, 3>(
                                     new FairnessResidual{std::sqrt(w)}),
                                 nullptr, block(f[0]), block(f[1]), block(f[2]));
    if (W > 0)
      for (const int v : p.vertexOf)
        problem.AddResidualBlock(new ClosenessResidual(&p.projection, W, p.projection.project(start[v]).face), nullptr,
                                 block(v));
    for (int v = 0; v < p.vertexCount; ++v)
      if (p.isPinned[v] && problem.HasParameterBlock(block(v))) problem.SetParameterBlockConstant(block(v));

    SolveResult result;
    result.backend = name();
    result.setupSeconds = since(tStart);
    const auto tSolve = Clock::now();
    int iteration = 0;
    bool stop = false;
    std::vector<GuideFoot> feet;  // the metrics' closest points, kept to warm-start the next
    const int threads = effectiveThreads(o.threads);
    std::string stopReason;

    // Per Levenberg–Marquardt iteration: the shared metrics, the caller's
    // callback, the budget and the time limit.
    class Recorder final : public ceres::IterationCallback {
     public:
      explicit Recorder(const std::function<ceres::CallbackReturnType(const ceres::IterationSummary&)>& f) : f_(f) {}
      ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override { return f_(s); }

     private:
      std::function<ceres::CallbackReturnType(const ceres::IterationSummary&)> f_;
    };
    const int ownLevels = openMpActiveLevels();  // for measure() inside Solve's serial scope
    Recorder recorder([&](const ceres::IterationSummary& s) {
      if (s.iteration == 0) return ceres::SOLVER_CONTINUE;  // the stage's initial evaluation
      ++iteration;
      const ParallelOpenMpScope ownRegions(ownLevels);
      SolverMetrics m = measure(p, x, &feet, threads);
      m.iteration = iteration;
      m.seconds = since(tSolve);
      result.history.push_back(m);
      if (callback && !callback(m, x)) {
        stop = true;
        stopReason = "cancelled";
        return ceres::SOLVER_ABORT;
      }
      if (iteration >= o.maxIterations) {
        stop = true;
        stopReason = "iteration budget spent";
        return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
      }
      if (o.timeLimitSeconds > 0 && m.seconds >= o.timeLimitSeconds) {
        stop = true;
        stopReason = "time limit reached";
        return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
      }
      return ceres::SOLVER_CONTINUE;
    });

    ceres::Solver::Options options;
    options.minimizer_type = ceres::TRUST_REGION;
    options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
    options.num_threads = threads;
    options.update_state_every_iteration = true;  // the callback reads x
    options.callbacks.push_back(&recorder);
    options.function_tolerance = 1e-12;
    options.gradient_tolerance = 1e-14;
    options.parameter_tolerance = 1e-12;
    options.logging_type = ceres::SILENT;
    options.minimizer_progress_to_stdout = false;

    int stages = 0;
    for (; stages < maxStages && !stop; ++stages) {
      if (stages > 0) sqrtPenalty *= std::sqrt(growth);
      options.max_num_iterations = std::max(1, o.maxIterations - iteration);
      if (o.timeLimitSeconds > 0) options.max_solver_time_in_seconds = std::max(1e-3, o.timeLimitSeconds - since(tSolve));
      ceres::Solver::Summary summary;
      {
        // CHOLMOD, inside Solve, runs its regions on this thread: its own 4
        // OpenMP threads oversubscribe 2 cores (serial_openmp_scope.h).
        // Ceres' evaluation threads are C++ threads, not affected.
        const SerialOpenMpScope serialCholmod;
        ceres::Solve(options, &problem, &summary);
      }
      if (summary.termination_type == ceres::FAILURE)
        throw WireMeshError(ErrorKind::Numerical, "ceres: " + summary.message + "; the net is unchanged");
      for (const Vec3& v : x)
        if (!isFinite(v))
          throw WireMeshError(ErrorKind::Numerical, "ceres: the solve produced NaN or infinite positions; the net is unchanged");
      if (stop) {
        ++stages;  // the stage it stopped in ran: it is counted, and λ is its own
        break;
      }
      const SolverMetrics m = measure(p, x, &feet, threads);
      if (m.maxEdgeError <= o.edgeTolerance && m.maxShearViolationDeg <= o.shearToleranceDeg) {
        result.converged = true;
        stopReason = "tolerances met";
        ++stages;
        break;
      }
      if (o.timeLimitSeconds > 0 && since(tSolve) >= o.timeLimitSeconds) {
        stopReason = "time limit reached";
        ++stages;
        break;
      }
    }
    if (stopReason.empty()) stopReason = "penalty stages spent";
    // The last entry carries exact distances, like the ADMM backend's.
    SolverMetrics last = measure(p, x, &feet, threads);
    last.iteration = iteration;
    last.seconds = since(tSolve);
    if (!result.history.empty() && result.history.back().iteration == iteration) result.history.back() = last;
    else result.history.push_back(last);
    result.iterations = iteration;
    result.stopReason = stopReason;
    result.positions = x;
    result.solveSeconds = since(tSolve);
    result.details = {{"penalty stages", static_cast<double>(stages)},
                      {"final penalty λ", sqrtPenalty * sqrtPenalty},
                      {"residual blocks", static_cast<double>(problem.NumResidualBlocks())}};
    return result;
  }
};

}  // namespace
}  // namespace wm

class CeresBackendPlugin final : public QObject, public wm::SolverBackendPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID WM_SOLVER_BACKEND_IID FILE "ceres_backend.json")
  Q_INTERFACES(wm::SolverBackendPlugin)
 public:
  std::shared_ptr<const wm::SolverBackend> createBackend() const override { return std::make_shared<wm::CeresBackend>(); }
};

#include "ceres_backend.moc"
