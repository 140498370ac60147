#include "document/commands.h"

#include <QStringList>

#include "core/format.h"
#include "core/error.h"

namespace wm {

SetGuideCommand::SetGuideCommand(Document* doc, std::shared_ptr<GuideSurface> guide, GuideSource source)
    : doc_(doc), guide_(std::move(guide)), source_(std::move(source)) {
  const std::string name = guide_ ? guide_->sourceName() : std::string("none");
  setText(QStringLiteral("Set the guide to “%1”").arg(QString::fromStdString(name)));
}

AddNetCommand::AddNetCommand(Document* doc, NetLayer layer, int index)
    : doc_(doc), layer_(std::move(layer)), index_(index < 0 ? static_cast<int>(doc->nets().size()) : index) {
  if (index_ > static_cast<int>(doc->nets().size()))
    throw WireMeshError(ErrorKind::Usage, "add net: position " + std::to_string(index_) + " is past the end");
  setText(QStringLiteral("Add the net “%1”").arg(QString::fromStdString(layer_.name)));
}

void AddNetCommand::redo() { doc_->insertNet(index_, std::move(layer_)); }
void AddNetCommand::undo() { layer_ = doc_->takeNet(index_); }

RemoveNetCommand::RemoveNetCommand(Document* doc, int index) : doc_(doc), index_(index) {
  if (index < 0 || index >= static_cast<int>(doc->nets().size()))
    throw WireMeshError(ErrorKind::Usage, "remove net: there is no net " + std::to_string(index));
  setText(QStringLiteral("Remove the net “%1”").arg(QString::fromStdString(doc->nets()[index].name)));
}

ReplaceStateCommand::ReplaceStateCommand(Document* doc, DocumentState state, const QString& text)
    : QUndoCommand(text), doc_(doc), state_(std::move(state)) {
  if (state_.guide && !state_.weights.fits(state_.guide->vertexCount()))
    throw WireMeshError(ErrorKind::Usage, "the painted weights do not belong to this guide (a different vertex count)");
}

ReplaceNetCommand::ReplaceNetCommand(Document* doc, int index, ChebyshevNet net, const QString& text,
                                     std::vector<int> guardHeld)
    : doc_(doc), index_(index), net_(std::move(net)), guardHeld_(std::move(guardHeld)) {
  if (index < 0 || index >= static_cast<int>(doc->nets().size()))
    throw WireMeshError(ErrorKind::Usage, "edit net: there is no net " + std::to_string(index));
  setText(text);
}

AddCurveCommand::AddCurveCommand(Document* doc, CurveLayer layer, int index)
    : doc_(doc), layer_(std::move(layer)), index_(index < 0 ? static_cast<int>(doc->curves().size()) : index) {
  if (index_ > static_cast<int>(doc->curves().size()))
    throw WireMeshError(ErrorKind::Usage, "add curve: position " + std::to_string(index_) + " is past the end");
  // Recipes and the integrate operation name curves: two of one name would be ambiguous.
  for (const CurveLayer& c : doc->curves())
    if (c.name == layer_.name)
      throw WireMeshError(ErrorKind::Usage, "add curve: a curve named '" + c.name + "' exists already; choose another name");
  setText(QStringLiteral("Add the curve “%1”").arg(QString::fromStdString(layer_.name)));
}

void AddCurveCommand::redo() { doc_->insertCurve(index_, std::move(layer_)); }
void AddCurveCommand::undo() { layer_ = doc_->takeCurve(index_); }

RemoveCurveCommand::RemoveCurveCommand(Document* doc, int index) : doc_(doc), index_(index) {
  if (index < 0 || index >= static_cast<int>(doc->curves().size()))
    throw WireMeshError(ErrorKind::Usage, "remove curve: there is no curve " + std::to_string(index));
  setText(QStringLiteral("Remove the curve “%1”").arg(QString::fromStdString(doc->curves()[index].name)));
}

PaintWeightsCommand::PaintWeightsCommand(Document* doc, int strokeId, const std::map<int, double>& newWeights)
    : doc_(doc), strokeId_(strokeId) {
  const GuideSurface* g = doc->guide();
  if (!g) throw WireMeshError(ErrorKind::Usage, "paint weights: there is no guide surface");
  for (const auto& [v, w] : newWeights) {
    if (v < 0 || v >= g->vertexCount())
      throw WireMeshError(ErrorKind::Usage, "paint weights: vertex " + std::to_string(v) + " is not on the guide");
    if (!std::isfinite(w) || w < 0)
      throw WireMeshError(ErrorKind::Usage, "paint weights: weights must be finite and non-negative");
    change_[v] = {doc->weights().at(v), w};
  }
  setText(QStringLiteral("Paint closeness weights W"));
}

void PaintWeightsCommand::redo() {
  std::vector<int> vs;
  std::vector<double> ws;
  for (const auto& [v, ow] : change_) {
    vs.push_back(v);
    ws.push_back(ow.second);
  }
  doc_->setGuideWeights(vs, ws);
}

void PaintWeightsCommand::undo() {
  std::vector<int> vs;
  std::vector<double> ws;
  for (const auto& [v, ow] : change_) {
    vs.push_back(v);
    ws.push_back(ow.first);
  }
  doc_->setGuideWeights(vs, ws);
}

bool PaintWeightsCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = dynamic_cast<const PaintWeightsCommand*>(other);
  if (!o || o->strokeId_ != strokeId_) return false;
  for (const auto& [v, ow] : o->change_) {
    auto it = change_.find(v);
    if (it == change_.end())
      change_[v] = ow;  // first touched by the later dab
    else
      it->second.second = ow.second;  // keep our "before", take its "after"
  }
  return true;
}

