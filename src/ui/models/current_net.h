#pragma once
// CurrentNet: the one "net the user is working on" of the workbench. The
// Optimizer, Compare and Realizability docks show and set it (their NetChoice
// combos are bound to it), the Phase II selection follows it, and a net that
// is added — integrated, loaded, pasted by undo — becomes current, as the
// newest object does in a CAD application.

#include <QObject>

#include "document/document.h"

namespace wm::ui {

class CurrentNet : public QObject {
  Q_OBJECT
 public:
  explicit CurrentNet(Document* doc, QObject* parent = nullptr);

  int index() const { return index_; }  // −1: the design has no net
  void setIndex(int index);             // clamped to the nets there are

 signals:
  void changed(int index);

 private:
  void follow(bool reset);
  Document* doc_;
  int index_ = -1;
  int count_ = 0;
};

}  // namespace wm::ui
