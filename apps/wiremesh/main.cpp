// wiremesh: the WireMesh Workbench desktop application.
//   wiremesh [FILE]   opens a project (.wmd) or imports a guide mesh; with no
//                     file it starts on the built-in example.
//   --recipe FILE     then runs a recipe's operations on it (File › Run recipe).

#include <QApplication>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QTimer>

#include <cstdio>

#include "solvers/backend/openmp_wait_policy.h"

#include "ui/app/main_window.h"
#include "ui/panels/analysis_panel.h"
#include "ui/views/vtk_view.h"

int main(int argc, char** argv) {
  wm::ensurePassiveOpenMpWaiting(argv);  // before any OpenMP region
  wm::ui::setupApplicationGraphics();  // before QApplication exists
  QApplication app(argc, argv);
  QApplication::setApplicationName("WireMesh Workbench");
  QApplication::setOrganizationName("WireMesh");
  QApplication::setApplicationVersion(WM_VERSION);

  QCommandLineParser parser;
  parser.setApplicationDescription("Design freeform surfaces from woven wire mesh.");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("file", "Project (.wmd) or guide mesh (.obj .off .ply .stl) to open.");
  QCommandLineOption screenshot("screenshot", "Render the window once, save it as PNG to FILE and quit.", "FILE");
  parser.addOption(screenshot);
  QCommandLineOption raiseDock("raise-dock", "Bring the dock NAME to the front (e.g. dockAnalysis, dockCompare).", "NAME");
  parser.addOption(raiseDock);
  QCommandLineOption recipe("recipe", "Run the recipe FILE's operations on the design once it is open (File › Run recipe).", "FILE");
  parser.addOption(recipe);
  parser.process(app);

  wm::ui::MainWindow window;
  if (parser.isSet(screenshot)) window.setRestoreQuestion(nullptr);  // a picture, not a session
  window.show();
  if (!parser.positionalArguments().isEmpty()) window.openFile(parser.positionalArguments().first());
  if (parser.isSet(raiseDock)) {
    if (auto* dock = window.findChild<QDockWidget*>(parser.value(raiseDock))) {
      dock->show();
      dock->raise();
    } else {
      std::fprintf(stderr, "wiremesh: --raise-dock: no dock named %s\n", qPrintable(parser.value(raiseDock)));
      return 2;  // a usage error, as wiremesh-cli's
    }
  }
  if (parser.isSet(recipe)) {
    // Once a file given on the command line has loaded.
    auto* timer = new QTimer(&window);
    QObject::connect(timer, &QTimer::timeout, &window, [&window, timer, path = parser.value(recipe)] {
      if (window.isBusy()) return;
      timer->stop();
      window.runRecipe(path);
    });
    timer->start(200);
  }
  if (parser.isSet(screenshot)) {
    const QString out = parser.value(screenshot);
    // Wait until a file given on the command line has loaded and a frame was
    // drawn, and the analysis (which runs off the UI thread) has shown its
    // result: a picture of the Realizability dock on a 55k net showed "no net".
    auto* timer = new QTimer(&window);
    QObject::connect(timer, &QTimer::timeout, &window, [&window, out, timer] {
      if (window.isBusy() || window.analysisPanel()->isBusy()) return;
      timer->stop();
      const bool ok = window.grab().save(out);
      std::fprintf(ok ? stdout : stderr, ok ? "wrote %s\n" : "could not write %s\n", qPrintable(out));
      QApplication::exit(ok ? 0 : 3);
    });
    timer->start(1500);
  }
  return app.exec();
}
