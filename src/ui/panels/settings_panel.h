#pragma once
// SettingsPanel: the design parameters (ℓ, γmax, shear-bound flag, w_fair,
// iterations) as editors. An edit pushes one SetSettingsCommand; undo and
// file loads update the editors through Document::settingsChanged.
//
// ℓ here is the design's: what the next integration lays out. A net keeps
// the ℓ it was made with (the CLI's `integrate --edge-length` makes one at
// another ℓ), and the optimizer holds that one, so the current net's ℓ is
// shown beside it and flagged when the two differ.

#include <QWidget>

class QCheckBox;
class QDoubleSpinBox;
class QSpinBox;
class QLabel;

namespace wm {
class Document;
}

namespace wm::ui {

class CurrentNet;

class SettingsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SettingsPanel(Document* doc, QWidget* parent = nullptr);

  QDoubleSpinBox* edgeLengthEditor() const { return edgeLength_; }
  QDoubleSpinBox* shearLimitEditor() const { return shearLimit_; }
  QDoubleSpinBox* relaxEditor() const { return relax_; }
  QLabel* netInfo() const { return netInfo_; }

  // Follows the workbench's current net (its ℓ and size in the "Current net" row).
  void bindTo(CurrentNet* current);

 public slots:
  void refresh();     // document → editors (and the net's row)
  void refreshNet();  // the current net's row

 private:
  void commit();   // editors → one command

  Document* doc_;
  QDoubleSpinBox* edgeLength_;
  QDoubleSpinBox* shearLimit_;
  QCheckBox* respectShear_;
  QDoubleSpinBox* fairness_;
  QSpinBox* iterations_;
  QDoubleSpinBox* relax_;
  QLabel* guideInfo_;
  QLabel* netInfo_;
  CurrentNet* current_ = nullptr;
};

}  // namespace wm::ui
