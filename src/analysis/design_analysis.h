#pragma once
// The whole realizability analysis of one design (§3.1, §5, Fig. 10): the
// curvature budget, the Hazzidakis check of a parameter rectangle, the
// distributions and the Table 1 row, plus the guide's curvature density for
// a colour map. Thread-safe: it reads only the state it is given, so the
// workbench runs it off the UI thread and the CLI and reports call it as is.

#include <optional>
#include <string>
#include <vector>

#include "analysis/curvature_budget.h"
#include "analysis/distributions.h"
#include "analysis/hazzidakis.h"
#include "document/document.h"

namespace wm {

struct AnalysisResult {
  CurvatureBudget budget;
  std::optional<HazzidakisCheck> hazzidakis;
  std::string hazzidakisError;          // why there is no check (a missing cell, no net)
  std::optional<NetDistributions> distributions;
  std::optional<Table1Row> table1;
  std::vector<double> curvatureDensity;  // per guide vertex: K_v / (its third of the incident area)
};

// `net` < 0 or no nets: the guide's budget only; no `rect`: no Hazzidakis check.
AnalysisResult analyzeDesign(const DocumentState& state, int net, const std::optional<ParamRect>& rect);


}  // namespace wm
