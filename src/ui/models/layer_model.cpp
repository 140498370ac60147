#include "ui/models/layer_model.h"

#include "document/commands.h"

namespace wm::ui {

LayerModel::LayerModel(Document* doc, QObject* parent) : QAbstractItemModel(parent), doc_(doc) {
  connect(doc_, &Document::documentReset, this, &LayerModel::reset);
  connect(doc_, &Document::netsChanged, this, &LayerModel::reset);
  connect(doc_, &Document::curvesChanged, this, &LayerModel::reset);
  connect(doc_, &Document::guideChanged, this, &LayerModel::layerDataChanged);
  connect(doc_, &Document::weightsChanged, this, &LayerModel::layerDataChanged);
  connect(doc_, &Document::netChanged, this, &LayerModel::layerDataChanged);
  connect(doc_, &Document::layerVisibilityChanged, this, &LayerModel::layerDataChanged);
  connect(doc_, &Document::layerRenamed, this, &LayerModel::layerDataChanged);
}

void LayerModel::reset() {
  beginResetModel();
  endResetModel();
}

void LayerModel::layerDataChanged() {
  for (int g = 0; g < 3; ++g) {
    const QModelIndex gi = index(g, 0);
    emit dataChanged(gi, index(g, 1));
    const int n = rowCount(gi);
    if (n > 0) emit dataChanged(index(0, 0, gi), index(n - 1, 1, gi));
  }
}

QModelIndex LayerModel::index(int row, int column, const QModelIndex& parent) const {
  if (row < 0 || column < 0 || column >= 2) return {};
  if (!parent.isValid()) {
    if (row >= 3) return {};
    return createIndex(row, column, quintptr(row + 1));
  }
  if (isChild(parent.internalId()) || row >= rowCount(parent)) return {};
  const quintptr group = parent.internalId();
  return createIndex(row, column, (group << 24) | quintptr(row + 1));
}

QModelIndex LayerModel::parent(const QModelIndex& child) const {
  if (!child.isValid() || !isChild(child.internalId())) return {};
  const int g = groupOf(child.internalId());
  return createIndex(g, 0, quintptr(g + 1));
}

int LayerModel::rowCount(const QModelIndex& parent) const {
  if (!parent.isValid()) return 3;
  if (parent.column() != 0 || isChild(parent.internalId())) return 0;
  switch (groupOf(parent.internalId())) {
    case GuideGroup: return doc_->guide() ? 1 : 0;
    case CurvesGroup: return static_cast<int>(doc_->curves().size());
    case NetsGroup: return static_cast<int>(doc_->nets().size());
  }
  return 0;
}

int LayerModel::columnCount(const QModelIndex&) const { return 2; }

QModelIndex LayerModel::layerIndex(LayerKind kind, int i) const {
  switch (kind) {
    case LayerKind::Guide: return groupIndex(GuideGroup);
    case LayerKind::Weights: return index(0, 0, groupIndex(GuideGroup));
    case LayerKind::Curve: return index(i, 0, groupIndex(CurvesGroup));
    case LayerKind::Net: return index(i, 0, groupIndex(NetsGroup));
  }
  return {};
}

QVariant LayerModel::data(const QModelIndex& idx, int role) const {
  if (!idx.isValid()) return {};
  const quintptr id = idx.internalId();
  const int g = groupOf(id);
  const bool child = isChild(id);
  const int row = child ? childRow(id) : -1;

  if (role == LayerKindRole) {
    if (g == GuideGroup) return static_cast<int>(child ? LayerKind::Weights : LayerKind::Guide);
    if (!child) return {};
    return static_cast<int>(g == CurvesGroup ? LayerKind::Curve : LayerKind::Net);
  }
  if (role == LayerIndexRole) return child ? row : -1;

  const GuideSurface* guide = doc_->guide();
  if (role == Qt::DisplayRole || role == Qt::EditRole) {
    if (idx.column() == 0) {
      if (!child) {
        switch (g) {
          case GuideGroup: return tr("Guide");
          case CurvesGroup: return tr("Curves");
          case NetsGroup: return tr("Nets");
        }
      }
      if (g == GuideGroup) return tr("Weights");
      if (g == CurvesGroup) return QString::fromStdString(doc_->curves()[row].name);
      return QString::fromStdString(doc_->nets()[row].name);
    }
    if (role == Qt::EditRole) return {};
    if (!child) {
      if (g == GuideGroup)
        return guide ? tr("%1 faces, %2").arg(guide->faceCount()).arg(QString::fromStdString(guide->sourceName()))
                     : tr("none");
      if (g == CurvesGroup) return tr("%n curve(s)", nullptr, static_cast<int>(doc_->curves().size()));
      return tr("%n net(s)", nullptr, static_cast<int>(doc_->nets().size()));
    }
    if (g == GuideGroup) return guide && doc_->weights().isPainted() ? tr("painted") : tr("uniform (W = 1)");
    if (g == CurvesGroup) {
      const GuideCurve& c = doc_->curves()[row].curve;
      return tr("%1, %2 points%3").arg(curveKindName(c.kind)).arg(c.points.size()).arg(c.closed ? tr(", closed") : "");
    }
    const ChebyshevNet& n = doc_->nets()[row].net;
    return tr("%1, %2/%3 live cells, ℓ = %4")
        .arg(QString::fromStdString(netVertexCountText(n)))
        .arg(n.liveCellCount())
        .arg(n.cellCount())
        .arg(n.edgeLength());
  }
  if (role == Qt::CheckStateRole && idx.column() == 0) {
    if (g == GuideGroup && !child) return doc_->layerVisible(LayerKind::Guide) ? Qt::Checked : Qt::Unchecked;
    if (child && g == CurvesGroup) return doc_->curves()[row].visible ? Qt::Checked : Qt::Unchecked;
    if (child && g == NetsGroup) return doc_->nets()[row].visible ? Qt::Checked : Qt::Unchecked;
  }
  if (role == Qt::ToolTipRole && idx.column() == 0 && child && g == NetsGroup) {
    const ChebyshevNet& n = doc_->nets()[row].net;
    return tr("%1, %2 wire edges").arg(QString::fromStdString(netShapeText(n))).arg(n.wireEdges().size());
  }
  return {};
}

bool LayerModel::setData(const QModelIndex& idx, const QVariant& value, int role) {
  if (!idx.isValid() || idx.column() != 0) return false;
  const quintptr id = idx.internalId();
  const int g = groupOf(id);
  const bool child = isChild(id);
  if (role == Qt::CheckStateRole) {
    const bool on = value.toInt() == Qt::Checked;
    if (g == GuideGroup && !child) doc_->setLayerVisible(LayerKind::Guide, 0, on);
    else if (child && g == CurvesGroup) doc_->setLayerVisible(LayerKind::Curve, childRow(id), on);
    else if (child && g == NetsGroup) doc_->setLayerVisible(LayerKind::Net, childRow(id), on);
    else return false;
    return true;
  }
  if (role == Qt::EditRole && child && (g == CurvesGroup || g == NetsGroup)) {
    const std::string name = value.toString().trimmed().toStdString();
    if (name.empty()) return false;
    const LayerKind kind = g == CurvesGroup ? LayerKind::Curve : LayerKind::Net;
    const std::string& old = kind == LayerKind::Curve ? doc_->curves()[childRow(id)].name : doc_->nets()[childRow(id)].name;
    if (name == old) return false;
    doc_->push(new RenameLayerCommand(doc_, kind, childRow(id), name));
    return true;
  }
  return false;
}

Qt::ItemFlags LayerModel::flags(const QModelIndex& idx) const {
  if (!idx.isValid()) return Qt::NoItemFlags;
  Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
  if (idx.column() != 0) return f;
  const quintptr id = idx.internalId();
  const int g = groupOf(id);
  const bool child = isChild(id);
  if ((g == GuideGroup && !child) || (child && g != GuideGroup)) f |= Qt::ItemIsUserCheckable;
  if (child && g != GuideGroup) f |= Qt::ItemIsEditable;
  return f;
}

QVariant LayerModel::headerData(int section, Qt::Orientation o, int role) const {
  if (o != Qt::Horizontal || role != Qt::DisplayRole) return {};
  return section == 0 ? tr("Layer") : tr("Details");
}

}  // namespace wm::ui
