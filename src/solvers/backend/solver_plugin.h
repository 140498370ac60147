#pragma once
// The Qt plugin interface for solver backends. A plugin is a QObject that
// implements SolverBackendPlugin and declares
//   Q_PLUGIN_METADATA(IID WM_SOLVER_BACKEND_IID FILE "<name>.json")
//   Q_INTERFACES(wm::SolverBackendPlugin)
// The interface id carries its version: a plugin built against another
// version is reported and skipped, never called. What crosses the boundary:
// the SolverBackend vtable, the flat arrays of WireMeshProblem (index sets,
// pins, settings, sizes) and the virtual queries of its GuideProjection —
// never the net, the guide or the BVH (version 2; version 1 plugins called
// their own static copy of the BVH code on the host's objects).

#include <QtPlugin>

#include <memory>

#include "solvers/backend/solver_backend.h"

#define WM_SOLVER_BACKEND_IID_PREFIX "org.wiremesh.SolverBackend/"
#define WM_SOLVER_BACKEND_IID WM_SOLVER_BACKEND_IID_PREFIX "2"

namespace wm {

class SolverBackendPlugin {
 public:
  virtual ~SolverBackendPlugin() = default;
  virtual std::shared_ptr<const SolverBackend> createBackend() const = 0;
};

}  // namespace wm

Q_DECLARE_INTERFACE(wm::SolverBackendPlugin, WM_SOLVER_BACKEND_IID)
