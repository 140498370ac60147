#pragma once
// Document: everything the user designs — the guide, its painted weights, the
// curves, the nets and the design settings — behind one QUndoStack.
//
// Reads are free; every design edit goes through a QUndoCommand (commands.h)
// so that undo restores the identical state. The document emits change
// signals that views observe; it needs no display and is used as is by the
// CLI and the tests. Layer visibility is view state: not undoable, but saved.

#include <QObject>
#include <QString>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/chebyshev_net.h"
#include "core/guide_curve.h"
#include "core/guide_surface.h"
#include "core/guide_weights.h"

class QUndoCommand;
class QUndoStack;

namespace wm {

// Where the guide came from, so the project file can refer to it.
struct GuideSource {
  std::string filePath;     // absolute path of the mesh file it was read from; empty if none
  std::string exampleName;  // built-in example it was generated from; empty if none
  bool embed = true;        // store the geometry in the project (else path + hash)
  double scale = 1.0;       // the file's coordinates were multiplied by this on import (a unit conversion, a user's scale)
  bool operator==(const GuideSource& o) const {
    return filePath == o.filePath && exampleName == o.exampleName && embed == o.embed && scale == o.scale;
  }
};

// Design parameters shared by the tools (§3.2, §4.2.4).
struct DesignSettings {
  double edgeLength = 10.0;          // ℓ in model units
  double shearLimit = kPi / 4;       // γmax in radians
  bool respectShearLimit = true;     // integration stops where |γ| would exceed γmax
  double fairnessWeight = 0.1;       // w_fair
  // The optimizer's iteration budget. Large enough that the stopping rule
  // (docs/solvers.md, "Stopping") ends a run, not the budget: real nets
  // converge in 700–7,700 ADMM iterations (bench_quality), and at 200 the
  // bull's 20k net stopped 14% above its optimum with the Newton stage left
  // no time for a step. A run is off the UI thread and can be stopped.
  int iterations = 10000;
  // §4.2.1: how far beyond γmax the relaxed variants of the material tools
  // may go, as a fraction of γmax ("usually ten percent").
  double relaxFraction = 0.1;
  bool operator==(const DesignSettings& o) const {
    return edgeLength == o.edgeLength && shearLimit == o.shearLimit && respectShearLimit == o.respectShearLimit &&
           fairnessWeight == o.fairnessWeight && iterations == o.iterations && relaxFraction == o.relaxFraction;
  }
  // Throws WireMeshError(Usage) naming the first impossible value.
  void validate() const;
};

struct NetLayer {
  NetLayer() = default;
  NetLayer(std::string name_, ChebyshevNet net_, bool visible_ = true, std::vector<int> guardHeld_ = {})
      : name(std::move(name_)), net(std::move(net_)), visible(visible_), guardHeld(std::move(guardHeld_)) {}
  std::string name;
  ChebyshevNet net;
  bool visible = true;
  // The net vertices where the optimizer's crossing guard refused a step in
  // the run that made these positions (SolveResult::guardHeldVertices),
  // kept so that the KKT residual of the saved net reads as the run's did:
  // the guard's "no new crossings" has no row, and its reaction would read
  // as unbalanced force (the 58k mushroom net: 30%, 0.35% with them pinned).
  // Empty once any other edit replaced the net.
  std::vector<int> guardHeld;
  bool operator==(const NetLayer& o) const {
    return name == o.name && net == o.net && visible == o.visible && guardHeld == o.guardHeld;
  }
};

struct CurveLayer {
  std::string name;
  GuideCurve curve;
  bool visible = true;
  bool operator==(const CurveLayer& o) const { return name == o.name && curve == o.curve && visible == o.visible; }
};

// The whole design as a value: what a project file holds.
struct DocumentState {
  std::shared_ptr<GuideSurface> guide;  // may be null (no guide yet); immutable once read
  GuideSource guideSource;
  bool guideVisible = true;
  std::vector<NetLayer> nets;
  std::vector<CurveLayer> curves;
  DesignSettings settings;
  GuideWeights weights;  // §4.2.4 W painted on the guide (1 where unpainted); a shared value
};

enum class LayerKind { Guide, Curve, Net, Weights };

// "curve 3": the stem and the first number no curve (or net) of `state` is
// named yet, for a new layer's default name.
std::string freeLayerName(const DocumentState& state, LayerKind kind, const std::string& stem);

class Document : public QObject {
  Q_OBJECT
 public:
  explicit Document(QObject* parent = nullptr);
  ~Document() override;

  QUndoStack* undoStack() { return undoStack_.get(); }
  const QUndoStack* undoStack() const { return undoStack_.get(); }

  // --- reads ---
  const DocumentState& state() const { return state_; }
  const GuideSurface* guide() const { return state_.guide.get(); }
  const GuideSource& guideSource() const { return state_.guideSource; }
  const GuideWeights& weights() const { return state_.weights; }
  const std::vector<NetLayer>& nets() const { return state_.nets; }
  const std::vector<CurveLayer>& curves() const { return state_.curves; }
  const DesignSettings& settings() const { return state_.settings; }
  bool layerVisible(LayerKind kind, int index = 0) const;

  // Path of the project file this document was loaded from / saved to.
  const QString& filePath() const { return filePath_; }
  void setFilePath(const QString& path);
  bool isModified() const;

  // Replaces the whole design (opening a project, File › New). Not undoable:
  // clears the undo stack and marks the document clean.
  void reset(DocumentState state);

  // View state, not a design edit (so not on the undo stack).
  void setLayerVisible(LayerKind kind, int index, bool visible);

  // Pushes a command (takes ownership) — the only way to change the design.
  void push(QUndoCommand* command);

  // --- mutators for commands only (commands.cpp). Each emits its signal. ---
  void swapGuide(std::shared_ptr<GuideSurface>& guide, GuideSource& source, GuideWeights& weights);
  void setGuideWeights(const std::vector<int>& vertices, const std::vector<double>& values);
  void insertNet(int index, NetLayer layer);
  NetLayer takeNet(int index);
  // The net's geometry and topology, and with them its optimizer record
  // (NetLayer::guardHeld): an edit without one clears it, its undo restores it.
  void swapNet(int index, ChebyshevNet& net, std::vector<int>& guardHeld);
  void insertCurve(int index, CurveLayer layer);
  CurveLayer takeCurve(int index);
  void swapSettings(DesignSettings& settings);
  void swapState(DocumentState& state);  // the whole design (a recipe run as one step)
  void renameLayer(LayerKind kind, int index, std::string& name);  // swaps names

 signals:
  void guideChanged();
  void weightsChanged();
  void netsChanged();          // a net was added or removed
  void netChanged(int index);  // geometry or topology of one net changed
  void curvesChanged();
  void settingsChanged();
  void layerVisibilityChanged();
  void layerRenamed();
  void filePathChanged(const QString& path);
  void documentReset();

 private:
  DocumentState state_;
  std::unique_ptr<QUndoStack> undoStack_;  // <QUndoStack> (Qt Gui) stays out of this header
  QString filePath_;
};

}  // namespace wm
