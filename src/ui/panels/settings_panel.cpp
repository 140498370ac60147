#include "ui/panels/settings_panel.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>

#include <algorithm>
#include <cmath>

#include "document/commands.h"
#include "ui/models/current_net.h"
#include "ui/panels/form_grid.h"
#include "ui/panels/length_spin_box.h"

namespace wm::ui {

SettingsPanel::SettingsPanel(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto* form = new FormGrid(this);
  edgeLength_ = new LengthSpinBox(this);
  edgeLength_->setRange(1e-4, 1e6);
  edgeLength_->setToolTip(tr("ℓ: the length of every wire segment (model units)"));
  shearLimit_ = new QDoubleSpinBox(this);
  shearLimit_->setDecimals(2);
  shearLimit_->setRange(0.5, 89.5);
  shearLimit_->setSuffix(QStringLiteral("°"));
  shearLimit_->setToolTip(tr("γmax: largest allowed deviation of a cell angle from 90° (§3.2)"));
  respectShear_ = new QCheckBox(tr("stop integration at γmax"), this);
  fairness_ = new QDoubleSpinBox(this);
  fairness_->setDecimals(4);
  fairness_->setRange(0, 1e6);
  fairness_->setToolTip(tr("w_fair: weight of the fairness term against closeness (§4.2.4)"));
  iterations_ = new QSpinBox(this);
  iterations_->setRange(0, 1000000);
  relax_ = new QDoubleSpinBox(this);
  relax_->setObjectName("relaxEditor");
  relax_->setDecimals(1);
  relax_->setRange(0, 100);
  relax_->setSuffix(QStringLiteral(" %"));
  relax_->setToolTip(tr("How far beyond γmax the relaxed reflection and translation tools may go (§4.2.1)"));
  guideInfo_ = new QLabel(this);
  guideInfo_->setWordWrap(true);
  netInfo_ = new QLabel(this);
  netInfo_->setObjectName("propertiesNetInfo");
  netInfo_->setWordWrap(true);
  form->addRow(tr("Edge length ℓ"), edgeLength_);
  form->addRow(tr("Current net"), netInfo_);  // right under ℓ: where the two can differ, they are read together
  form->addRow(tr("Shear limit γmax"), shearLimit_);
  form->addRow(QString(), respectShear_);
  form->addRow(tr("Fairness w_fair"), fairness_);
  form->addRow(tr("Iterations"), iterations_);
  form->addRow(tr("Relaxed tools: γmax +"), relax_);
  form->addRow(tr("Guide"), guideInfo_);

  connect(edgeLength_, &QDoubleSpinBox::editingFinished, this, &SettingsPanel::commit);
  connect(shearLimit_, &QDoubleSpinBox::editingFinished, this, &SettingsPanel::commit);
  connect(fairness_, &QDoubleSpinBox::editingFinished, this, &SettingsPanel::commit);
  connect(iterations_, &QSpinBox::editingFinished, this, &SettingsPanel::commit);
  connect(relax_, &QDoubleSpinBox::editingFinished, this, &SettingsPanel::commit);
  connect(respectShear_, &QCheckBox::toggled, this, &SettingsPanel::commit);
  connect(doc_, &Document::settingsChanged, this, &SettingsPanel::refresh);
  connect(doc_, &Document::guideChanged, this, &SettingsPanel::refresh);
  // The net's row alone follows the nets: an editor being typed in is not
  // reset by a net that changes meanwhile (a background tool finishing).
  connect(doc_, &Document::netsChanged, this, &SettingsPanel::refreshNet);
  connect(doc_, &Document::netChanged, this, &SettingsPanel::refreshNet);
  refresh();
}

void SettingsPanel::bindTo(CurrentNet* current) {
  current_ = current;
  connect(current, &CurrentNet::changed, this, &SettingsPanel::refreshNet);
  refreshNet();
}

namespace {
// The unit every length here is in: the guide's (mm before there is one).
QString guideUnit(const Document& doc) {
  return doc.guide() ? QString::fromStdString(doc.guide()->unit()) : QStringLiteral("mm");
}
}  // namespace

void SettingsPanel::refresh() {
  const DesignSettings& s = doc_->settings();
  const QSignalBlocker b1(edgeLength_), b2(shearLimit_), b3(respectShear_), b4(fairness_), b5(iterations_), b6(relax_);
  edgeLength_->setValue(s.edgeLength);
  shearLimit_->setValue(s.shearLimit * 180.0 / kPi);
  respectShear_->setChecked(s.respectShearLimit);
  fairness_->setValue(s.fairnessWeight);
  iterations_->setValue(s.iterations);
  relax_->setValue(100 * s.relaxFraction);
  const GuideSurface* g = doc_->guide();
  const QString unit = guideUnit(*doc_);
  edgeLength_->setSuffix(" " + unit);
  // The suffix and the tooltip say the same unit: the guide's (from its
  // file, the user's answer on import, or Edit › Convert units).
  edgeLength_->setToolTip(tr("ℓ: the length of every wire segment, in the guide's unit (%1)").arg(unit));
  // O(faces), a few ms at 160k: this runs on a settings change, not per frame.
  const int pieces = g ? g->componentCount() : 1;
  guideInfo_->setText(g ? tr("%1\n%2 vertices, %3 faces, diagonal %4 %5")
                                  .arg(QString::fromStdString(g->sourceName()))
                                  .arg(g->vertexCount())
                                  .arg(g->faceCount())
                                  .arg(g->boundingBox().diagonal(), 0, 'g', 5)
                                  .arg(unit) +
                              (pieces > 1 ? tr("\nin %1 pieces (not connected)").arg(pieces) : QString())
                        : tr("none"));
  refreshNet();
}

void SettingsPanel::refreshNet() {
  const DesignSettings& s = doc_->settings();
  const QString unit = guideUnit(*doc_);
  const int index = current_ ? current_->index() : (doc_->nets().empty() ? -1 : 0);
  if (index < 0 || index >= static_cast<int>(doc_->nets().size())) {
    netInfo_->setText(tr("none"));
    netInfo_->setToolTip(QString());
    return;
  }
  const NetLayer& layer = doc_->nets()[index];
  const double ell = layer.net.edgeLength();
  QString text = tr("%1: ℓ = %2 %3, %4")
                     .arg(QString::fromStdString(layer.name))
                     .arg(ell, 0, 'g', 4)
                     .arg(unit)
                     .arg(QString::fromStdString(netVertexCountText(layer.net)));
  const bool differs = std::abs(ell - s.edgeLength) > 1e-9 * std::max(ell, s.edgeLength);
  if (differs) text += tr("\n(not the ℓ above: the optimizer keeps the net's; new nets get the one above)");
  netInfo_->setText(text);
  netInfo_->setToolTip(tr("The edge length every wire segment of this net has (it was laid out with it)"));
}

void SettingsPanel::commit() {
  DesignSettings s = doc_->settings();
  // Spin boxes round to their decimals: keep the stored value unless the user
  // really changed it, so focus changes never push a phantom command.
  if (std::abs(edgeLength_->value() - s.edgeLength) > 0.5e-8) s.edgeLength = edgeLength_->value();
  if (std::abs(shearLimit_->value() - s.shearLimit * 180.0 / kPi) > 0.5e-2) s.shearLimit = shearLimit_->value() * kPi / 180.0;
  s.respectShearLimit = respectShear_->isChecked();
  if (std::abs(fairness_->value() - s.fairnessWeight) > 0.5e-4) s.fairnessWeight = fairness_->value();
  s.iterations = iterations_->value();
  if (std::abs(relax_->value() - 100 * s.relaxFraction) > 0.05) s.relaxFraction = relax_->value() / 100;
  if (s == doc_->settings()) return;
  doc_->push(new SetSettingsCommand(doc_, s));
}

}  // namespace wm::ui
