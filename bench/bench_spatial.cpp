// bench_spatial: guide queries and Phase I integration at the sizes of the
// integration issue's targets (2-core machine):
//   - 1M exact closest-point queries on a 100k-triangle guide: ≤ 1 s
//   - distance grid 256³ for a 100k-triangle guide: ≤ 10 s, and P(x) within
//     half a cell of the exact closest point
//   - integrating a 200×200-vertex net on a 100k-triangle guide: ≤ 0.5 s
//
//   build/release/bin/bench_spatial [--quick]

#include <QCoreApplication>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>

#include <omp.h>

#include "design/curve_tools.h"
#include "design/example_guides.h"
#include "design/integration.h"
#include "spatial/distance_field.h"
#include "spatial/guide_queries.h"

using namespace wm;

namespace {
double seconds(const std::chrono::steady_clock::time_point& a) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}
void row(const std::string& what, const std::string& size, double s, const std::string& target, const std::string& extra = "") {
  std::printf("| %-40s | %-26s | %9.3f | %-8s | %s\n", what.c_str(), size.c_str(), s, target.c_str(), extra.c_str());
}
}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  const int res = quick ? 60 : 177;  // facade: (8n/5)·n·2 triangles → 177: ~100k
  std::printf("threads: %d\n\n", omp_get_max_threads());
  std::printf("| %-40s | %-26s | %9s | %-8s | %s\n", "operation", "size", "time (s)", "target", "notes");
  std::printf("|%s|%s|%s|%s|---|\n", std::string(42, '-').c_str(), std::string(28, '-').c_str(), std::string(11, '-').c_str(),
              std::string(10, '-').c_str());

  const GuideSurface sphere = makeExampleGuide("sphere", quick ? 64 : 158);  // 4n² ≈ 100k triangles
  const std::string sphereSize = std::to_string(sphere.faceCount()) + " triangles";
  // The guide's structures, apart and together (the optimizer needs only the
  // BVH; the triangle hash is built when a Phase I tool first asks).
  auto t = std::chrono::steady_clock::now();
  { const GuideBvh bvh(sphere); }
  row("build BVH", sphereSize, seconds(t), "");
  t = std::chrono::steady_clock::now();
  { const TriangleHash hash(sphere); }
  row("build triangle hash", sphereSize, seconds(t), "");
  t = std::chrono::steady_clock::now();
  const GuideQueries q(sphere);
  row("build GuideQueries", sphereSize, seconds(t), "");

  // 1M closest-point queries near the surface (the closeness term's case) and in the box.
  const int nq = quick ? 100000 : 1000000;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Vec3> pts(nq);
  for (auto& p : pts) {
    const Vec3 d = Vec3(u(rng), u(rng), u(rng)).normalized();
    p = d * kExampleSphereRadius * (1 + 0.05 * u(rng));
  }
  double sink = 0;
  t = std::chrono::steady_clock::now();
#pragma omp parallel for reduction(+ : sink) schedule(static)
  for (int k = 0; k < nq; ++k) sink += q.bvh().closestPoint(pts[k]).distance;
  row("closest point, near the surface", std::to_string(nq) + " queries", seconds(t), nq == 1000000 ? "≤ 1" : "",
      "checksum " + std::to_string(sink / nq));
  for (auto& p : pts) p = Vec3(u(rng), u(rng), u(rng)) * 1.4 * kExampleSphereRadius;
  sink = 0;
  t = std::chrono::steady_clock::now();
#pragma omp parallel for reduction(+ : sink) schedule(static)
  for (int k = 0; k < nq; ++k) sink += q.bvh().closestPoint(pts[k]).distance;
  row("closest point, anywhere in the padded box", std::to_string(nq) + " queries", seconds(t), "", "");

  // Distance grid.
  const int grid = quick ? 96 : 256;
  t = std::chrono::steady_clock::now();
  const GuideDistanceField field(sphere, {grid, 0.2});
  const double tGrid = seconds(t);
  double worst = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec3 x = Vec3(u(rng), u(rng), u(rng)).normalized() * kExampleSphereRadius * (1 + 0.05 * u(rng));
    worst = std::max(worst, (field.project(x) - q.bvh().closestPoint(x).point).norm());
  }
  const auto n = field.nodeCounts();
  row("distance grid " + std::to_string(grid) + "^3", sphereSize, tGrid, grid == 256 ? "≤ 10" : "",
      std::to_string(n[0]) + "×" + std::to_string(n[1]) + "×" + std::to_string(n[2]) + " nodes, " +
          std::to_string(field.memoryBytes() >> 20) + " MiB; max |P(x) − exact| = " + std::to_string(worst / field.cellSize()) +
          " cells");

  // Integration: a 200×200-vertex net (Cauchy, ±100 samples per axis) on a
  // 100k-triangle facade-like guide, with the shear limit off so the whole data rectangle fills.
  const GuideSurface facade = makeExampleGuide("facade", res);
  const GuideQueries fq(facade);
  {
    const BoundingBox& fb = facade.boundingBox();
    std::vector<Vec3> fp(nq);
    for (auto& p : fp)
      p = fb.center() + 0.7 * Vec3(u(rng) * fb.size().x(), u(rng) * fb.size().y(), u(rng) * std::max(fb.size().z(), 0.2 * fb.size().x()));
    sink = 0;
    t = std::chrono::steady_clock::now();
#pragma omp parallel for reduction(+ : sink) schedule(static)
    for (int k = 0; k < nq; ++k) sink += fq.bvh().closestPoint(fp[k]).distance;
    row("closest point, facade, in the padded box", std::to_string(nq) + " on " + std::to_string(facade.faceCount()) + " tris",
        seconds(t), "", "");
  }
  const GuideCurve a = planeSectionNear(facade, Vec3(200, 125, 0), Vec3(0, 1, 0), Vec3(200, 125, 0));
  const GuideCurve b = planeSectionNear(facade, Vec3(200, 125, 0), Vec3(1, 0, 0), Vec3(200, 125, 0));
  IntegrationOptions o;
  o.edgeLength = quick ? 2.4 : 1.2;  // 250 mm tall facade: about ±100 samples along j
  o.respectShearLimit = false;
  t = std::chrono::steady_clock::now();
  const IntegrationResult r = integrateCauchy(fq, a, b, o);
  const double tInt = seconds(t);
  row("Cauchy integration", std::to_string(r.net.vertexCount()) + " vertices on " + std::to_string(facade.faceCount()) + " tris",
      tInt, quick ? "" : "≤ 0.5", std::to_string(r.cellCount()) + " cells");
  return sink > 0 ? 0 : 1;
}
