#include "ui/models/current_net.h"

#include <algorithm>

namespace wm::ui {

CurrentNet::CurrentNet(Document* doc, QObject* parent) : QObject(parent), doc_(doc) {
  connect(doc_, &Document::netsChanged, this, [this] { follow(false); });
  connect(doc_, &Document::documentReset, this, [this] { follow(true); });
  follow(true);
}

void CurrentNet::setIndex(int index) {
  const int n = static_cast<int>(doc_->nets().size());
  index = n == 0 ? -1 : std::clamp(index, 0, n - 1);
  if (index == index_) return;
  index_ = index;
  emit changed(index_);
}

void CurrentNet::follow(bool reset) {
  const int n = static_cast<int>(doc_->nets().size());
  const int previous = count_;
  count_ = n;
  if (reset) index_ = -2;  // forces the signal: the index may be the same number, the net is not
  // A net was added: the newest (the last) is the one the user works on now.
  setIndex(!reset && n > previous ? n - 1 : std::max(index_, 0));
}

}  // namespace wm::ui
