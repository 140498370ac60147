#pragma once
// The whole realizability analysis of one design (§3.1, §5, Fig. 10): the
// curvature budget, the Hazzidakis check of a parameter rectangle, the
// distributions and the Table 1 row, plus the guide's curvature density for
// a colour map. Thread-safe: it reads only the state it is given, so the
// workbench runs it off the UI thread and the CLI and reports call it as is.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analysis/curvature.h"
#include "analysis/curvature_budget.h"
#include "analysis/distributions.h"
#include "analysis/hazzidakis.h"
#include "document/document.h"
#include "solvers/backend/stationarity.h"

namespace wm {

// §4.2.4 Fig. 15: where the net passes through itself.
struct SelfIntersectionReport {
  std::vector<std::pair<int, int>> pairs;  // crossing cell pairs (cell indices)
  std::vector<Vec3> locations;             // one point of each pair's crossing
  std::vector<std::array<int, 4>> ij;      // the pair's parameter coordinates (i, j, i', j')
  int cells = 0;                           // distinct cells in a crossing
};

// What the analysis is asked beyond the net and the rectangle.
struct AnalysisExtras {
  std::vector<char> region;                  // per guide vertex: the user's region (empty: none)
  std::optional<std::pair<int, int>> scanFrom;  // largestRealizableRectangle around this cell
};

struct AnalysisResult {
  CurvatureBudget budget;
  std::optional<HazzidakisCheck> hazzidakis;
  std::string hazzidakisError;          // why there is no check (a missing cell, no net)
  std::optional<NetDistributions> distributions;
  std::optional<Table1Row> table1;
  std::optional<SelfIntersectionReport> selfIntersections;  // with a net
  int parametricOverlapCells = 0;       // live cells sharing their (i, j) with another (§4.2.3)
  // How near the net is to an optimum of the problem "optimize" would solve
  // with the design's settings (solvers/backend/stationarity.h): a Phase I
  // net or an edited one reads high, a converged one low. With a net; empty
  // with the reason in stationarityError when it cannot be measured.
  std::optional<Stationarity> stationarity;
  std::string stationarityError;
  std::vector<Vec3> unbalancedLocations;  // where stationarity->mostUnbalanced are, the largest first
  std::optional<ParamRect> scanned;     // the scan's answer, when asked and found
  bool scanAsked = false;
  std::vector<double> curvatureDensity;  // per guide vertex: K_v / (its third of the incident area)
};

// What the analysis computes from the guide, one net, the settings, the
// weights and the region alone, whatever rectangle or scan is asked: the
// budget, the distributions, Table 1, the self-intersections, the overlaps,
// the KKT residual, and the guide's curvature and vertex → cell assignment
// the Hazzidakis check reads. Kept between calls (the Analysis dock keeps
// one), so moving the check's rectangle does not measure the whole net
// again: 5.5 s for `analyze` of a 126k-vertex net, most of it these parts.
// One analysis at a time may use a cache.
struct NetAnalysisCache {
  bool valid = false;
  // The inputs it was made from (the net by value: a copy of what was
  // measured, so any edit to it, even one that keeps its size, misses).
  std::shared_ptr<const GuideSurface> guide;
  bool hasNet = false;
  ChebyshevNet net;
  std::vector<int> guardHeld;  // the net's optimizer record (NetLayer::guardHeld): the residual reads it
  DesignSettings settings;
  GuideWeights weights;
  std::vector<char> region;
  // What they gave.
  AnalysisResult netParts;
  VertexCurvature curvature;
  std::vector<int> nearest;
  int reused = 0;  // analyses that took these parts from here (for tests and benches)
};

// `net` < 0 or no nets: the guide's budget only; no `rect`: no Hazzidakis check.
// With `cache`, the net-wide parts come from it when its inputs are this
// call's, and are stored in it otherwise.
AnalysisResult analyzeDesign(const DocumentState& state, int net, const std::optional<ParamRect>& rect,
                             const AnalysisExtras& extras = {}, NetAnalysisCache* cache = nullptr);


}  // namespace wm
