#include "design/weight_brush.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "core/error.h"
#include "core/guide_mesh.h"
#include "core/guide_surface.h"

namespace wm {

const char* brushModeName(BrushMode m) {
  switch (m) {
    case BrushMode::Add: return "add";
    case BrushMode::Subtract: return "subtract";
    case BrushMode::Smooth: return "smooth";
  }
  return "add";
}

bool brushModeFromName(const std::string& name, BrushMode* m) {
  for (BrushMode b : {BrushMode::Add, BrushMode::Subtract, BrushMode::Smooth})
    if (name == brushModeName(b)) {
      *m = b;
      return true;
    }
  return false;
}

void WeightBrush::validate() const {
  if (!(radius > 0) || !std::isfinite(radius)) throw WireMeshError(ErrorKind::Usage, "brush: the radius must be positive");
  if (!(strength >= 0) || !std::isfinite(strength)) throw WireMeshError(ErrorKind::Usage, "brush: the strength must be non-negative");
  if (mode == BrushMode::Smooth && strength > 1)
    throw WireMeshError(ErrorKind::Usage, "brush: a smoothing strength is a blend and must lie in [0, 1]");
  if (!(maxWeight > 0) || !std::isfinite(maxWeight)) throw WireMeshError(ErrorKind::Usage, "brush: the largest weight must be positive");
}

double brushFalloff(double d, double r) {
  if (d >= r) return 0;
  const double t = 1 - (d / r) * (d / r);
  return t * t;
}

std::map<int, double> brushDab(const GuideSurface& guide, const GuideWeights& weights, const Vec3& centre,
                               const WeightBrush& b) {
  b.validate();
  const std::vector<double> w = weights.values(guide.vertexCount());
  std::map<int, double> out;
  const GuideMesh& mesh = guide.mesh();
  for (int v = 0; v < guide.vertexCount(); ++v) {
    const double f = brushFalloff((guide.position(v) - centre).norm(), b.radius);
    if (f <= 0) continue;
    double nw = w[v];
    switch (b.mode) {
      case BrushMode::Add: nw = w[v] + b.strength * f; break;
      case BrushMode::Subtract: nw = w[v] - b.strength * f; break;
      case BrushMode::Smooth: {
        // The one-ring mean of the weights before this dab (a Jacobi step,
        // so the result does not depend on the vertex order).
        double sum = 0;
        int n = 0;
        for (auto vv = mesh.cvv_iter(mesh.vertex_handle(v)); vv.is_valid(); ++vv) {
          sum += w[vv->idx()];
          ++n;
        }
        if (n > 0) nw = w[v] + b.strength * f * (sum / n - w[v]);
        break;
      }
    }
    nw = std::clamp(nw, 0.0, b.maxWeight);
    if (nw != w[v]) out[v] = nw;
  }
  return out;
}

int newStrokeId() {
  static std::atomic<int> next{1};
  return next++;
}

}  // namespace wm
