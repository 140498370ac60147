#include "ui/panels/form_grid.h"

#include <QLabel>

namespace wm::ui {

FormGrid::FormGrid(QWidget* parent) : QGridLayout(parent) { setColumnStretch(1, 1); }

// As QFormLayout's rows: the height a panel has beyond them goes below the
// last one, not between them.
void FormGrid::keepRowsAtTheTop() {
  setRowStretch(rows_ - 1, 0);
  setRowStretch(rows_, 1);
}

QLabel* FormGrid::addLabel(const QString& label, Qt::Alignment vertical) {
  if (label.isEmpty()) return nullptr;
  auto* l = new QLabel(label);
  l->setAlignment(Qt::AlignLeft | vertical);
  l->setWordWrap(true);
  addWidget(l, rows_, 0);
  return l;
}

QLabel* FormGrid::addRow(const QString& label, QWidget* field) {
  if (label.isEmpty()) {
    // Across both columns, as QFormLayout's addRow(field): a check box says
    // what it is, and the dock stays as narrow as its editors.
    addWidget(field, rows_++, 0, 1, 2);
    keepRowsAtTheTop();
    return nullptr;
  }
  auto* text = qobject_cast<QLabel*>(field);
  QLabel* l = addLabel(label, text && text->wordWrap() ? Qt::AlignTop : Qt::AlignVCenter);
  if (l) l->setBuddy(field);
  addWidget(field, rows_++, 1);
  keepRowsAtTheTop();
  return l;
}

QLabel* FormGrid::addRow(const QString& label, QLayout* field) {
  QLabel* l = addLabel(label, Qt::AlignVCenter);
  if (l) addLayout(field, rows_++, 1);
  else addLayout(field, rows_++, 0, 1, 2);
  keepRowsAtTheTop();
  return l;
}

void FormGrid::addRow(QWidget* label, QWidget* field) {
  addWidget(label, rows_, 0);
  addWidget(field, rows_++, 1);
  keepRowsAtTheTop();
}

void FormGrid::clear() {
  while (QLayoutItem* item = takeAt(0)) {
    if (QWidget* w = item->widget()) delete w;
    if (QLayout* l = item->layout())
      while (QLayoutItem* inner = l->takeAt(0)) {
        delete inner->widget();
        delete inner;
      }
    delete item;
  }
  for (int r = 0; r <= rows_; ++r) setRowStretch(r, 0);
  rows_ = 0;
}

}  // namespace wm::ui
