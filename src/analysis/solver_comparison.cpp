#include "analysis/solver_comparison.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/resident_memory.h"

namespace wm {
namespace {

void writeAtomically(const QString& path, const std::string& text) { writeFileAtomically(path.toStdString(), text); }

QJsonObject metricsJson(const SolverMetrics& m) {
  return {{"iteration", m.iteration},
          {"stage", stageName(m.stage)},
          {"seconds", m.seconds},
          {"maxEdgeError", m.maxEdgeError},
          {"meanEdgeError", m.meanEdgeError},
          {"maxShearViolationDeg", m.maxShearViolationDeg},
          {"meanDeviation", m.meanDeviation},
          {"maxDeviation", m.maxDeviation},
          {"exactDeviation", m.exactDeviation},
          {"fairness", m.fairness},
          {"closeness", m.closeness}};
}

std::string shortNumber(double x) {
  std::ostringstream o;
  o << std::setprecision(3) << x;
  return o.str();
}

}  // namespace

SolverComparison compareBackends(const DocumentState& state, const ComparisonRequest& req, const SolverRegistry& registry,
                                 const ComparisonProgress& progress) {
  if (req.backends.empty()) throw WireMeshError(ErrorKind::Usage, "compare: no backends chosen");
  std::vector<std::shared_ptr<const SolverBackend>> backends;
  for (const std::string& name : req.backends) backends.push_back(registry.get(name));  // fails early, listing what is there
  // One problem for all: the same net, guide, grid, weights and start.
  const PreparedProblem prepared = prepareProblem(state, req.base);
  SolverComparison c;
  c.net = req.base.net;
  c.vertices = prepared.problem.net->liveVertexCount();  // the net as the backends see it (its live cells)
  c.edgeLength = prepared.problem.net->edgeLength();
  if (state.guide) c.unit = state.guide->unit();
  c.reportEdgeTolerance = req.reportEdgeTolerance;
  c.reportShearToleranceDeg = req.reportShearToleranceDeg;
  for (const auto& backend : backends) validateBackendOptions(*backend, req.base.solver);  // before any run
  for (const auto& backend : backends) {
    BackendRun run;
    run.backend = backend->name();
    run.title = backend->title();
    run.version = backend->version();
    run.notHonoured = optionsNotHonoured(*backend, req.base.solver);
    const bool peakReset = resetPeakResident();
    const double base = residentMiB("VmRSS");
    double sampled = base;
    bool cancelled = false;
    run.result = backend->solve(prepared.problem, prepared.start, req.base.solver,
                                [&](const SolverMetrics& m, const std::vector<Vec3>&) {
                                  if (m.iteration % 5 == 0) sampled = std::max(sampled, residentMiB("VmRSS"));
                                  if (progress && !progress(run.backend, m)) cancelled = true;
                                  return !cancelled;
                                });
    run.stopped = cancelled;
    const double peak = std::max(sampled, peakReset ? residentMiB("VmHWM") : 0.0);
    run.peakMemoryMiB = std::max(0.0, peak - base);
    for (const SolverMetrics& m : run.result.history)
      if (m.maxEdgeError < req.reportEdgeTolerance && m.maxShearViolationDeg < req.reportShearToleranceDeg) {
        run.toleranceIteration = m.iteration;
        run.toleranceSeconds = m.seconds;
        break;
      }
    run.stationarity = resultStationarity(*backend, prepared, run.result.positions, req.base.solver, run.result.guardHeldVertices);
    run.net = *prepared.problem.net;
    for (int v = 0; v < run.net.vertexCount(); ++v) run.net.setPosition(v, run.result.positions[v]);
    c.runs.push_back(std::move(run));
    if (cancelled) {
      c.cancelled = true;
      break;
    }
  }
  for (size_t i = 0; i < c.runs.size(); ++i)
    for (size_t j = i + 1; j < c.runs.size(); ++j) {
      ResultDistance d{c.runs[i].backend, c.runs[j].backend, 0, 0};
      const auto &a = c.runs[i].result.positions, &b = c.runs[j].result.positions;
      int count = 0;
      for (int v : prepared.problem.vertexOf) {
        const double dist = (a[v] - b[v]).norm();
        d.maxDistance = std::max(d.maxDistance, dist);
        d.meanDistance += dist;
        ++count;
      }
      if (count) d.meanDistance /= count;
      c.distances.push_back(d);
    }
  return c;
}

std::string comparisonTable(const SolverComparison& c) {
  std::ostringstream o;
  o << "net " << c.net << ": " << c.vertices << " vertices, l = " << c.edgeLength << (c.unit.empty() ? "" : " ")
    << c.unit << (c.unit.empty() ? "" : " (deviations and distances in " + c.unit + ")") << "\n";
  o << std::left << std::setw(8) << "backend" << std::right << std::setw(12) << "fairness" << std::setw(12) << "closeness"
    << std::setw(12) << "edge err %" << std::setw(12) << "shear +deg" << std::setw(12) << "mean dev" << std::setw(12)
    << "max dev" << std::setw(10) << "time s" << std::setw(8) << "iters" << std::setw(10) << "peak MiB" << std::setw(14)
    << "to tol (s)" << std::setw(14) << "unbalanced %" << "  stop\n";
  for (const BackendRun& r : c.runs) {
    const SolverMetrics& m = r.result.history.empty() ? SolverMetrics{} : r.result.history.back();
    o << std::left << std::setw(8) << r.backend << std::right << std::setprecision(5) << std::setw(12) << m.fairness
      << std::setw(12) << m.closeness << std::setw(12) << 100 * m.maxEdgeError << std::setw(12) << m.maxShearViolationDeg
      << std::setw(12) << m.meanDeviation << std::setw(12) << m.maxDeviation << std::setw(10) << std::setprecision(3)
      << r.result.solveSeconds << std::setw(8) << r.result.iterations << std::setw(10) << std::setprecision(4)
      << r.peakMemoryMiB << std::setw(14)
      << (r.toleranceIteration < 0 ? std::string("never") : shortNumber(r.toleranceSeconds)) << std::setw(14)
      << stationarityPercent(r.stationarity) << "  " << r.result.stopReason << "\n";
  }
  o << "tolerances for 'to tol': edge error < " << 100 * c.reportEdgeTolerance << "%, shear violation < "
    << c.reportShearToleranceDeg << " deg\n";
  for (const ResultDistance& d : c.distances)
    o << "distance " << d.a << " - " << d.b << ": max " << d.maxDistance << " (" << 100 * d.maxDistance / c.edgeLength
      << "% of l), mean " << d.meanDistance << "\n";
  for (const BackendRun& r : c.runs)
    for (const std::string& n : r.notHonoured) o << "note: " << r.backend << " does not use '" << n << "'\n";
  return o.str();
}

void writeComparisonData(const SolverComparison& c, const QString& dir) {
  if (!QDir().mkpath(dir)) throw WireMeshError(ErrorKind::Io, dir.toStdString() + ": the folder cannot be created");
  const QDir d(dir);
  writeAtomically(d.filePath("summary.txt"), comparisonTable(c));
  std::ostringstream csv;
  csv.precision(10);
  csv << "backend,version,fairness,closeness,max_edge_error,mean_edge_error,max_shear_violation_deg,mean_deviation,"
         "max_deviation,seconds,setup_seconds,iterations,peak_mib,tolerance_iteration,tolerance_seconds,converged,stop_reason,"
         "unbalanced_force_relative,held_corners,held_contacts,worst_i,worst_j,guard_held,unbalanced_with_guard_held_pinned\n";
  for (const BackendRun& r : c.runs) {
    const SolverMetrics& m = r.result.history.empty() ? SolverMetrics{} : r.result.history.back();
    csv << r.backend << ",\"" << r.version << "\"," << m.fairness << "," << m.closeness << "," << m.maxEdgeError << ","
        << m.meanEdgeError << "," << m.maxShearViolationDeg << "," << m.meanDeviation << "," << m.maxDeviation << ","
        << r.result.solveSeconds << "," << r.result.setupSeconds << "," << r.result.iterations << "," << r.peakMemoryMiB
        << "," << r.toleranceIteration << "," << r.toleranceSeconds << "," << (r.result.converged ? 1 : 0) << ",\""
        << r.result.stopReason << "\",";
    if (r.stationarity.measured)
      csv << r.stationarity.relative() << "," << r.stationarity.heldCorners << "," << r.stationarity.heldContacts << ","
          << (r.stationarity.worstVertex >= 0 ? std::to_string(r.stationarity.worstI) + "," + std::to_string(r.stationarity.worstJ) : ",")
          << "," << r.stationarity.guardHeld << ",";
    else csv << ",,,,,,";  // not measured: empty
    if (r.stationarity.measured && r.stationarity.guardHeld > 0) csv << r.stationarity.guardPinnedRelative;
    csv << "\n";
  }
  writeAtomically(d.filePath("summary.csv"), csv.str());
  std::ostringstream dist;
  dist.precision(10);
  dist << "a,b,max_distance,mean_distance,max_distance_over_l\n";
  for (const ResultDistance& x : c.distances)
    dist << x.a << "," << x.b << "," << x.maxDistance << "," << x.meanDistance << "," << x.maxDistance / c.edgeLength << "\n";
  writeAtomically(d.filePath("distances.csv"), dist.str());
  std::ostringstream hist;
  hist.precision(10);
  hist << "backend,iteration,seconds,max_edge_error,mean_edge_error,max_shear_violation_deg,mean_deviation,max_deviation,"
          "exact_deviation,fairness,closeness,stage\n";
  for (const BackendRun& r : c.runs)
    for (const SolverMetrics& m : r.result.history)
      hist << r.backend << "," << m.iteration << "," << m.seconds << "," << m.maxEdgeError << "," << m.meanEdgeError << ","
           << m.maxShearViolationDeg << "," << m.meanDeviation << "," << m.maxDeviation << "," << (m.exactDeviation ? 1 : 0)
           << "," << m.fairness << "," << m.closeness << "," << stageName(m.stage) << "\n";
  writeAtomically(d.filePath("history.csv"), hist.str());
  QJsonArray runs;
  for (const BackendRun& r : c.runs) {
    QJsonArray history, notes, details;
    for (const SolverMetrics& m : r.result.history) history.append(metricsJson(m));
    for (const auto& n : r.notHonoured) notes.append(QString::fromStdString(n));
    for (const auto& [k, v] : r.result.details) details.append(QJsonObject{{"name", QString::fromStdString(k)}, {"value", v}});
    runs.append(QJsonObject{{"backend", QString::fromStdString(r.backend)},
                            {"title", QString::fromStdString(r.title)},
                            {"version", QString::fromStdString(r.version)},
                            {"final", r.result.history.empty() ? QJsonObject{} : metricsJson(r.result.history.back())},
                            {"seconds", r.result.solveSeconds},
                            {"setupSeconds", r.result.setupSeconds},
                            {"iterations", r.result.iterations},
                            {"converged", r.result.converged},
                            {"stopReason", QString::fromStdString(r.result.stopReason)},
                            {"peakMemoryMiB", r.peakMemoryMiB},
                            {"toleranceIteration", r.toleranceIteration},
                            {"toleranceSeconds", r.toleranceSeconds},
                            {"unbalancedForceRelative", r.stationarity.measured ? QJsonValue(r.stationarity.relative()) : QJsonValue()},
                            {"heldCorners", r.stationarity.heldCorners},
                            {"heldContacts", r.stationarity.heldContacts},
                            // where the unbalanced force is largest: the net vertex (i, j)
                            {"worstVertexIJ", r.stationarity.measured && r.stationarity.worstVertex >= 0
                                                ? QJsonValue(QJsonArray{r.stationarity.worstI, r.stationarity.worstJ})
                                                : QJsonValue()},
                            // the vertices where the crossing guard refused steps, and the residual with them pinned
                            {"guardHeldVertices", r.stationarity.guardHeld},
                            {"unbalancedWithGuardHeldPinned", r.stationarity.measured && r.stationarity.guardHeld > 0
                                                                  ? QJsonValue(r.stationarity.guardPinnedRelative)
                                                                  : QJsonValue()},
                            {"notHonoured", notes},
                            {"details", details},
                            {"history", history}});
  }
  QJsonArray distances;
  for (const ResultDistance& x : c.distances)
    distances.append(QJsonObject{{"a", QString::fromStdString(x.a)},
                                 {"b", QString::fromStdString(x.b)},
                                 {"maxDistance", x.maxDistance},
                                 {"meanDistance", x.meanDistance}});
  const QJsonObject root{{"format", "wiremesh-solver-comparison"},
                         {"version", 1},
                         {"net", c.net},
                         {"vertices", c.vertices},
                         {"edgeLength", c.edgeLength},
                         {"unit", QString::fromStdString(c.unit)},
                         {"reportEdgeTolerance", c.reportEdgeTolerance},
                         {"reportShearToleranceDeg", c.reportShearToleranceDeg},
                         {"runs", runs},
                         {"distances", distances}};
  writeAtomically(d.filePath("comparison.json"), QJsonDocument(root).toJson().toStdString());
}

}  // namespace wm
