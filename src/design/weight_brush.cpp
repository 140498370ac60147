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
  BrushStroke stroke(guide, weights, b);
  stroke.dab(centre);
  return stroke.changed();
}

namespace {
// 21 bits per axis: a cell key is one 64-bit integer.
constexpr long long kCellsPerAxis = 1LL << 21;
unsigned long long cellKey(long long i, long long j, long long k) {
  return (static_cast<unsigned long long>(i) << 42) | (static_cast<unsigned long long>(j) << 21) |
         static_cast<unsigned long long>(k);
}
}  // namespace

BrushStroke::BrushStroke(const GuideSurface& guide, const GuideWeights& start, const WeightBrush& brush)
    : guide_(guide), start_(start), brush_(brush) {
  brush_.validate();
}

void BrushStroke::bucketVertices() {
  const BoundingBox& box = guide_.boundingBox();
  if (box.empty()) return;  // no vertex: no dab changes anything
  origin_ = box.min;
  // Cells of the radius, unless that would need more than 2²¹ per axis: then
  // larger cells (more vertices per visited cell, same answer).
  cell_ = std::max(brush_.radius, box.size().maxCoeff() / static_cast<double>(kCellsPerAxis - 2));
  buckets_.reserve(guide_.vertexCount());
  for (int v = 0; v < guide_.vertexCount(); ++v) {
    const Vec3 t = (guide_.position(v) - origin_) / cell_;
    buckets_.emplace_back(cellKey(static_cast<long long>(t.x()), static_cast<long long>(t.y()), static_cast<long long>(t.z())), v);
  }
  std::sort(buckets_.begin(), buckets_.end());
  bucketed_ = true;
}

double BrushStroke::weightNow(int v) const {
  const auto it = now_.find(v);
  return it != now_.end() ? it->second : start_.at(v);
}

template <class Visit>
void BrushStroke::forVerticesNear(const Vec3& centre, Visit&& visit) const {
  if (!bucketed_) {  // one dab: scanning is cheaper than sorting
    for (int v = 0; v < guide_.vertexCount(); ++v) visit(v);
    return;
  }
  if (buckets_.empty() || !centre.allFinite()) return;
  // The cells a ball of the radius can touch; a centre off the guide's box
  // clamps to cells that exist (their vertices are tested by distance anyway).
  const Vec3 lo = (centre - origin_) / cell_ - Vec3::Constant(brush_.radius / cell_);
  const Vec3 hi = (centre - origin_) / cell_ + Vec3::Constant(brush_.radius / cell_);
  long long a[3], b[3];
  for (int d = 0; d < 3; ++d) {
    if (hi[d] < 0 || lo[d] >= static_cast<double>(kCellsPerAxis)) return;  // the ball misses the guide's box
    a[d] = static_cast<long long>(std::max(0.0, std::floor(lo[d])));
    b[d] = static_cast<long long>(std::min(static_cast<double>(kCellsPerAxis - 1), std::floor(hi[d])));
  }
  for (long long i = a[0]; i <= b[0]; ++i)
    for (long long j = a[1]; j <= b[1]; ++j) {
      // Along k the keys of one (i, j) are contiguous: one range per column.
      auto it = std::lower_bound(buckets_.begin(), buckets_.end(), std::make_pair(cellKey(i, j, a[2]), -1));
      const unsigned long long last = cellKey(i, j, b[2]);
      for (; it != buckets_.end() && it->first <= last; ++it) visit(it->second);
    }
}

int BrushStroke::dab(const Vec3& centre) {
  if (++dabs_ == 2) bucketVertices();
  const GuideMesh& mesh = guide_.mesh();
  // Compute every new W from W before this dab (for smoothing, a Jacobi step:
  // the result does not depend on the vertex order), then apply.
  std::vector<std::pair<int, double>> next;
  forVerticesNear(centre, [&](int v) {
    const double f = brushFalloff((guide_.position(v) - centre).norm(), brush_.radius);
    if (f <= 0) return;
    const double w = weightNow(v);
    double nw = w;
    switch (brush_.mode) {
      case BrushMode::Add: nw = w + brush_.strength * f; break;
      case BrushMode::Subtract: nw = w - brush_.strength * f; break;
      case BrushMode::Smooth: {
        double sum = 0;
        int n = 0;
        for (auto vv = mesh.cvv_iter(mesh.vertex_handle(v)); vv.is_valid(); ++vv) {
          sum += weightNow(vv->idx());
          ++n;
        }
        if (n > 0) nw = w + brush_.strength * f * (sum / n - w);
        break;
      }
    }
    nw = std::clamp(nw, 0.0, brush_.maxWeight);
    if (nw != w) next.emplace_back(v, nw);
  });
  for (const auto& [v, w] : next) now_[v] = w;
  return static_cast<int>(next.size());
}

std::map<int, double> BrushStroke::changed() const {
  std::map<int, double> out;
  for (const auto& [v, w] : now_)
    if (w != start_.at(v)) out.emplace(v, w);
  return out;
}

int newStrokeId() {
  static std::atomic<int> next{1};
  return next++;
}

}  // namespace wm
