#pragma once
// ParamDomainView: the net's parameter domain drawn flat (the flattened net
// of Fig. 10, column 1): one square per cell at its (i, j), coloured by the
// cell's mean |γ| (blue → yellow at γmax, red beyond), deleted cells as grey
// outlines, cells that share their (i, j) with another (parametric overlap,
// §4.2.3) crossed in red. A rubber band selects an axis-aligned rectangle of
// cells (snapped to whole cells), which the Hazzidakis check uses; the dual
// rectangle Eq. 2 measures is drawn dashed inside it.
//
// It also edits the tools' shared selection (NetSelectionModel): a drag
// selects the rectangle's cells (Ctrl adds them), a click one cell (Ctrl
// toggles it), Shift+click the boundary edge under the cursor. Selected cells
// are drawn yellow, the selected edge's boundary run orange, as in 3D.
// A cylinder's sides where it closes on itself (closingSides) are magenta,
// on both edges of the cut.

#include <QColor>
#include <QWidget>

#include <optional>
#include <vector>

#include "analysis/hazzidakis.h"
#include "design/net_edits.h"
#include "document/document.h"
#include "fabrication/flat_pattern.h"

namespace wm::ui {

class NetSelectionModel;

// The colour of a cylinder's closing sides in the view (tests read it).
inline const QColor kClosingSeamColour{200, 0, 160};

class ParamDomainView : public QWidget {
  Q_OBJECT
 public:
  explicit ParamDomainView(Document* doc, QWidget* parent = nullptr);

  void setNet(int index);
  int net() const { return net_; }
  void setSelection(const std::optional<ParamRect>& r);
  const std::optional<ParamRect>& selection() const { return selection_; }
  void setSelectionModel(NetSelectionModel* model);
  // Widget position of parameter point (i, j) (a vertex of the grid).
  QPointF paramPoint(double i, double j) const;
  // Widget position of the centre of cell (i, j) (for tests and tooltips).
  QPointF cellCentre(int i, int j) const;
  QSize sizeHint() const override { return {320, 240}; }

 signals:
  void rectangleSelected(const wm::ParamRect& r);

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;

 private:
  struct Frame {
    double scale = 1, x0 = 0, y0 = 0;  // widget = (i − iMin)·scale + x0, y flipped
    int iMin = 0, jMin = 0, iMax = 0, jMax = 0;
    bool valid = false;
  };
  Frame frame() const;
  std::pair<int, int> cellAt(const QPointF& p) const;

  Document* doc_;
  int net_ = 0;
  std::optional<ParamRect> selection_;
  std::optional<QPointF> dragFrom_;
  NetSelectionModel* tools_ = nullptr;
  QPointF dragTo_;
  std::optional<std::vector<ClosingSide>> seams_;  // the shown cylinder's closingSides, until the net changes
};

}  // namespace wm::ui