SetSettingsCommand::SetSettingsCommand(Document* doc, DesignSettings settings)
    : doc_(doc), settings_(settings) {
  settings_.validate();
  // An ℓ longer than the whole guide makes no cell: say so now, not as
  // "made no cells" at the next integration.
  if (const GuideSurface* g = doc->guide();
      g && settings_.edgeLength != doc->settings().edgeLength && settings_.edgeLength > g->boundingBox().diagonal())
    throw WireMeshError(ErrorKind::Usage, "settings: edge length ℓ = " + numberText(settings_.edgeLength) +
                                              " is longer than the guide's diagonal (" +
                                              numberText(g->boundingBox().diagonal()) + "): no cell would fit");
  // Say what changed, as a sentence: "Set γmax 45° → 40°, w_fair 0.1 → 0.2".
  const DesignSettings& was = doc->settings();
  QStringList parts;
  auto deg = [](double rad) { return QString::number(rad * 180 / kPi, 'g', 4) + "°"; };
  auto num = [](double v) { return QString::number(v, 'g', 6); };
  if (settings_.edgeLength != was.edgeLength) parts << QStringLiteral("ℓ %1 → %2").arg(num(was.edgeLength), num(settings_.edgeLength));
  if (settings_.shearLimit != was.shearLimit) parts << QStringLiteral("γmax %1 → %2").arg(deg(was.shearLimit), deg(settings_.shearLimit));
  if (settings_.fairnessWeight != was.fairnessWeight)
    parts << QStringLiteral("w_fair %1 → %2").arg(num(was.fairnessWeight), num(settings_.fairnessWeight));
  if (settings_.iterations != was.iterations) parts << QStringLiteral("iterations %1 → %2").arg(was.iterations).arg(settings_.iterations);
  if (settings_.respectShearLimit != was.respectShearLimit)
    parts << (settings_.respectShearLimit ? QStringLiteral("integration stops at γmax") : QStringLiteral("integration passes γmax"));
  if (settings_.relaxFraction != was.relaxFraction)
    parts << QStringLiteral("relaxed tools %1% → %2%").arg(num(100 * was.relaxFraction), num(100 * settings_.relaxFraction));
  setText(parts.isEmpty() ? QStringLiteral("Keep the settings") : QStringLiteral("Set ") + parts.join(", "));
}

RenameLayerCommand::RenameLayerCommand(Document* doc, LayerKind kind, int index, std::string name)
    : doc_(doc), kind_(kind), index_(index), name_(std::move(name)) {
  const int count = kind == LayerKind::Net     ? static_cast<int>(doc->nets().size())
                    : kind == LayerKind::Curve ? static_cast<int>(doc->curves().size())
                                               : 0;
  if (index < 0 || index >= count)
    throw WireMeshError(ErrorKind::Usage, "rename: there is no such net or curve layer");
  if (kind == LayerKind::Curve)
    for (int k = 0; k < count; ++k)
      if (k != index && doc->curves()[k].name == name_)
        throw WireMeshError(ErrorKind::Usage, "rename: a curve named '" + name_ + "' exists already; choose another name");
  setText(QStringLiteral("Rename to “%1”").arg(QString::fromStdString(name_)));
}

}  // namespace wm
