#pragma once
// Convergence plots of a solver comparison (Qt Charts), for the "Compare
// backends" panel and for report files. Rendering needs a QApplication but no
// display: with QT_QPA_PLATFORM=offscreen it runs headless (wiremesh-cli
// compare sets that itself).

#include <QString>

#include "analysis/solver_comparison.h"

class QChart;

namespace wm::ui {

enum class ConvergenceMetric { EdgeError, ShearViolation, MeanDeviation, Objective };
enum class ConvergenceAxis { Iteration, WallTime };

// One metric for every backend against iteration or wall time, log scale.
// Values at or below zero (a met shear limit) are drawn at the axis floor.
// The caller owns the chart.
QChart* makeConvergenceChart(const SolverComparison& c, ConvergenceMetric metric, ConvergenceAxis axis);

// Writes convergence_by_iteration.{png,svg} and convergence_by_time.{png,svg}
// into `dir`: each a 2 × 2 figure of the four metrics, both backends on every
// plot. Returns the files written. Throws WireMeshError(Io) naming the file.
QStringList writeComparisonPlots(const SolverComparison& c, const QString& dir, int width = 1600, int height = 1200);

}  // namespace wm::ui
