#pragma once
// LayerModel: the document's layers as a Qt item model (model/view, not
// copies in widgets). Tree:
//   Guide            (checkable: visibility)
//     Weights        (painted or uniform)
//   Curves
//     <curve k>      (checkable, editable name)
//   Nets
//     <net k>        (checkable, editable name)
// Column 0 is the name, column 1 a one-line summary. Checking changes view
// state on the document; renaming pushes a RenameLayerCommand.

#include <QAbstractItemModel>

#include "document/document.h"

namespace wm::ui {

class LayerModel : public QAbstractItemModel {
  Q_OBJECT
 public:
  enum Group { GuideGroup = 0, CurvesGroup = 1, NetsGroup = 2 };
  enum Roles { LayerKindRole = Qt::UserRole + 1, LayerIndexRole };

  explicit LayerModel(Document* doc, QObject* parent = nullptr);

  QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
  QModelIndex parent(const QModelIndex& child) const override;
  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;

  // The group row for a kind, and the row of a layer.
  QModelIndex groupIndex(Group g) const { return index(g, 0); }
  QModelIndex layerIndex(LayerKind kind, int i) const;

 private:
  // Internal ids: top-level rows carry group+1; children (group+1) << 24 | (row+1).
  static int groupOf(quintptr id) { return static_cast<int>(id >= (1u << 24) ? (id >> 24) - 1 : id - 1); }
  static bool isChild(quintptr id) { return id >= (1u << 24); }
  static int childRow(quintptr id) { return static_cast<int>((id & 0xffffff) - 1); }
  void reset();
  void layerDataChanged();

  Document* doc_;
};

}  // namespace wm::ui
