#include "solvers/backend/solver_backend.h"

#include <QCoreApplication>
#include <QDir>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <sstream>
#include <thread>

#include "core/error.h"
#include "solvers/admm/admm_backend.h"

namespace wm {
namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : ", ") + i;
  return s;
}

}  // namespace

void validateSolverOptions(const SolverOptions& o) {
  auto fail = [](const std::string& what) { throw WireMeshError(ErrorKind::Usage, "optimize: " + what); };
  if (o.maxIterations < 0 || o.maxIterations > 10'000'000)
    fail("the iteration count must lie in 0…10000000, got " + std::to_string(o.maxIterations));
  if (!std::isfinite(o.timeLimitSeconds) || o.timeLimitSeconds < 0)
    fail("the time limit must be a number of seconds ≥ 0 (0: none)");
  if (o.threads < 0 || o.threads > 1024) fail("the thread count must lie in 0…1024 (0: every core), got " + std::to_string(o.threads));
  for (auto [name, value] : {std::pair<const char*, double>{"edge tolerance", o.edgeTolerance},
                             {"shear tolerance", o.shearToleranceDeg},
                             {"step tolerance", o.stepTolerance},
                             {"objective tolerance", o.objectiveTolerance}})
    if (!(std::isfinite(value) && value > 0)) fail(std::string("the ") + name + " must be a finite number > 0");
  for (const auto& [key, value] : o.backendOptions)
    if (!std::isfinite(value)) fail("the backend option '" + key + "' must be a finite number");
}

int effectiveThreads(int requested) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return requested <= 0 ? cores : std::min(requested, cores);
}

bool isFeasible(const SolverMetrics& m, const SolverOptions& o) {
  return m.maxEdgeError <= o.edgeTolerance && m.maxShearViolationDeg <= o.shearToleranceDeg;
}

std::string infeasibilityText(const SolverMetrics& m, const SolverOptions& o) {
  auto num = [](double v) {
    std::ostringstream s;
    s.precision(3);
    s << v;
    return s.str();
  };
  std::string out;
  if (m.maxEdgeError > o.edgeTolerance)
    out += "max edge error " + num(100 * m.maxEdgeError) + "% > " + num(100 * o.edgeTolerance) + "%";
  if (m.maxShearViolationDeg > o.shearToleranceDeg)
    out += (out.empty() ? "" : "; ") + std::string("shear ") + num(m.maxShearViolationDeg) + "° beyond γmax > " +
           num(o.shearToleranceDeg) + "°";
  return out;
}

void validateBackendOptions(const SolverBackend& backend, const SolverOptions& options) {
  for (const BackendOption& b : backend.capabilities().options) {
    const auto it = options.backendOptions.find(b.key);
    if (it == options.backendOptions.end()) continue;
    const double v = it->second;
    const bool ok = b.isSwitch ? (v == 0 || v == 1) : (v >= b.minimum && v <= b.maximum && (!b.isInteger || v == std::floor(v)));
    if (!ok) {
      std::ostringstream range;
      if (b.isSwitch) range << "0 or 1";
      else range << b.minimum << "…" << b.maximum << (b.isInteger ? ", a whole number" : "");
      std::ostringstream got;
      got << v;
      throw WireMeshError(ErrorKind::Usage, "optimize: " + backend.name() + " option " + b.key + " (" + b.label + ") must be " +
                                                (b.isSwitch ? "" : "in ") + range.str() + ", got " + got.str());
    }
  }
}

std::vector<std::string> optionsNotHonoured(const SolverBackend& backend, const SolverOptions& options) {
  const BackendCapabilities c = backend.capabilities();
  std::vector<std::string> out;
  if (options.timeLimitSeconds > 0 && !c.timeLimit) out.push_back("time limit");
  if (options.threads > 1 && !c.multiThreaded) out.push_back("threads");
  for (const auto& option : options.backendOptions) {
    const std::string& key = option.first;  // a named variable: lambdas cannot capture a structured binding in C++17
    const bool known = std::any_of(c.options.begin(), c.options.end(), [&](const BackendOption& b) { return b.key == key; });
    if (!known) out.push_back(key);
  }
  return out;
}

SolverRegistry::SolverRegistry() { add(makeAdmmBackend()); }

SolverRegistry& SolverRegistry::global() {
  static SolverRegistry registry;
  static std::once_flag loaded;
  std::call_once(loaded, [] { registry.loadPlugins(defaultPluginDirectories()); });
  return registry;
}

void SolverRegistry::add(std::shared_ptr<const SolverBackend> backend) {
  const std::string n = backend->name();
  backends_.erase(std::remove_if(backends_.begin(), backends_.end(), [&](const auto& b) { return b->name() == n; }),
                  backends_.end());
  backends_.push_back(std::move(backend));
}

std::vector<std::string> SolverRegistry::names() const {
  std::vector<std::string> n;
  for (const auto& b : backends_) n.push_back(b->name());
  return n;
}

std::shared_ptr<const SolverBackend> SolverRegistry::find(const std::string& name) const {
  for (const auto& b : backends_)
    if (b->name() == name) return b;
  return nullptr;
}

std::shared_ptr<const SolverBackend> SolverRegistry::get(const std::string& name) const {
  if (auto b = find(name)) return b;
  std::string msg = "no solver backend '" + name + "' (available: " + joined(names()) + ")";
  for (const PluginReport& r : reports_)
    if (!r.loaded) msg += "; " + r.file + ": " + r.reason;
  throw WireMeshError(ErrorKind::Usage, msg);
}

std::vector<std::string> SolverRegistry::pluginProblems() const {
  std::vector<std::string> out;
  for (const PluginReport& r : reports_)
    if (!r.loaded) out.push_back("plugin " + r.file + ": " + r.reason);
  return out;
}

std::vector<std::string> defaultPluginDirectories() {
  if (const char* env = std::getenv("WIREMESH_PLUGIN_PATH")) {
    std::vector<std::string> dirs;
    std::stringstream ss(env);
    for (std::string d; std::getline(ss, d, ':');)
      if (!d.empty()) dirs.push_back(d);
    return dirs;
  }
  const QString appDir = QCoreApplication::instance() ? QCoreApplication::applicationDirPath() : QDir::currentPath();
  return {QDir::cleanPath(appDir + "/../lib/wiremesh/plugins").toStdString()};
}

}  // namespace wm
