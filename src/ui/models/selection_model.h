#pragma once
// NetSelectionModel: the one selection the Phase II tools act on, shared by
// the 3D view (picking) and the parameter-domain view (rubber band, clicks),
// so the two always show the same cells and boundary edge. View state: not
// on the undo stack, not saved.
//
// It follows the document itself: after an edit of its net, picked cell
// indices the net no longer has are dropped (a subdivision, which doubles the
// coordinates, clears it), and `changed` is emitted so every view redraws
// against the edited net. The selected edge's boundary run is computed once
// per change here, for all the views and the tools.

#include <QObject>

#include <optional>

#include "design/net_edits.h"
#include "design/net_selection.h"
#include "document/document.h"

namespace wm::ui {

class NetSelectionModel : public QObject {
  Q_OBJECT
 public:
  explicit NetSelectionModel(const Document* doc, QObject* parent = nullptr);

  int net() const { return net_; }
  const NetSelection& selection() const { return selection_; }
  // The boundary run through the selected edge (nothing without an edge, or
  // when the edge is no longer on the boundary).
  const std::optional<BoundaryRun>& run() const;

  // Another net: the selection empties (its coordinates meant the old net).
  void setNet(int net);
  void setSelection(NetSelection s);
  void clear() { setSelection({}); }

 signals:
  void changed();

 private:
  void netEdited(int net);

  const Document* doc_;
  int net_ = -1;
  double edgeLength_ = 0;  // ℓ of the net when the selection was made (a subdivision halves it)
  NetSelection selection_;
  mutable std::optional<std::optional<BoundaryRun>> run_;
};

}  // namespace wm::ui
