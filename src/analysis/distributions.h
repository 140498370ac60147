#pragma once
// Distributions over a net (Fig. 10, columns 3–4; Table 1): shear angle and
// deviation from the guide per vertex as histograms with mean, max and
// percentiles; constraint statistics; and the design's Table 1 row.

#include <array>
#include <string>
#include <vector>

#include "analysis/curvature_budget.h"

namespace wm {

class GuideBvh;

struct Histogram {
  double lo = 0, hi = 0;           // the bins cover [lo, hi]
  std::vector<int> counts;         // equal-width bins; counts add up to `total`
  int total = 0;
  double mean = 0, min = 0, max = 0;
  // Percentiles 50, 90, 95, 99 (nearest rank).
  std::array<double, 4> percentiles{};
  static constexpr std::array<int, 4> kPercentiles = {50, 90, 95, 99};
  double binWidth() const { return counts.empty() ? 0 : (hi - lo) / static_cast<double>(counts.size()); }
};

// `bins` equal bins over [lo, hi] (over the data's own range when lo ≥ hi);
// values outside go to the end bins.
Histogram makeHistogram(const std::vector<double>& values, int bins, double lo = 0, double hi = 0);

struct NetDistributions {
  std::vector<double> shearDeg;      // per live vertex: mean |γ| over its live-cell corners (degrees)
  std::vector<double> deviation;     // per live vertex: exact distance to the guide (model units)
  Histogram shear, deviationHistogram;
  double maxEdgeError = 0, meanEdgeError = 0;  // relative to ℓ
  int cornersOverLimit = 0, corners = 0;       // |γ| > γmax
  double maxShearViolationDeg = 0;
};

// `bvh` may be null (no deviation then).
NetDistributions netDistributions(const ChebyshevNet& net, double shearLimit, const GuideBvh* bvh, int bins = 30);

// The paper's Table 1 row for a design.
struct Table1Row {
  int vertices = 0;          // live vertices
  double curvature = 0;      // K: the net's own sum of vertex angle defects
  double shearLimitDeg = 0;  // γmax
  double edgeLength = 0;     // ℓ
  int cells = 0;             // live cells
  // The flattened net's sheet: the parameter domain's extent in the
  // unsheared mesh (pitch ℓ), i.e. the rectangle of wire mesh to cut from.
  double sheetWidth = 0, sheetHeight = 0;
};
Table1Row table1Row(const ChebyshevNet& net, double shearLimit);

}  // namespace wm
