#include "operations/paint_weights.h"

#include <algorithm>
#include <cmath>

#include "core/format.h"
#include "core/error.h"
#include "core/guide_surface.h"
#include "document/commands.h"
#include "spatial/guide_cache.h"

namespace wm {

int paintDab(Document& doc, int strokeId, const Vec3& centre, const WeightBrush& brush) {
  return paintDabs(doc, strokeId, {centre}, brush);
}

int paintDabs(Document& doc, int strokeId, const std::vector<Vec3>& centres, const WeightBrush& brush) {
  if (!doc.guide()) throw WireMeshError(ErrorKind::Usage, "paint weights: there is no guide surface");
  BrushStroke stroke(*doc.guide(), doc.weights(), brush);
  for (const Vec3& c : centres) stroke.dab(c);
  const std::map<int, double> change = stroke.changed();
  if (!change.empty()) doc.push(new PaintWeightsCommand(&doc, strokeId, change));
  return static_cast<int>(change.size());
}

int paintStroke(Document& doc, const std::vector<Vec3>& points, const WeightBrush& brush) {
  brush.validate();
  if (points.empty()) throw WireMeshError(ErrorKind::Usage, "paint weights: a stroke needs at least one point");
  if (!doc.guide()) throw WireMeshError(ErrorKind::Usage, "paint weights: there is no guide surface");
  // A stroke comes from a mouse, a recipe or a file: refuse one no brush on
  // this guide can paint before dabbing (a point at 1e9 would be 10¹⁰ dabs).
  const BoundingBox& box = doc.guide()->boundingBox();
  const double spacing = brush.radius / 4;
  double dabs = 1;
  for (size_t k = 0; k < points.size(); ++k) {
    if (!box.near(points[k], kFarFromGuide))
      throw WireMeshError(ErrorKind::Usage, "paint weights: point " + std::to_string(k) + " at " + pointText(points[k]) +
                                                " lies more than " + numberText(kFarFromGuide) + " guide diagonals (" +
                                                numberText(box.diagonal()) + ") from the guide");
    if (k > 0) dabs += std::max(1.0, std::ceil((points[k] - points[k - 1]).norm() / spacing));
  }
  if (dabs > kMaxStrokeDabs)
    throw WireMeshError(ErrorKind::Usage, "paint weights: the stroke would make " + std::to_string(static_cast<long long>(dabs)) +
                                              " dabs of radius " + numberText(brush.radius) + ", more than " +
                                              std::to_string(kMaxStrokeDabs) + "; use a larger radius or a shorter stroke");
  // The dabs run in memory (BrushStroke) and the stroke is pushed as one
  // command: a dab per command rewrote all of W each time.
  const auto ctx = guideContext(doc.state().guide);
  BrushStroke stroke(*doc.guide(), doc.weights(), brush);
  int hintFace = -1;
  auto dab = [&](const Vec3& p) {
    // The brush rides on the guide; the previous dab's foot bounds the search.
    const SurfacePoint foot = ctx->queries->bvh().closestPointNear(p, hintFace);
    hintFace = foot.face;
    stroke.dab(foot.point);
  };
  dab(points.front());
  for (size_t k = 1; k < points.size(); ++k) {
    const Vec3 a = points[k - 1], b = points[k];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    for (int m = 1; m <= n; ++m) dab(a + (b - a) * (static_cast<double>(m) / n));
  }
  const std::map<int, double> change = stroke.changed();
  if (!change.empty()) doc.push(new PaintWeightsCommand(&doc, newStrokeId(), change));
  return static_cast<int>(change.size());
}

}  // namespace wm
