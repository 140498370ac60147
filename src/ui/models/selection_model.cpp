#include "ui/models/selection_model.h"

namespace wm::ui {

NetSelectionModel::NetSelectionModel(const Document* doc, QObject* parent) : QObject(parent), doc_(doc) {
  connect(doc_, &Document::netChanged, this, &NetSelectionModel::netEdited);
  // Nets added or removed, a new document: indices may mean other cells now.
  for (auto signal : {&Document::netsChanged, &Document::documentReset})
    connect(doc_, signal, this, [this] { netEdited(net_); });
}

const std::optional<BoundaryRun>& NetSelectionModel::run() const {
  if (!run_) {
    run_.emplace();
    const auto& e = selection_.edge;
    if (e && net_ >= 0 && net_ < static_cast<int>(doc_->nets().size()))
      *run_ = boundaryRunAt(doc_->nets()[net_].net, e->direction, e->i, e->j);
  }
  return *run_;
}

void NetSelectionModel::setNet(int net) {
  if (net == net_) return;
  net_ = net;
  edgeLength_ = net >= 0 && net < static_cast<int>(doc_->nets().size()) ? doc_->nets()[net].net.edgeLength() : 0;
  selection_ = {};
  run_.reset();
  emit changed();
}

void NetSelectionModel::setSelection(NetSelection s) {
  if (s == selection_) return;
  selection_ = std::move(s);
  run_.reset();
  emit changed();
}

void NetSelectionModel::netEdited(int net) {
  if (net != net_) return;
  run_.reset();
  if (net_ < 0 || net_ >= static_cast<int>(doc_->nets().size())) {
    selection_ = {};
  } else {
    const ChebyshevNet& now = doc_->nets()[net_].net;
    if (now.edgeLength() != edgeLength_) {
      edgeLength_ = now.edgeLength();
      selection_ = {};
    } else {
      selection_ = selection_.restrictedTo(now);
    }
  }
  emit changed();  // the net changed under the selection: views redraw it
}

}  // namespace wm::ui
