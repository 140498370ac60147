#pragma once
// NetChoice: a combo box of the document's nets that keeps itself current
// (nets added, removed, renamed, a new document), keeping the chosen index
// where it can. Panels that act on one net share it.

#include <QComboBox>

#include "document/document.h"

namespace wm::ui {

class NetChoice : public QComboBox {
  Q_OBJECT
 public:
  NetChoice(Document* doc, QWidget* parent = nullptr);

 signals:
  void refreshed();  // after the list was rebuilt

 private:
  void refresh();
  Document* doc_;
};

}  // namespace wm::ui
