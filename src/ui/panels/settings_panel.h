#pragma once
// SettingsPanel: the design parameters (ℓ, γmax, shear-bound flag, w_fair,
// iterations) as editors. An edit pushes one SetSettingsCommand; undo and
// file loads update the editors through Document::settingsChanged.

#include <QWidget>

class QCheckBox;
class QDoubleSpinBox;
class QSpinBox;
class QLabel;

namespace wm {
class Document;
}

namespace wm::ui {

class SettingsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SettingsPanel(Document* doc, QWidget* parent = nullptr);

  QDoubleSpinBox* edgeLengthEditor() const { return edgeLength_; }
  QDoubleSpinBox* shearLimitEditor() const { return shearLimit_; }
  QDoubleSpinBox* relaxEditor() const { return relax_; }

 public slots:
  void refresh();  // document → editors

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
};

}  // namespace wm::ui
