// SolverRegistry::loadPlugins: solver backends as Qt plugins (plugins/).
// Every file is reported once: loaded (and which backend it gave), or why
// not — not a plugin, another interface or interface version, a load error.
// Plugins the build produced but the search path lacks are reported too.

#include <QDir>
#include <QJsonObject>
#include <QPluginLoader>

#include <algorithm>

#include "solvers/backend/solver_backend.h"
#include "solvers/backend/solver_plugin.h"

#ifndef WM_EXPECTED_SOLVER_PLUGINS
#define WM_EXPECTED_SOLVER_PLUGINS ""
#endif

namespace wm {

void SolverRegistry::loadPlugins(const std::vector<std::string>& directories) {
  std::vector<std::string> searched;
  for (const std::string& dir : directories) {
    searched.push_back(dir);
    const QDir d(QString::fromStdString(dir));
    if (!d.exists()) continue;
    for (const QFileInfo& fi : d.entryInfoList(QDir::Files, QDir::Name)) {
      if (!QLibrary::isLibrary(fi.fileName())) continue;
      PluginReport report;
      report.file = fi.absoluteFilePath().toStdString();
      QPluginLoader loader(fi.absoluteFilePath());
      const QString iid = loader.metaData().value("IID").toString();
      if (loader.metaData().isEmpty()) {
        report.reason = "not a Qt plugin (" + loader.errorString().toStdString() + ")";
      } else if (!iid.startsWith(WM_SOLVER_BACKEND_IID_PREFIX)) {
        report.reason = "not a solver backend (interface " + iid.toStdString() + ")";
      } else if (iid != WM_SOLVER_BACKEND_IID) {
        report.reason = "built for solver interface " + iid.mid(int(sizeof(WM_SOLVER_BACKEND_IID_PREFIX)) - 1).toStdString() +
                        ", this program has interface " +
                        std::string(WM_SOLVER_BACKEND_IID).substr(sizeof(WM_SOLVER_BACKEND_IID_PREFIX) - 1);
      } else if (QObject* root = loader.instance(); !root) {
        report.reason = "failed to load: " + loader.errorString().toStdString();
      } else if (auto* plugin = qobject_cast<SolverBackendPlugin*>(root); !plugin) {
        report.reason = "declares the solver interface but does not implement it";
      } else if (auto backend = plugin->createBackend(); !backend) {
        report.reason = "created no backend";
      } else {
        report.loaded = true;
        report.backend = backend->name();
        add(std::move(backend));
      }
      reports_.push_back(report);
    }
  }
  // The plugins this build made, when the search path did not provide them.
  const QStringList expected = QString(WM_EXPECTED_SOLVER_PLUGINS).split(';', Qt::SkipEmptyParts);
  for (const QString& name : expected) {
    if (find(name.toStdString())) continue;
    // A file of that name that failed to load was reported already.
    const bool alreadyReported = std::any_of(reports_.begin(), reports_.end(), [&](const PluginReport& r) {
      return !r.loaded && QFileInfo(QString::fromStdString(r.file)).fileName().contains(name);
    });
    if (alreadyReported) continue;
    PluginReport report;
    report.file = name.toStdString() + " backend";
    std::string where;
    for (const auto& s : searched) where += (where.empty() ? "" : ", ") + s;
    report.reason = searched.empty() ? "not found: the plugin search path is empty (WIREMESH_PLUGIN_PATH)"
                                     : "not found in " + where;
    reports_.push_back(report);
  }
}

}  // namespace wm
