#pragma once
// §4.2.4 painting W as document operations: the dabs of design/weight_brush.h
// pushed as PaintWeightsCommands, one undo step per stroke.

#include <vector>

#include "core/geometry.h"
#include "design/weight_brush.h"
#include "document/document.h"

namespace wm {

// One dab into the document (a PaintWeightsCommand, merged with the previous
// dab of the same stroke). Returns the number of vertices it changed.
int paintDab(Document& doc, int strokeId, const Vec3& centre, const WeightBrush& brush);
// Several dabs of one stroke in order (a mouse move's fill-in), applied in
// memory and pushed as one command merged into the stroke. Returns the
// vertices changed.
int paintDabs(Document& doc, int strokeId, const std::vector<Vec3>& centres, const WeightBrush& brush);

// The most dabs one stroke makes (a dab every radius/4 along it).
inline constexpr long long kMaxStrokeDabs = 100000;

// A whole stroke: dabs along the polyline through `points`, spaced a quarter
// of the radius apart, each centre projected onto the guide, as one undo
// step. Returns the vertices changed. Throws WireMeshError(Usage) before
// painting for a point farther than kFarFromGuide diagonals from the guide
// or a stroke of more than kMaxStrokeDabs dabs.
int paintStroke(Document& doc, const std::vector<Vec3>& points, const WeightBrush& brush);

}  // namespace wm
