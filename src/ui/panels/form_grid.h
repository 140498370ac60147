#pragma once
// FormGrid: a two-column form (labels | fields) on a QGridLayout, for the
// panels whose fields include wrapped labels that change their text (a
// guide's path, a net's size and ℓ).
//
// Qt 6.4's QFormLayout keeps the row heights it laid out for such a label's
// earlier text when the panel keeps its size: in a dock's scroll area the
// label is then cut to the lines it had (the Properties dock showed two of
// the Guide row's five lines once a 38k-vertex femur project had opened).
// QGridLayout asks the label's height for its width again on every layout.
// A QFormLayout anywhere in a panel spoils its wrapped labels outside the
// form too (the Realizability dock's budget text, beside its form), so the
// docks' panels use this instead. Its labels wrap, so a long one takes
// another line rather than widening the dock (QFormLayout's WrapLongRows).

#include <QGridLayout>

class QLabel;

namespace wm::ui {

class FormGrid : public QGridLayout {
 public:
  explicit FormGrid(QWidget* parent = nullptr);

  // A row: `label` in the first column, `field` in the second, which takes
  // the width left; without a label the field spans both. A wrapped label as
  // the field has its row's label at the top, beside its first line.
  // Returns the row's label widget (nullptr when there is none).
  QLabel* addRow(const QString& label, QWidget* field);
  QLabel* addRow(const QString& label, QLayout* field);
  // A row whose label is a widget of its own (a button beside a button).
  void addRow(QWidget* label, QWidget* field);
  // Removes every row, deleting its widgets (as QFormLayout::removeRow).
  void clear();

 private:
  QLabel* addLabel(const QString& label, Qt::Alignment vertical);
  void keepRowsAtTheTop();
  int rows_ = 0;
};

}  // namespace wm::ui
