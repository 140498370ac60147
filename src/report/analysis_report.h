#pragma once
// The realizability report (issue 6, issue 15): the analysis of one design as
// files for a report — plots as PNG and SVG; report.pdf, a document (a title
// block with the design's metadata, the tables, a picture of the net on the
// guide, the flattened pattern, then the figures); a self-contained HTML page
// (it references only the files written beside it); the data of every figure
// as CSV and the whole analysis as analysis.json in the schema `analyze
// --json` writes (analysis/analysis_json.h). Needs a QApplication, no display
// (offscreen).

#include <QColor>
#include <QImage>
#include <QSize>
#include <QString>
#include <QStringList>
#include <vector>

#include "analysis/analysis_json.h"
#include "analysis/design_analysis.h"

class QChart;

namespace wm::ui {

// A tick step of 1, 2 or 5 × 10ᵏ giving about `targetTicks` ticks over `span`.
double niceTickStep(double span, int targetTicks = 6);

// A vertical line on a histogram (γmax on the shear histogram), in the legend.
struct ChartMarker {
  double x = 0;
  QString label;
  QColor colour;
};

// A histogram on a numeric x axis with nice ticks; `unit` titles the x axis;
// the axis spans at least `minSpan`. The caller owns it.
QChart* makeHistogramChart(const Histogram& h, const QString& title, const QString& unit,
                           const std::vector<ChartMarker>& markers = {}, double minSpan = 0);
// |∫K| of the guide (whole, under the net), what the net covers, the
// selected block and Eq. 2's dual rectangle, beside the budgets 4γmax and 2π,
// in degrees. The axis stops at twice 2π; a larger value (the paper's
// vertex-defect K on a fine net) is written in its label instead of
// squashing the others. The caller owns it.
QChart* makeBudgetChart(const AnalysisResult& r);

// For a small view (the Realizability dock): no legend (the title says what
// a marker is), about three ticks on each numeric axis.
void makeCompact(QChart* chart);

// The chart's texts that Qt Charts elided ("…") or that leave the chart when
// laid out at `size` — empty for a report-ready figure (tests).
QStringList clippedChartTexts(QChart* chart, QSize size);

// The report's two pictures: the net on its guide and the shaded pattern.
// QImage only, so any thread may make them (the workbench renders them off
// the UI thread, then writes the report there: Qt Charts wants the GUI thread).
struct ReportPictures {
  QImage net, pattern;  // null when there is no net with live cells
};
ReportPictures renderReportPictures(const DocumentState& state, int net, double shearLimit, const std::string& netName);

// Writes the report into `dir` (created if needed, files replaced
// atomically) and returns the files written. `state` and `net` give the
// picture and the pattern (net < 0: none), rendered here unless `pictures`
// is given. Throws WireMeshError(Io) naming a file that cannot be written.
QStringList writeAnalysisReport(const AnalysisResult& r, const AnalysisMeta& meta, const DocumentState& state, int net,
                                const QString& dir, int width = 1200, int height = 800, const ReportPictures* pictures = nullptr);

}  // namespace wm::ui
