// bench_model: costs of the model layer at design sizes (up to the paper's
// largest net, 230,880 vertices): guide generation and validation, mesh IO,
// wire extraction and constraint metrics, project save/load.
//
//   build/release/bin/bench_model [--quick]
//
// Prints one table; each row is the median of several runs.

#include <QCoreApplication>
#include <QDir>
#include <QTemporaryDir>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "analysis/curvature.h"
#include "design/example_guides.h"
#include "document/project_file.h"
#include "io/mesh_io.h"
#include "solvers/problem/net_metrics.h"

#include "bench_timing.h"

using namespace wm;

namespace {

using bench::medianSeconds;

void row(const std::string& what, const std::string& size, double seconds) {
  std::printf("| %-44s | %-22s | %10.1f |\n", what.c_str(), size.c_str(), seconds * 1e3);
}

// An N×N net lifted onto the unit sphere (the optimizer's standard problem).
ChebyshevNet sphereGridNet(int n) {
  ChebyshevNet net(1.38 / (n - 1));
  std::vector<int> id(n * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double u = -0.69 + 1.38 * i / (n - 1), v = -0.69 + 1.38 * j / (n - 1);
      id[j * n + i] = net.addVertex(Vec3(u, v, std::sqrt(1 - u * u - v * v)), i, j);
    }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i)
      net.addCell({id[j * n + i], id[j * n + i + 1], id[(j + 1) * n + i + 1], id[(j + 1) * n + i]}, i, j);
  return net;
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  const int runs = quick ? 1 : 3;
  QTemporaryDir dir;

  std::printf("| %-44s | %-22s | %10s |\n", "operation", "size", "time (ms)");
  std::printf("|%s|%s|%s|\n", std::string(46, '-').c_str(), std::string(24, '-').c_str(), std::string(12, '-').c_str());

  for (int res : quick ? std::vector<int>{100} : std::vector<int>{100, 224}) {
    GuideSurface g;
    const double tGen = medianSeconds(runs, [&] { g = makeExampleGuide("sphere", res); });
    const std::string size = std::to_string(g.faceCount()) + " triangles";
    row("generate + validate sphere guide", size, tGen);
    const double tK = medianSeconds(runs, [&] { curvatureTotals(g, vertexCurvature(g)); });
    row("angle-defect curvature (all vertices)", size, tK);
    for (const char* ext : {".obj", ".ply", ".stl"}) {
      const std::string p = dir.filePath(QString("g") + ext).toStdString();
      const double tw = medianSeconds(runs, [&] { writeGuideFile(g, p); });
      row(std::string("write guide ") + ext, size, tw);
      const double tr = medianSeconds(runs, [&] { readGuideFile(p); });
      row(std::string("read + validate guide ") + ext, size, tr);
    }
  }

  for (int n : quick ? std::vector<int>{122} : std::vector<int>{122, 245, 480}) {
    const ChebyshevNet net = sphereGridNet(n);
    const std::string size = std::to_string(net.vertexCount()) + " net vertices";
    row("build NxN sphere net", size, medianSeconds(runs, [&] { sphereGridNet(n); }));
    row("wire edges (dedup over live cells)", size, medianSeconds(runs, [&] { net.wireEdges(); }));
    row("net shape (pieces, boundary loops, χ)", size, medianSeconds(runs, [&] { netShape(net); }));
    row("live vertex count (info, the layer list)", size, medianSeconds(runs, [&] { return net.liveVertexCount(); }));
    row("constraint metrics (edge error, shear)", size,
        medianSeconds(runs, [&] { computeNetMetrics(net, kPi / 4); }));
    DocumentState s;
    s.guide = std::make_shared<GuideSurface>(makeExampleGuide("sphere", 48));
    s.nets.push_back({"net", net, true});
    const QString p = dir.filePath("p.wmd");
    row("save project (atomic)", size, medianSeconds(runs, [&] { saveProject(s, p); }));
    row("load project", size, medianSeconds(runs, [&] { loadProject(p); }));
  }
  return 0;
}
