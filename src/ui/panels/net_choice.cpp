#include "ui/panels/net_choice.h"

#include <algorithm>

namespace wm::ui {

NetChoice::NetChoice(Document* doc, QWidget* parent) : QComboBox(parent), doc_(doc) {
  connect(doc_, &Document::netsChanged, this, &NetChoice::refresh);
  connect(doc_, &Document::documentReset, this, &NetChoice::refresh);
  connect(doc_, &Document::layerRenamed, this, &NetChoice::refresh);
  refresh();
}

void NetChoice::bindTo(CurrentNet* current) {
  current_ = current;
  connect(current_, &CurrentNet::changed, this, [this](int index) {
    if (index < count()) setCurrentIndex(index);  // else the list is about to be rebuilt
  });
  connect(this, &QComboBox::currentIndexChanged, current_, [this](int index) {
    if (!refreshing_ && index >= 0) current_->setIndex(index);
  });
  refresh();
}

void NetChoice::refresh() {
  const int keep = current_ ? current_->index() : currentIndex();
  refreshing_ = true;
  clear();
  for (const NetLayer& n : doc_->nets()) addItem(QString::fromStdString(n.name));
  if (count() > 0) setCurrentIndex(std::clamp(keep, 0, count() - 1));  // clamp needs a non-empty range
  refreshing_ = false;
  emit refreshed();
}

}  // namespace wm::ui
