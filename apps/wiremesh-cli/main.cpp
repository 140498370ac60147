// wiremesh-cli: the command-line face of WireMesh Workbench. Every subcommand
// works through the same document commands as the GUI (operations/document_actions.h).
//
// Exit codes: 0 success, 1 unexpected failure, and for WireMeshError its kind
// (2 usage, 3 I/O, 4 parse, 5 validation, 6 newer version, 7 guide mismatch,
// 8 numerical, 9 cancelled, 10 optimized but infeasible) — see core/error.h.

#include <QCoreApplication>
#ifdef WM_HAVE_PLOTS
#include <QApplication>
#endif

#include <cstdio>

#include "solvers/backend/openmp_wait_policy.h"
#include <iostream>
#include <memory>
#include <string>

#include "cli_commands.h"
#include "core/error.h"

namespace {

// Offscreen Qt asks for the runtime directory and, on a machine without a
// login session (CI, a render farm, ssh), warns that XDG_RUNTIME_DIR is not
// set before using a fallback that works. The warning says nothing about the
// user's files or results, so the CLI drops that one message and passes
// every other one on.
QtMessageHandler qtDefaultHandler = nullptr;
void dropRuntimeDirWarning(QtMsgType type, const QMessageLogContext& context, const QString& message) {
  if (type == QtWarningMsg && message.startsWith("QStandardPaths: XDG_RUNTIME_DIR not set")) return;
  if (qtDefaultHandler) qtDefaultHandler(type, context, message);
}

}  // namespace

int main(int argc, char** argv) {
  wm::ensurePassiveOpenMpWaiting(argv);  // before any OpenMP region
  // Commands that draw plots (Qt Charts) need a QApplication; the CLI never
  // shows a window, so it renders offscreen unless told otherwise.
  std::unique_ptr<QCoreApplication> app;
#ifdef WM_HAVE_PLOTS
  if (argc > 1 && (std::string(argv[1]) == "compare" || std::string(argv[1]) == "report" || std::string(argv[1]) == "export" ||
                   std::string(argv[1]) == "sheets" || std::string(argv[1]) == "sweep")) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    qtDefaultHandler = qInstallMessageHandler(dropRuntimeDirWarning);
    app = std::make_unique<QApplication>(argc, argv);
  }
#endif
  if (!app) app = std::make_unique<QCoreApplication>(argc, argv);
  QCoreApplication::setApplicationName("wiremesh-cli");
  QCoreApplication::setOrganizationName("WireMesh");
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    return wm::cli::run(args, std::cout, std::cerr);
  } catch (const wm::WireMeshError& e) {
    std::cerr << "wiremesh-cli: error: " << e.what() << "\n";
    return static_cast<int>(e.kind());
  } catch (const std::exception& e) {
    std::cerr << "wiremesh-cli: unexpected error: " << e.what() << "\n";
    return 1;
  }
}
