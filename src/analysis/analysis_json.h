#pragma once
// The analysis of one design as JSON: one versioned schema, written by
// `wiremesh-cli analyze --json` and by the report's analysis.json alike
// (docs/analysis.md, "The analysis schema"). Lengths are model units,
// curvatures radians, angles degrees where the key says "Deg".

#include <QJsonObject>
#include <string>

#include "analysis/design_analysis.h"

namespace wm {

inline constexpr int kAnalysisSchemaVersion = 2;

// What the numbers are about: written as the "design" block.
struct AnalysisMeta {
  std::string project;          // the project file as the user named it
  std::string netName;          // empty: no net
  int netIndex = -1;
  std::string guide;            // the guide's source name
  double edgeLength = 0;        // ℓ, in `unit`
  std::string unit = "mm";      // the guide's length unit: every length of the analysis is in it
  double shearLimit = 0;        // γmax, radians
  std::string softwareVersion;  // the writing program's version
  std::string generated;        // when (ISO 8601, UTC)
};

// The meta block of `state`'s net `net` (`project` as given; `generated` now).
AnalysisMeta analysisMeta(const DocumentState& state, int net, const std::string& project, const std::string& softwareVersion);

QJsonObject analysisJson(const AnalysisResult& r, const AnalysisMeta& meta);

}  // namespace wm
