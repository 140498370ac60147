#pragma once
// NetSelectionModel: the one selection the Phase II tools act on, shared by
// the 3D view (picking) and the parameter-domain view (rubber band, clicks),
// so the two always show the same cells and boundary edge. View state: not
// on the undo stack, not saved.

#include <QObject>

#include "model/chebyshev_net.h"
#include "model/net_selection.h"

namespace wm::ui {

class NetSelectionModel : public QObject {
  Q_OBJECT
 public:
  using QObject::QObject;

  int net() const { return net_; }
  const NetSelection& selection() const { return selection_; }

  // Another net: the selection empties (its coordinates meant the old net).
  void setNet(int net) {
    if (net == net_) return;
    net_ = net;
    edgeLength_ = 0;
    selection_ = {};
    emit changed();
  }
  void setSelection(NetSelection s) {
    if (s == selection_) return;
    selection_ = std::move(s);
    emit changed();
  }
  void clear() { setSelection({}); }
  // After an edit of net `net` (now `now`): picked cell indices it no longer
  // has are dropped; a subdivision (ℓ changed, coordinates doubled) clears it.
  void netEdited(int net, const ChebyshevNet& now) {
    if (net != net_) return;
    if (now.edgeLength() != edgeLength_) {
      const bool first = edgeLength_ == 0;
      edgeLength_ = now.edgeLength();
      if (!first) return clear();
    }
    setSelection(selection_.restrictedTo(now));
  }

 signals:
  void changed();

 private:
  int net_ = -1;
  double edgeLength_ = 0;
  NetSelection selection_;
};

}  // namespace wm::ui
