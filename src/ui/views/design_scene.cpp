#include "ui/views/design_scene.h"

#include "report/net_picture.h"

#include <QColor>

#include <array>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTubeFilter.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "design/net_edits.h"
#include "document/document.h"
#include "ui/models/selection_model.h"
#include "ui/views/vtk_view.h"

namespace wm::ui {

vtkSmartPointer<vtkPolyData> guideToPolyData(const GuideSurface& guide, const GuideWeights& w) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(guide.vertexCount());
  auto normals = vtkSmartPointer<vtkDoubleArray>::New();
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(guide.vertexCount());
  normals->SetName("Normals");
  auto weights = vtkSmartPointer<vtkDoubleArray>::New();
  weights->SetName("weights");
  weights->SetNumberOfTuples(guide.vertexCount());
  for (int v = 0; v < guide.vertexCount(); ++v) {
    const Vec3 p = guide.position(v), n = guide.vertexNormal(v);
    points->SetPoint(v, p.data());
    normals->SetTuple(v, n.data());
    weights->SetValue(v, w.at(v));
  }
  auto tris = vtkSmartPointer<vtkCellArray>::New();
  tris->AllocateExact(guide.faceCount(), 3 * guide.faceCount());
  for (int f = 0; f < guide.faceCount(); ++f) {
    const auto t = guide.faceVertices(f);
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    tris->InsertNextCell(3, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(tris);
  poly->GetPointData()->SetNormals(normals);
  poly->GetPointData()->AddArray(weights);
  return poly;
}

vtkSmartPointer<vtkPolyData> netToPolyData(const ChebyshevNet& net) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(net.vertexCount());
  for (int v = 0; v < net.vertexCount(); ++v) points->SetPoint(v, net.position(v).data());

  const std::vector<double> meanShear = meanAbsShearPerVertex(net);
  auto shear = vtkSmartPointer<vtkDoubleArray>::New();
  shear->SetName("shear");
  shear->SetNumberOfTuples(net.vertexCount());
  for (int v = 0; v < net.vertexCount(); ++v) shear->SetValue(v, meanShear[v] * 180.0 / kPi);

  const auto wires = net.wireEdges();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  lines->AllocateExact(static_cast<vtkIdType>(wires.size()), 2 * static_cast<vtkIdType>(wires.size()));
  for (const WireEdge& e : wires) {
    const vtkIdType ids[2] = {e.a, e.b};
    lines->InsertNextCell(2, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  poly->GetPointData()->SetScalars(shear);
  return poly;
}

vtkSmartPointer<vtkPolyData> curveToPolyData(const GuideCurve& curve) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  for (const Vec3& p : curve.points) points->InsertNextPoint(p.data());
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType n = static_cast<vtkIdType>(curve.points.size());
  if (n >= 2) {
    lines->InsertNextCell(n + (curve.closed ? 1 : 0));
    for (vtkIdType k = 0; k < n; ++k) lines->InsertCellPoint(k);
    if (curve.closed) lines->InsertCellPoint(0);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  return poly;
}

vtkSmartPointer<vtkPolyData> cellsToPolyData(const ChebyshevNet& net, const std::vector<int>& cells) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto quads = vtkSmartPointer<vtkCellArray>::New();
  for (int c : cells) {
    vtkIdType ids[4];
    for (int k = 0; k < 4; ++k) ids[k] = points->InsertNextPoint(net.position(net.cell(c).v[k]).data());
    quads->InsertNextCell(4, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(quads);
  return poly;
}

namespace {
// What lies on the guide is drawn in front of it. A wire is a chord: between
// two vertices on a convex guide it runs inside the surface by its sagitta
// ℓ²κ/8, up to ~0.4% of the scene for a coarse net, which the polygon offset
// of coincident surfaces (a few depth steps) does not cover. VTK moves lines
// and points by 1.6e-5 of the depth range per unit; 300 units ≈ 0.5% of a
// scene that fills the clipping range, still far less than any part's
// thickness, so wires on the far side stay hidden.
constexpr double kLiftUnits = -300;
void liftAboveGuide(vtkMapper* mapper, double extraPolygonUnits = 0) {
  mapper->SetResolveCoincidentTopologyToPolygonOffset();
  mapper->SetRelativeCoincidentTopologyLineOffsetParameters(0, kLiftUnits);
  mapper->SetRelativeCoincidentTopologyPointOffsetParameter(kLiftUnits);
  mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(-1.0, kLiftUnits + extraPolygonUnits);
}

vtkSmartPointer<vtkActor> flatActor(vtkPolyData* poly, double r, double g, double b, double opacity) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  mapper->ScalarVisibilityOff();
  // Drawn over the wires and the guide they lie on.
  liftAboveGuide(mapper, -20);
  auto a = vtkSmartPointer<vtkActor>::New();
  a->SetMapper(mapper);
  a->GetProperty()->SetColor(r, g, b);
  a->GetProperty()->SetOpacity(opacity);
  a->GetProperty()->SetLighting(false);
  return a;
}
}  // namespace

DesignScene::DesignScene(Document* doc, VtkView* view, QObject* parent)
    : QObject(parent), doc_(doc), view_(view) {
  // Shear colour map: blue (no shear) to yellow at γmax; red beyond the limit.
  shearLut_ = vtkSmartPointer<vtkLookupTable>::New();
  shearLut_->SetHueRange(0.66, 0.15);
  shearLut_->SetSaturationRange(0.85, 0.85);
  shearLut_->SetValueRange(0.85, 1.0);
  shearLut_->SetNumberOfTableValues(64);
  shearLut_->SetAboveRangeColor(0.85, 0.05, 0.05, 1.0);
  shearLut_->UseAboveRangeColorOn();
  shearLut_->Build();
  shearBar_ = vtkSmartPointer<vtkScalarBarActor>::New();
  shearBar_->SetLookupTable(shearLut_);
  // VTK's built-in font has no Greek glyphs: plain words on the bar.
  shearBar_->SetTitle("shear (deg)");
  shearBar_->SetNumberOfLabels(4);
  shearBar_->SetMaximumWidthInPixels(90);
  shearBar_->SetMaximumHeightInPixels(300);
  shearBar_->SetPosition(0.88, 0.08);
  shearBar_->SetWidth(0.1);
  shearBar_->SetHeight(0.5);
  shearBar_->DrawAboveRangeSwatchOn();
  shearBar_->SetAboveRangeAnnotation("over limit");
  // Guide colouring (curvature): blue negative, white zero, red positive.
  guideLut_ = vtkSmartPointer<vtkLookupTable>::New();
  guideLut_->SetNumberOfTableValues(65);
  for (int k = 0; k < 65; ++k) {
    const double t = (k - 32) / 32.0;  // −1 … 1
    guideLut_->SetTableValue(k, t < 0 ? 1 + t : 1.0, 1 - std::abs(t), t > 0 ? 1 - t : 1.0, 1.0);
  }
  guideLut_->Build();
  guideBar_ = vtkSmartPointer<vtkScalarBarActor>::New();
  guideBar_->SetLookupTable(guideLut_);
  guideBar_->SetNumberOfLabels(5);
  guideBar_->SetMaximumWidthInPixels(90);
  guideBar_->SetMaximumHeightInPixels(300);
  guideBar_->SetPosition(0.02, 0.08);
  guideBar_->SetWidth(0.1);
  guideBar_->SetHeight(0.5);
  guideBar_->SetVisibility(false);
  view_->renderer()->AddViewProp(guideBar_);
  for (vtkTextProperty* tp : {shearBar_->GetTitleTextProperty(), shearBar_->GetLabelTextProperty(),
                              shearBar_->GetAnnotationTextProperty(), guideBar_->GetTitleTextProperty(),
                              guideBar_->GetLabelTextProperty()}) {
    tp->SetColor(0.1, 0.1, 0.15);
    tp->ShadowOff();
    tp->BoldOff();
    tp->ItalicOff();
    tp->SetFontSize(13);
  }
  // The font sizes as set (≥ 9 pt on screen), not scaled down with the bar:
  // the tick labels came out 3 px tall in a small view.
  shearBar_->UnconstrainedFontSizeOn();
  guideBar_->UnconstrainedFontSizeOn();
  shearBar_->SetVisibility(false);
  view_->renderer()->AddActor2D(shearBar_);
  // Weights: white (W = 0, ignored) to deep green (the largest W).
  weightLut_ = vtkSmartPointer<vtkLookupTable>::New();
  weightLut_->SetHueRange(0.33, 0.33);
  weightLut_->SetSaturationRange(0.0, 0.9);
  weightLut_->SetValueRange(1.0, 0.45);
  weightLut_->SetNumberOfTableValues(64);
  weightLut_->Build();
  updateShearRange();

  connect(doc_, &Document::documentReset, this, &DesignScene::clearStopMarkers);
  connect(doc_, &Document::guideChanged, this, [this] {
    clearStopMarkers();
    rebuildGuide();
    view_->resetCamera();
  });
  connect(doc_, &Document::weightsChanged, this, &DesignScene::updateWeights);
  connect(doc_, &Document::netsChanged, this, &DesignScene::rebuildNets);
  connect(doc_, &Document::netChanged, this, &DesignScene::rebuildNet);
  connect(doc_, &Document::curvesChanged, this, &DesignScene::rebuildCurves);
  connect(doc_, &Document::layerVisibilityChanged, this, &DesignScene::updateVisibility);
  connect(doc_, &Document::settingsChanged, this, &DesignScene::updateShearRange);
  rebuildAll();
  view_->resetCamera();
}

DesignScene::~DesignScene() = default;

void DesignScene::setGuideOpacity(double opacity) {
  guideOpacity_ = std::clamp(opacity, 0.05, 1.0);
  if (guideActor_) guideActor_->GetProperty()->SetOpacity(guideOpacity_);
  render();
}

bool DesignScene::guideShown() const { return guideActor_ && guideActor_->GetVisibility(); }

void DesignScene::render() { view_->update(); }

void DesignScene::rebuildAll() {
  rebuildGuide();
  rebuildNets();
  rebuildCurves();
}

void DesignScene::setGuideColouring(std::vector<double> values, const std::string& title) {
  guideValues_ = std::move(values);
  guideBar_->SetTitle(title.c_str());
  rebuildGuide();
}

void DesignScene::rebuildGuide() {
  if (guideActor_) view_->renderer()->RemoveActor(guideActor_);
  guideActor_ = nullptr;
  guidePoly_ = nullptr;
  if (const GuideSurface* g = doc_->guide()) {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    vtkSmartPointer<vtkPolyData> poly = guideToPolyData(*g, doc_->weights());
    guidePoly_ = poly;
    const bool coloured = static_cast<int>(guideValues_.size()) == g->vertexCount();
    if (coloured) {
      auto values = vtkSmartPointer<vtkDoubleArray>::New();
      values->SetName("value");
      values->SetNumberOfValues(g->vertexCount());
      for (int v = 0; v < g->vertexCount(); ++v) values->SetValue(v, guideValues_[v]);
      poly->GetPointData()->SetScalars(values);
      // Symmetric about 0 so the sign reads as colour; the 98th percentile of
      // |value| so a few spikes do not wash the map out.
      std::vector<double> mags;
      for (double x : guideValues_) mags.push_back(std::abs(x));
      std::sort(mags.begin(), mags.end());
      const double top = std::max(1e-300, mags[static_cast<size_t>(0.98 * static_cast<double>(mags.size() - 1))]);
      guideLut_->SetTableRange(-top, top);
      mapper->SetLookupTable(guideLut_);
      mapper->SetScalarRange(-top, top);
      mapper->ScalarVisibilityOn();
    } else if (weightsShown_) {
      poly->GetPointData()->SetActiveScalars("weights");
      const std::vector<double> w = doc_->weights().values(g->vertexCount());
      const double top = std::max(1.0, *std::max_element(w.begin(), w.end()));
      weightLut_->SetTableRange(0, top);
      guideBar_->SetLookupTable(weightLut_);
      guideBar_->SetTitle("weight W");
      mapper->SetLookupTable(weightLut_);
      mapper->SetScalarRange(0, top);
      mapper->ScalarVisibilityOn();
    } else {
      mapper->ScalarVisibilityOff();
    }
    if (coloured) guideBar_->SetLookupTable(guideLut_);
    guideBar_->SetVisibility(coloured || weightsShown_);
    mapper->SetInputData(poly);
    // Interpolating nets lie exactly on the guide: push the surface back in
    // depth too (z-fighting where a wire is on a facet), beside the lift of
    // everything drawn on it (liftAboveGuide).
    mapper->SetResolveCoincidentTopologyToPolygonOffset();
    mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(2.0, 4.0);
    guideActor_ = vtkSmartPointer<vtkActor>::New();
    guideActor_->SetMapper(mapper);
    vtkProperty* p = guideActor_->GetProperty();
    p->SetColor(0.78, 0.80, 0.84);
    p->SetSpecular(0.2);
    p->SetSpecularPower(20);
    p->SetOpacity(guideOpacity_);
    guideActor_->SetVisibility(doc_->layerVisible(LayerKind::Guide));
    view_->renderer()->AddActor(guideActor_);
  }
  render();
}

void DesignScene::clearActors(std::vector<vtkSmartPointer<vtkActor>>& actors) {
  for (auto& a : actors) view_->renderer()->RemoveActor(a);
  actors.clear();
}

void DesignScene::rebuildNets() {
  clearActors(netActors_);
  clearActors(overlapActors_);
  overlapCounts_.assign(doc_->nets().size(), 0);
  for (int k = 0; k < static_cast<int>(doc_->nets().size()); ++k) {
    netActors_.push_back(vtkSmartPointer<vtkActor>::New());
    view_->renderer()->AddActor(netActors_.back());
    overlapActors_.push_back(nullptr);
    rebuildNet(k);
  }
  updateVisibility();
}

int DesignScene::overlapCellCount(int index) const {
  return index >= 0 && index < static_cast<int>(overlapCounts_.size()) ? overlapCounts_[index] : 0;
}

void DesignScene::updateWeights() {
  // A brush dab changes W only: refresh the one array in place instead of
  // rebuilding the guide's geometry (a stroke sends many of these).
  const GuideSurface* g = doc_->guide();
  vtkPolyData* poly = guidePoly_;
  auto* array = poly ? vtkDoubleArray::SafeDownCast(poly->GetPointData()->GetArray("weights")) : nullptr;
  if (!g || !array || array->GetNumberOfTuples() != g->vertexCount()) return rebuildGuide();
  const std::vector<double> w = doc_->weights().values(g->vertexCount());
  for (int v = 0; v < g->vertexCount(); ++v) array->SetValue(v, w[v]);
  array->Modified();
  if (weightsShown_ && !guideColoured()) {
    const double top = std::max(1.0, *std::max_element(w.begin(), w.end()));
    weightLut_->SetTableRange(0, top);
    guideActor_->GetMapper()->SetScalarRange(0, top);
  }
  render();
}

void DesignScene::setWeightsShown(bool on) {
  if (on == weightsShown_) return;
  weightsShown_ = on;
  rebuildGuide();
}

void DesignScene::setSelectionModel(NetSelectionModel* model) {
  selection_ = model;
  connect(model, &NetSelectionModel::changed, this, &DesignScene::rebuildSelection);
  rebuildSelection();
}

void DesignScene::rebuildSelection() {
  for (auto* a : {&selectionActor_, &runActor_}) {
    if (*a) view_->renderer()->RemoveActor(*a);
    *a = nullptr;
  }
  selectedCells_ = selectedRunEdges_ = 0;
  const int n = selection_ ? selection_->net() : -1;
  if (n < 0 || n >= static_cast<int>(doc_->nets().size())) return render();
  const ChebyshevNet& net = doc_->nets()[n].net;
  const NetSelection& s = selection_->selection();
  std::vector<int> cells;
  for (int c = 0; c < net.cellCount(); ++c)
    if (net.cell(c).live && s.contains(net, c)) cells.push_back(c);
  if (!cells.empty()) {
    selectionActor_ = flatActor(cellsToPolyData(net, cells), 1.0, 0.85, 0.1, 0.55);
    view_->renderer()->AddActor(selectionActor_);
  }
  selectedCells_ = static_cast<int>(cells.size());
  if (s.edge) {
    if (const auto& run = selection_->run()) {
      // Only the run's own vertices are looked up (a map of every vertex
      // cost tens of ms per selection change on large nets).
      std::set<std::array<int, 2>> onRun;
      for (int k = run->from; k <= run->to; ++k) {
        const auto q = run->params(k, run->line);
        onRun.insert(net.canonicalParams(q[0], q[1]));
      }
      std::map<std::array<int, 2>, int> at;
      const std::vector<char> live = net.liveVertexMask();
      for (int v = 0; v < net.vertexCount(); ++v)
        if (live[v])
          if (const auto p = net.canonicalParams(net.vertex(v).i, net.vertex(v).j); onRun.count(p)) at[p] = v;
      auto points = vtkSmartPointer<vtkPoints>::New();
      auto line = vtkSmartPointer<vtkCellArray>::New();
      line->InsertNextCell(run->edgeCount() + 1);
      for (int k = run->from; k <= run->to; ++k) {
        const auto p = run->params(k, run->line);
        line->InsertCellPoint(points->InsertNextPoint(net.position(at.at(net.canonicalParams(p[0], p[1]))).data()));
      }
      auto poly = vtkSmartPointer<vtkPolyData>::New();
      poly->SetPoints(points);
      poly->SetLines(line);
      runActor_ = flatActor(poly, 1.0, 0.45, 0.0, 1.0);
      runActor_->GetProperty()->SetLineWidth(6.0);
      view_->renderer()->AddActor(runActor_);
      selectedRunEdges_ = run->edgeCount();
    }
  }
  render();
}

int DesignScene::netDrawnLines(int index) const {
  if (index < 0 || index >= static_cast<int>(netActors_.size()) || !netActors_[index]->GetMapper()) return 0;
  auto* poly = vtkPolyData::SafeDownCast(netActors_[index]->GetMapper()->GetInput());
  return poly ? static_cast<int>(poly->GetNumberOfLines()) : 0;
}

int DesignScene::netDrawnPolygons(int index) const {
  if (index < 0 || index >= static_cast<int>(netActors_.size()) || !netActors_[index]->GetMapper()) return 0;
  auto* poly = vtkPolyData::SafeDownCast(netActors_[index]->GetMapper()->GetInput());
  return poly ? static_cast<int>(poly->GetNumberOfPolys() + poly->GetNumberOfStrips()) : 0;
}

double DesignScene::shearColourMapTop() const { return shearLut_->GetTableRange()[1]; }

void DesignScene::setWireTubes(bool on) {
  if (tubes_ == on) return;
  tubes_ = on;
  for (int k = 0; k < static_cast<int>(netActors_.size()); ++k) rebuildNet(k);
}

void DesignScene::rebuildNet(int index) {
  if (index < 0 || index >= static_cast<int>(netActors_.size())) return;
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  const ChebyshevNet& net = doc_->nets()[index].net;
  if (tubes_) {
    // Wires as tubes of radius ℓ/12: solid wire, seen from any side, and
    // standing out of the guide wherever the chord's sagitta is smaller.
    auto tube = vtkSmartPointer<vtkTubeFilter>::New();
    tube->SetInputData(netToPolyData(net));
    tube->SetRadius(net.edgeLength() / 12);
    tube->SetNumberOfSides(8);
    tube->CappingOff();
    tube->Update();
    mapper->SetInputData(tube->GetOutput());
  } else {
    mapper->SetInputData(netToPolyData(net));
  }
  mapper->SetLookupTable(shearLut_);
  mapper->UseLookupTableScalarRangeOn();
  mapper->ScalarVisibilityOn();
  liftAboveGuide(mapper);
  vtkActor* a = netActors_[index];
  a->SetMapper(mapper);
  a->GetProperty()->SetLineWidth(2.0);
  a->GetProperty()->SetLighting(tubes_);  // tubes are shaded; lines stay flat colours
  a->SetVisibility(doc_->layerVisible(LayerKind::Net, index));
  // §4.2.3: overlaps highlighted, never prevented.
  if (overlapActors_[index]) view_->renderer()->RemoveActor(overlapActors_[index]);
  const std::vector<int> overlaps = overlappingCells(doc_->nets()[index].net);
  overlapCounts_[index] = static_cast<int>(overlaps.size());
  overlapActors_[index] = overlaps.empty() ? nullptr : flatActor(cellsToPolyData(doc_->nets()[index].net, overlaps), 0.9, 0.05, 0.05, 0.5);
  if (overlapActors_[index]) {
    overlapActors_[index]->SetVisibility(a->GetVisibility());
    view_->renderer()->AddActor(overlapActors_[index]);
  }
  render();
}

void DesignScene::rebuildCurves() {
  clearActors(curveActors_);
  for (const CurveLayer& c : doc_->curves()) {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(curveToPolyData(c.curve));
    liftAboveGuide(mapper);
    auto a = vtkSmartPointer<vtkActor>::New();
    a->SetMapper(mapper);
    a->GetProperty()->SetColor(0.95, 0.45, 0.05);
    a->GetProperty()->SetLineWidth(3.0);
    a->GetProperty()->SetLighting(false);
    a->SetVisibility(c.visible);
    view_->renderer()->AddActor(a);
    curveActors_.push_back(a);
  }
  render();
}

void DesignScene::updateVisibility() {
  if (guideActor_) guideActor_->SetVisibility(doc_->layerVisible(LayerKind::Guide));
  bool anyNet = false;
  for (int k = 0; k < static_cast<int>(netActors_.size()); ++k) {
    const bool vis = doc_->layerVisible(LayerKind::Net, k);
    netActors_[k]->SetVisibility(vis);
    if (overlapActors_[k]) overlapActors_[k]->SetVisibility(vis);
    anyNet = anyNet || vis;
  }
  for (int k = 0; k < static_cast<int>(curveActors_.size()); ++k)
    curveActors_[k]->SetVisibility(doc_->layerVisible(LayerKind::Curve, k));
  shearBar_->SetVisibility(anyNet);
  render();
}

namespace {

// Points drawn as lit-less spheres of `size` pixels in their own colours,
// lifted above the guide (markers and the seed map).
vtkSmartPointer<vtkActor> pointsActor(const std::vector<Vec3>& at, const std::vector<std::array<unsigned char, 3>>& rgb, double size) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetNumberOfComponents(3);
  for (size_t k = 0; k < at.size(); ++k) {
    const vtkIdType id = points->InsertNextPoint(at[k].data());
    verts->InsertNextCell(1, &id);
    colors->InsertNextTypedTuple(rgb[k].data());
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetVerts(verts);
  poly->GetPointData()->SetScalars(colors);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  mapper->SetColorModeToDirectScalars();
  liftAboveGuide(mapper, -40);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetPointSize(size);
  actor->GetProperty()->SetRenderPointsAsSpheres(true);
  actor->GetProperty()->SetLighting(false);
  return actor;
}

}  // namespace

void DesignScene::setStopMarkers(const std::vector<std::pair<Vec3, int>>& markers) {
  clearStopMarkers();
  if (markers.empty()) return;
  const std::array<unsigned char, 3> palette[6] = {{200, 0, 200}, {230, 20, 20}, {255, 140, 0}, {120, 120, 120}, {90, 90, 90}, {0, 120, 255}};
  std::vector<Vec3> at;
  std::vector<std::array<unsigned char, 3>> rgb;
  for (const auto& [p, reason] : markers) {
    at.push_back(p);
    rgb.push_back(palette[std::clamp(reason, 0, kUnbalancedMarker)]);
  }
  markerActor_ = pointsActor(at, rgb, 7);
  view_->renderer()->AddActor(markerActor_);
  markerCount_ = static_cast<int>(markers.size());
  render();
}

void DesignScene::setSeedMap(const std::vector<std::pair<Vec3, double>>& seeds) {
  if (seedActor_) view_->renderer()->RemoveActor(seedActor_);
  seedActor_ = nullptr;
  seedCount_ = static_cast<int>(seeds.size());
  if (!seeds.empty()) {
    std::vector<Vec3> at;
    std::vector<std::array<unsigned char, 3>> rgb;
    for (const auto& [p, share] : seeds) {
      at.push_back(p);
      const QColor c = seedShareColour(share);  // the report figure's scale
      rgb.push_back({static_cast<unsigned char>(c.red()), static_cast<unsigned char>(c.green()), static_cast<unsigned char>(c.blue())});
    }
    seedActor_ = pointsActor(at, rgb, 14);
    view_->renderer()->AddActor(seedActor_);
  }
  render();
}

void DesignScene::showNetPreview(int index, const std::vector<Vec3>& positions) {
  if (index < 0 || index >= static_cast<int>(netActors_.size())) return;
  ChebyshevNet preview = doc_->nets()[index].net;
  if (static_cast<int>(positions.size()) != preview.vertexCount()) return;
  for (int v = 0; v < preview.vertexCount(); ++v) preview.setPosition(v, positions[v]);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(netToPolyData(preview));
  mapper->SetLookupTable(shearLut_);
  mapper->UseLookupTableScalarRangeOn();
  mapper->ScalarVisibilityOn();
  netActors_[index]->SetMapper(mapper);
  render();
}

void DesignScene::clearStopMarkers() {
  if (markerActor_) view_->renderer()->RemoveActor(markerActor_);
  markerActor_ = nullptr;
  markerCount_ = 0;
  render();
}

void DesignScene::setShearColourTop(double degrees) {
  shearColourTop_ = std::max(0.0, degrees);
  updateShearRange();
}

double DesignScene::shearColourTop() const {
  return shearColourTop_ > 0 ? shearColourTop_ : doc_->settings().shearLimit * 180.0 / kPi;
}

void DesignScene::updateShearRange() {
  // Yellow at the top of the range, red beyond it: γmax unless the user set
  // another top (to see how shear spreads well inside the limit).
  shearLut_->SetTableRange(0.0, shearColourTop());
  shearLut_->Build();
  render();
}

}  // namespace wm::ui
