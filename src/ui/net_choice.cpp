#include "ui/net_choice.h"

#include <algorithm>

namespace wm::ui {

NetChoice::NetChoice(Document* doc, QWidget* parent) : QComboBox(parent), doc_(doc) {
  connect(doc_, &Document::netsChanged, this, &NetChoice::refresh);
  connect(doc_, &Document::documentReset, this, &NetChoice::refresh);
  connect(doc_, &Document::layerRenamed, this, &NetChoice::refresh);
  refresh();
}

void NetChoice::refresh() {
  const int keep = currentIndex();
  clear();
  for (const NetLayer& n : doc_->nets()) addItem(QString::fromStdString(n.name));
  setCurrentIndex(std::clamp(keep, 0, count() - 1));
  emit refreshed();
}

}  // namespace wm::ui
