#include "document/document.h"

#include <QUndoStack>

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace wm {

void DesignSettings::validate() const {
  if (!(edgeLength > 0) || !std::isfinite(edgeLength))
    throw WireMeshError(ErrorKind::Usage, "settings: edge length ℓ must be positive, got " + std::to_string(edgeLength));
  if (!(shearLimit > 0 && shearLimit < kPi / 2))
    throw WireMeshError(ErrorKind::Usage, "settings: shear limit γmax must lie in (0°, 90°), got " +
                                              std::to_string(shearLimit * 180 / kPi) + "°");
  if (!(fairnessWeight >= 0) || !std::isfinite(fairnessWeight))
    throw WireMeshError(ErrorKind::Usage, "settings: fairness weight w_fair must be finite and ≥ 0");
  if (iterations < 0) throw WireMeshError(ErrorKind::Usage, "settings: iteration count must be ≥ 0");
  if (!(relaxFraction >= 0 && relaxFraction <= 1))
    throw WireMeshError(ErrorKind::Usage, "settings: the relaxed tools' allowance must lie in [0, 1] (0–100% of γmax), got " +
                                              std::to_string(relaxFraction));
}

std::string freeLayerName(const DocumentState& state, LayerKind kind, const std::string& stem) {
  auto taken = [&](const std::string& name) {
    if (kind == LayerKind::Curve)
      return std::any_of(state.curves.begin(), state.curves.end(), [&](const CurveLayer& c) { return c.name == name; });
    return std::any_of(state.nets.begin(), state.nets.end(), [&](const NetLayer& n) { return n.name == name; });
  };
  const size_t count = kind == LayerKind::Curve ? state.curves.size() : state.nets.size();
  for (size_t k = count + 1;; ++k)
    if (!taken(stem + " " + std::to_string(k))) return stem + " " + std::to_string(k);
}

Document::Document(QObject* parent) : QObject(parent), undoStack_(std::make_unique<QUndoStack>()) {}
Document::~Document() = default;

bool Document::isModified() const { return !undoStack_->isClean(); }
void Document::push(QUndoCommand* command) { undoStack_->push(command); }

bool Document::layerVisible(LayerKind kind, int index) const {
  switch (kind) {
    case LayerKind::Guide:
    case LayerKind::Weights: return state_.guideVisible;
    case LayerKind::Net: return state_.nets.at(index).visible;
    case LayerKind::Curve: return state_.curves.at(index).visible;
  }
  return false;
}

void Document::setFilePath(const QString& path) {
  if (path == filePath_) return;
  filePath_ = path;
  emit filePathChanged(path);
}

void Document::reset(DocumentState state) {
  if (state.guide && !state.weights.fits(state.guide->vertexCount()))
    throw WireMeshError(ErrorKind::Usage, "the painted weights do not belong to this guide (a different vertex count)");
  state_ = std::move(state);
  undoStack_->clear();
  undoStack_->setClean();
  emit documentReset();
  emit guideChanged();
  emit netsChanged();
  emit curvesChanged();
  emit settingsChanged();
}

void Document::setLayerVisible(LayerKind kind, int index, bool visible) {
  switch (kind) {
    case LayerKind::Guide:
    case LayerKind::Weights: state_.guideVisible = visible; break;
    case LayerKind::Net: state_.nets.at(index).visible = visible; break;
    case LayerKind::Curve: state_.curves.at(index).visible = visible; break;
  }
  emit layerVisibilityChanged();
}

void Document::swapGuide(std::shared_ptr<GuideSurface>& guide, GuideSource& source, GuideWeights& weights) {
  std::swap(state_.guide, guide);
  std::swap(state_.guideSource, source);
  std::swap(state_.weights, weights);
  emit guideChanged();
  emit weightsChanged();
}

void Document::setGuideWeights(const std::vector<int>& vertices, const std::vector<double>& values) {
  if (!state_.guide) return;
  // A new value, not an edit: a worker that copied the state keeps the old one.
  state_.weights = state_.weights.withValues(state_.guide->vertexCount(), vertices, values);
  emit weightsChanged();
}

void Document::insertNet(int index, NetLayer layer) {
  state_.nets.insert(state_.nets.begin() + index, std::move(layer));
  emit netsChanged();
}

NetLayer Document::takeNet(int index) {
  NetLayer layer = std::move(state_.nets.at(index));
  state_.nets.erase(state_.nets.begin() + index);
  emit netsChanged();
  return layer;
}

void Document::swapNet(int index, ChebyshevNet& net, std::vector<int>& guardHeld) {
  NetLayer& layer = state_.nets.at(index);
  std::swap(layer.net, net);
  std::swap(layer.guardHeld, guardHeld);
  emit netChanged(index);
}

void Document::insertCurve(int index, CurveLayer layer) {
  state_.curves.insert(state_.curves.begin() + index, std::move(layer));
  emit curvesChanged();
}

CurveLayer Document::takeCurve(int index) {
  CurveLayer layer = std::move(state_.curves.at(index));
  state_.curves.erase(state_.curves.begin() + index);
  emit curvesChanged();
  return layer;
}

void Document::swapState(DocumentState& state) {
  std::swap(state_, state);
  emit guideChanged();
  emit weightsChanged();
  emit netsChanged();
  emit curvesChanged();
  emit settingsChanged();
}

void Document::swapSettings(DesignSettings& settings) {
  std::swap(state_.settings, settings);
  emit settingsChanged();
}

void Document::renameLayer(LayerKind kind, int index, std::string& name) {
  switch (kind) {
    case LayerKind::Net: std::swap(state_.nets.at(index).name, name); break;
    case LayerKind::Curve: std::swap(state_.curves.at(index).name, name); break;
    case LayerKind::Guide:
    case LayerKind::Weights: return;
  }
  emit layerRenamed();
}

}  // namespace wm
