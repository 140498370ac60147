#pragma once
// GuideWeights: the closeness weights W the designer paints on the guide
// (§4.2.4: "The designer paints weights onto the guide surface to indicate
// where a close approximation is most important"), one per guide vertex,
// 1 where nothing was painted.
//
// A value of the design, held in DocumentState beside the guide rather than
// inside it, so the guide stays immutable once read. The values are shared
// and never edited in place: a stroke makes a new GuideWeights (withValues),
// so a worker that copied the design state before the stroke keeps reading
// the weights it started with, without locks.

#include <array>
#include <memory>
#include <vector>

#include "core/geometry.h"

namespace wm {

class GuideWeights {
 public:
  GuideWeights() = default;  // W = 1 everywhere, on any guide
  // Throws WireMeshError(Usage) unless there is one finite, non-negative
  // value per vertex.
  GuideWeights(std::vector<double> values, int vertexCount);

  // W at vertex v (1 where nothing was painted).
  double at(int v) const { return values_ ? (*values_)[v] : 1.0; }
  // W interpolated linearly across a triangle (its vertices, barycentric b).
  double at(const std::array<int, 3>& triangle, const Vec3& b) const {
    return b[0] * at(triangle[0]) + b[1] * at(triangle[1]) + b[2] * at(triangle[2]);
  }
  // One value per vertex of a guide with `vertexCount` vertices.
  std::vector<double> values(int vertexCount) const;
  // Whether these weights can belong to a guide of `vertexCount` vertices.
  bool fits(int vertexCount) const { return !values_ || static_cast<int>(values_->size()) == vertexCount; }
  // Whether any vertex differs from 1 (a project stores them only then).
  bool isPainted() const;
  // A copy with `values[k]` at `vertices[k]`, checked as the constructor checks.
  GuideWeights withValues(int vertexCount, const std::vector<int>& vertices, const std::vector<double>& values) const;

  // Equal when they give every vertex the same W.
  bool operator==(const GuideWeights& o) const;

 private:
  std::shared_ptr<const std::vector<double>> values_;  // null: W = 1
};

}  // namespace wm
