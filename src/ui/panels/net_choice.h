#pragma once
// NetChoice: a combo box of the document's nets that keeps itself current
// (nets added, removed, renamed, a new document). Bound to the workbench's
// CurrentNet, it shows and sets that one net, so every dock acts on the same
// net; unbound it keeps its own choice where it can.

#include <QComboBox>

#include "document/document.h"
#include "ui/models/current_net.h"

namespace wm::ui {

class NetChoice : public QComboBox {
  Q_OBJECT
 public:
  NetChoice(Document* doc, QWidget* parent = nullptr);
  // From now on show and set `current` (owned elsewhere; outlives this).
  void bindTo(CurrentNet* current);

 signals:
  void refreshed();  // after the list was rebuilt

 private:
  void refresh();
  Document* doc_;
  CurrentNet* current_ = nullptr;
  bool refreshing_ = false;
};

}  // namespace wm::ui
