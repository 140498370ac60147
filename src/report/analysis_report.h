#pragma once
// The realizability report (issue 6): the analysis of one design as files
// for a report — plots as PNG and SVG and all of them in one multi-page PDF,
// a self-contained HTML page (figures and tables; it references only the
// files written beside it), and the data of every figure as CSV plus the
// whole analysis as JSON. Needs a QApplication, no display (offscreen).

#include <QString>
#include <QStringList>

#include "analysis/design_analysis.h"

class QChart;

namespace wm::ui {

// A bar chart of a histogram (one bar per bin). The caller owns it.
QChart* makeHistogramChart(const Histogram& h, const QString& title, const QString& unit);
// |∫K| measured (the guide, under the net, the net's own, the rectangle's
// 2π − Σα) beside the budgets 4γmax and 2π, in degrees. The caller owns it.
QChart* makeBudgetChart(const AnalysisResult& r);

struct ReportInfo {
  QString title;        // e.g. the project's file name
  QString netName;
};

// Writes the report into `dir` (created if needed, files replaced
// atomically) and returns the files written. Throws WireMeshError(Io) naming
// a file that cannot be written.
QStringList writeAnalysisReport(const AnalysisResult& r, const ReportInfo& info, const QString& dir, int width = 1200,
                                int height = 800);

}  // namespace wm::ui
