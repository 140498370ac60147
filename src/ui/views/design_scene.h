#pragma once
// DesignScene: the VTK pipeline that shows a Document in a VtkView — the guide
// shaded, each net as wires coloured by shear |γ| with a scalar bar, curves as
// thick polylines. It observes the document's change signals and rebuilds only
// what changed; it never edits the document.

#include <QObject>

#include <vtkSmartPointer.h>

#include <utility>
#include <vector>

#include "core/geometry.h"
#include "core/guide_weights.h"

class vtkActor;
class vtkScalarBarActor;
class vtkLookupTable;
class vtkPolyData;

namespace wm {
class Document;
class GuideSurface;
class ChebyshevNet;
struct GuideCurve;
}  // namespace wm

namespace wm::ui {

class VtkView;

// Conversions used by the scene (and by tests): geometry → VTK poly data.
vtkSmartPointer<vtkPolyData> guideToPolyData(const GuideSurface& guide, const GuideWeights& weights = {});
// Wires as lines; point scalars "shear" = mean |γ| in degrees over the live
// cell corners at each vertex.
vtkSmartPointer<vtkPolyData> netToPolyData(const ChebyshevNet& net);
vtkSmartPointer<vtkPolyData> curveToPolyData(const GuideCurve& curve);
// The given cells of a net as quads (highlights: overlaps, the selection).
vtkSmartPointer<vtkPolyData> cellsToPolyData(const ChebyshevNet& net, const std::vector<int>& cells);

class NetSelectionModel;

class DesignScene : public QObject {
  Q_OBJECT
 public:
  DesignScene(Document* doc, VtkView* view, QObject* parent = nullptr);
  ~DesignScene() override;

  int netActorCount() const { return static_cast<int>(netActors_.size()); }
  // The guide's opacity (0.05 … 1): see the net and the selection through it.
  void setGuideOpacity(double opacity);
  // Wires drawn as tubes (radius ℓ/12) instead of lines.
  void setWireTubes(bool on);
  bool wireTubes() const { return tubes_; }
  // What net `index`'s actor draws: line segments and polygons (tubes).
  int netDrawnLines(int index) const;
  int netDrawnPolygons(int index) const;
  // The top of the shear colour map's range as the lookup table holds it (degrees).
  double shearColourMapTop() const;
  // The shear colour map's top in degrees (yellow there, red beyond); 0:
  // follow the design's γmax.
  void setShearColourTop(double degrees);
  double shearColourTop() const;
  double guideOpacity() const { return guideOpacity_; }
  int curveActorCount() const { return static_cast<int>(curveActors_.size()); }
  bool guideShown() const;

  // Where integration fronts stopped (§3.3 failure modes), drawn as points
  // coloured by reason: red shear limit, orange guide boundary, magenta no
  // second intersection, grey extent or seam. The optimizer's results use
  // the same points: red a self-intersecting cell, blue (kUnbalancedMarker)
  // a vertex where the KKT residual is largest. Cleared by clearStopMarkers().
  static constexpr int kUnbalancedMarker = 5;
  void setStopMarkers(const std::vector<std::pair<Vec3, int>>& positionsAndReasons);
  void clearStopMarkers();
  // The seed explorer's map: each seed as a large point coloured by the
  // share of the target its best net covers (blue none → yellow all); an
  // empty list removes it.
  void setSeedMap(const std::vector<std::pair<Vec3, double>>& seedsAndShare);
  int seedMapCount() const { return seedCount_; }

  // Live preview while a solver runs: draw net `index` at `positions`
  // (one per net vertex) without touching the document.
  void showNetPreview(int index, const std::vector<Vec3>& positions);
  int stopMarkerCount() const { return markerCount_; }

  // Colour the guide by one value per vertex (e.g. Gaussian curvature), on a
  // diverging map symmetric about zero with a scalar bar titled `title`;
  // empty values: the plain surface again.
  void setGuideColouring(std::vector<double> values, const std::string& title);
  bool guideColoured() const { return !guideValues_.empty(); }

  // §4.2.4: colour the guide by its painted weights W (while the brush is
  // on); a curvature colouring takes precedence.
  void setWeightsShown(bool on);
  bool weightsShown() const { return weightsShown_; }

  // §4.2.3: every net's overlapping cells are highlighted in red, live after
  // each edit. The count drawn for net `index`:
  int overlapCellCount(int index) const;
  // The shared selection, drawn as yellow cells and its boundary edge's run
  // (the stretch the translational surface tool starts from) in orange.
  void setSelectionModel(NetSelectionModel* model);
  int selectedCellCount() const { return selectedCells_; }
  int selectedRunEdges() const { return selectedRunEdges_; }

 public slots:
  void rebuildAll();
  void rebuildGuide();
  void rebuildNets();
  void rebuildNet(int index);
  void rebuildCurves();
  void updateVisibility();
  void updateShearRange();
  void rebuildSelection();
  void updateWeights();

 private:
  void clearActors(std::vector<vtkSmartPointer<vtkActor>>& actors);
  void render();

  Document* doc_;
  VtkView* view_;
  vtkSmartPointer<vtkActor> guideActor_;
  vtkSmartPointer<vtkPolyData> guidePoly_;
  std::vector<vtkSmartPointer<vtkActor>> netActors_;
  std::vector<vtkSmartPointer<vtkActor>> curveActors_;
  vtkSmartPointer<vtkLookupTable> shearLut_;
  vtkSmartPointer<vtkScalarBarActor> shearBar_;
  vtkSmartPointer<vtkActor> markerActor_;
  std::vector<double> guideValues_;
  vtkSmartPointer<vtkLookupTable> guideLut_;
  vtkSmartPointer<vtkScalarBarActor> guideBar_;
  int markerCount_ = 0;
  vtkSmartPointer<vtkActor> seedActor_;
  int seedCount_ = 0;
  double guideOpacity_ = 1.0;
  double shearColourTop_ = 0;  // 0: γmax
  bool tubes_ = false;
  bool weightsShown_ = false;
  vtkSmartPointer<vtkLookupTable> weightLut_;
  std::vector<vtkSmartPointer<vtkActor>> overlapActors_;
  std::vector<int> overlapCounts_;
  NetSelectionModel* selection_ = nullptr;
  vtkSmartPointer<vtkActor> selectionActor_, runActor_;
  int selectedCells_ = 0, selectedRunEdges_ = 0;
};

}  // namespace wm::ui
