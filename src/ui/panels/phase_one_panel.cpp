#include "ui/panels/phase_one_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <QPointer>
#include <QRegularExpression>

#include <vtkCallbackCommand.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkCommand.h>
#include <vtkImplicitPlaneRepresentation.h>
#include <vtkImplicitPlaneWidget2.h>
#include <vtkNew.h>

#include <sstream>

#include "core/error.h"
#include "ui/panels/form_grid.h"
#include "ui/views/design_scene.h"
#include "ui/views/vtk_view.h"
#include "ui/app/operation_control.h"

namespace wm::ui {
namespace {

std::vector<double> parseNumbers(const QString& text) {
  std::vector<double> v;
  for (const QString& tok : text.split(QRegularExpression("[\\s,;]+"), Qt::SkipEmptyParts)) {
    bool ok = false;
    const double d = tok.toDouble(&ok);
    if (!ok) throw WireMeshError(ErrorKind::Usage, "not a number: '" + tok.toStdString() + "'");
    v.push_back(d);
  }
  return v;
}

Vec3 parseVec3(const QString& text, const char* what) {
  const auto v = parseNumbers(text);
  if (v.size() != 3) throw WireMeshError(ErrorKind::Usage, std::string(what) + ": expected three numbers \"x y z\"");
  return Vec3(v[0], v[1], v[2]);
}

QString formatVec3(const Vec3& p) {
  return QString("%1 %2 %3").arg(p.x(), 0, 'g', 6).arg(p.y(), 0, 'g', 6).arg(p.z(), 0, 'g', 6);
}

}  // namespace

PhaseOnePanel::PhaseOnePanel(Document* doc, VtkView* view, DesignScene* scene, QWidget* parent)
    : QWidget(parent), doc_(doc), view_(view), scene_(scene) {
  auto* layout = new QVBoxLayout(this);

  auto* curveBox = new QGroupBox(tr("Curve on the guide"), this);
  auto* cf = new FormGrid(curveBox);
  curveKind_ = new QComboBox(curveBox);
  curveKind_->addItems({tr("Plane section"), tr("Geodesic"), tr("Polyline (picked points)")});
  point_ = new QLineEdit(curveBox);
  point_->setObjectName("curvePoint");
  point_->setToolTip(tr("Plane section: a point of the plane (the nearest component is kept). Geodesic: the start."));
  vector_ = new QLineEdit("1 0 0", curveBox);
  vector_->setObjectName("curveVector");
  vector_->setToolTip(tr("Plane section: the plane's normal. Geodesic: the direction."));
  length_ = new QDoubleSpinBox(curveBox);
  length_->setRange(0, 1e7);
  length_->setValue(100);
  polyline_ = new QLineEdit(curveBox);
  polyline_->setPlaceholderText(tr("x y z; x y z; … (or pick on the guide)"));
  closed_ = new QCheckBox(tr("closed loop"), curveBox);
  angles_ = new QLineEdit(curveBox);
  angles_->setPlaceholderText(tr("zig-zag angles in degrees (optional)"));
  planeWidgetToggle_ = new QCheckBox(tr("show the plane widget"), curveBox);
  planeWidgetToggle_->setToolTip(tr("Show the plane in 3D; drag it to place the plane section"));
  planeWidgetToggle_->setObjectName("planeWidgetToggle");
  pick_ = new QPushButton(tr("Pick on the guide"), curveBox);
  pick_->setCheckable(true);
  pick_->setToolTip(tr("While on, a click on the guide sets the point (or adds a polyline point)."));
  addCurveButton_ = new QPushButton(tr("Add curve"), curveBox);
  addCurveButton_->setObjectName("addCurveButton");
  bindOperation(addCurveButton_, "curve");
  cf->addRow(tr("Kind"), curveKind_);
  cf->addRow(tr("Point"), point_);
  cf->addRow(tr("Normal / direction"), vector_);
  cf->addRow(tr("Length"), length_);
  cf->addRow(tr("Points"), polyline_);
  cf->addRow(QString(), closed_);
  cf->addRow(tr("Angles"), angles_);
  cf->addRow(QString(), planeWidgetToggle_);
  cf->addRow(pick_, addCurveButton_);
  layout->addWidget(curveBox);

  auto* intBox = new QGroupBox(tr("Integrate a net (§3.3)"), this);
  auto* inf = new FormGrid(intBox);
  method_ = new QComboBox(intBox);
  method_->addItems({tr("Cauchy (two crossing curves)"), tr("Zig-zag (diagonal curve)"), tr("Translation surface")});
  curveA_ = new QComboBox(intBox);
  curveB_ = new QComboBox(intBox);
  angle_ = new QDoubleSpinBox(intBox);
  angle_->setRange(1, 179);
  angle_->setValue(90);
  angle_->setSuffix("°");
  angle_->setToolTip(tr("Zig-zag: the rhombus angle opposite each diagonal segment (90° = no shear)"));
  extent_ = new QSpinBox(intBox);
  extent_->setRange(1, 100000);
  extent_->setValue(1000);
  extent_->setToolTip(tr("Maximum number of wavefronts outward from the initial data"));
  startAt_ = new QLineEdit(intBox);
  startAt_->setObjectName("cauchyStartAt");
  startAt_->setPlaceholderText(tr("the first crossing along curve A"));
  startAt_->setToolTip(tr("Cauchy data whose curves cross more than once (two plane sections of a closed guide "
                          "cross twice): the net starts at the crossing nearest this point \"x y z\"; empty: at the "
                          "first crossing along curve A. The result lists every crossing."));
  integrateButton_ = new QPushButton(tr("Integrate"), intBox);
  integrateButton_->setObjectName("integrateButton");
  bindOperation(integrateButton_, "integrate");
  result_ = new QLabel(intBox);
  result_->setWordWrap(true);
  inf->addRow(tr("Method"), method_);
  inf->addRow(tr("Curve A / diagonal"), curveA_);
  inf->addRow(tr("Curve B"), curveB_);
  inf->addRow(tr("Zig-zag angle"), angle_);
  inf->addRow(tr("Max. extent"), extent_);
  inf->addRow(tr("Start at"), startAt_);
  inf->addRow(QString(), integrateButton_);
  inf->addRow(QString(), result_);
  layout->addWidget(intBox);
  layout->addStretch(1);

  connect(curveKind_, &QComboBox::currentIndexChanged, this, &PhaseOnePanel::updateCurveFields);
  connect(method_, &QComboBox::currentIndexChanged, this, &PhaseOnePanel::updateCurveFields);
  connect(addCurveButton_, &QPushButton::clicked, this, &PhaseOnePanel::addCurve);
  connect(integrateButton_, &QPushButton::clicked, this, &PhaseOnePanel::integrate);
  connect(pick_, &QPushButton::toggled, view_, &VtkView::setPickMode);
  connect(planeWidgetToggle_, &QCheckBox::toggled, this, &PhaseOnePanel::setPlaneWidgetVisible);
  connect(view_, &VtkView::pointPicked, this, &PhaseOnePanel::pointPicked);
  connect(doc_, &Document::curvesChanged, this, &PhaseOnePanel::refreshCurveLists);
  connect(doc_, &Document::documentReset, this, &PhaseOnePanel::refreshCurveLists);
  connect(doc_, &Document::guideChanged, this, [this] {
    if (const GuideSurface* g = doc_->guide()) point_->setText(formatVec3(g->boundingBox().center()));
  });
  connect(&job_, &BackgroundJob::finished, this, [this] {
    setEnabled(true);
    if (!job_.error().isEmpty()) {
      finish(job_.error());
      emit failed(job_.error());
      return;
    }
    (*apply_)();
  });
  if (const GuideSurface* g = doc_->guide()) point_->setText(formatVec3(g->boundingBox().center()));
  refreshCurveLists();
  updateCurveFields();
}

PhaseOnePanel::~PhaseOnePanel() {
  job_.wait();
  if (planeWidget_) planeWidget_->Off();
}

void PhaseOnePanel::setPlaneWidgetVisible(bool on) {
  if (on && !planeWidget_) {
    planeRep_ = vtkSmartPointer<vtkImplicitPlaneRepresentation>::New();
    planeRep_->SetPlaceFactor(1.05);
    planeRep_->OutlineTranslationOff();
    planeRep_->ScaleEnabledOff();
    planeRep_->SetDrawOutline(true);
    planeWidget_ = vtkSmartPointer<vtkImplicitPlaneWidget2>::New();
    planeWidget_->SetInteractor(view_->interactor());
    planeWidget_->SetRepresentation(planeRep_);
    vtkNew<vtkCallbackCommand> cb;
    cb->SetClientData(this);
    cb->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      static_cast<PhaseOnePanel*>(self)->syncFromPlaneWidget();
    });
    planeWidget_->AddObserver(vtkCommand::InteractionEvent, cb);
  }
  if (!planeWidget_) return;
  if (on) {
    setCurveKind(CurveRequest::Kind::PlaneSection);
    if (const GuideSurface* g = doc_->guide()) {
      const BoundingBox& b = g->boundingBox();
      double bounds[6] = {b.min.x(), b.max.x(), b.min.y(), b.max.y(), b.min.z(), b.max.z()};
      planeRep_->PlaceWidget(bounds);
    }
    try {
      const Vec3 o = parseVec3(point_->text(), "point"), n = parseVec3(vector_->text(), "normal");
      planeRep_->SetOrigin(o.x(), o.y(), o.z());
      planeRep_->SetNormal(n.x(), n.y(), n.z());
    } catch (const std::exception&) {
    }
    planeWidget_->On();
  } else {
    planeWidget_->Off();
  }
  if (planeWidgetToggle_->isChecked() != on) planeWidgetToggle_->setChecked(on);
  view_->update();
}

bool PhaseOnePanel::planeWidgetVisible() const { return planeWidget_ && planeWidget_->GetEnabled(); }

void PhaseOnePanel::setWidgetPlane(const Vec3& origin, const Vec3& normal) {
  if (!planeRep_) return;
  planeRep_->SetOrigin(origin.x(), origin.y(), origin.z());
  planeRep_->SetNormal(normal.x(), normal.y(), normal.z());
  syncFromPlaneWidget();
  view_->update();
}

void PhaseOnePanel::syncFromPlaneWidget() {
  double o[3], n[3];
  planeRep_->GetOrigin(o);
  planeRep_->GetNormal(n);
  point_->setText(formatVec3(Vec3(o[0], o[1], o[2])));
  vector_->setText(formatVec3(Vec3(n[0], n[1], n[2])));
}

void PhaseOnePanel::setCurveKind(CurveRequest::Kind k) { curveKind_->setCurrentIndex(static_cast<int>(k)); }
void PhaseOnePanel::setPointText(const QString& t) { point_->setText(t); }
void PhaseOnePanel::setVectorText(const QString& t) { vector_->setText(t); }
void PhaseOnePanel::setPolylineText(const QString& t) { polyline_->setText(t); }
void PhaseOnePanel::setLength(double l) { length_->setValue(l); }
void PhaseOnePanel::setMethod(IntegrationMethod m) { method_->setCurrentIndex(static_cast<int>(m)); }
void PhaseOnePanel::setCurves(int a, int b) {
  curveA_->setCurrentIndex(a);
  curveB_->setCurrentIndex(b);
}
void PhaseOnePanel::setAngleDegrees(double deg) { angle_->setValue(deg); }
bool PhaseOnePanel::isBusy() const { return job_.isRunning(); }

void PhaseOnePanel::refreshCurveLists() {
  for (QComboBox* box : {curveA_, curveB_}) {
    const int keep = box->currentIndex();
    box->clear();
    for (const CurveLayer& c : doc_->curves()) box->addItem(QString::fromStdString(c.name));
    box->setCurrentIndex(std::min(std::max(keep, 0), box->count() - 1));
  }
  if (curveB_->count() > 1 && curveB_->currentIndex() == curveA_->currentIndex()) curveB_->setCurrentIndex(1);
}

void PhaseOnePanel::updateCurveFields() {
  const auto k = static_cast<CurveRequest::Kind>(curveKind_->currentIndex());
  point_->setEnabled(k != CurveRequest::Kind::Polyline);
  vector_->setEnabled(k != CurveRequest::Kind::Polyline);
  length_->setEnabled(k == CurveRequest::Kind::Geodesic);
  polyline_->setEnabled(k == CurveRequest::Kind::Polyline);
  closed_->setEnabled(k == CurveRequest::Kind::Polyline);
  const auto m = static_cast<IntegrationMethod>(method_->currentIndex());
  curveB_->setEnabled(m != IntegrationMethod::ZigZag);
  angle_->setEnabled(m == IntegrationMethod::ZigZag);
  startAt_->setEnabled(m == IntegrationMethod::Cauchy);
}

void PhaseOnePanel::pointPicked(double x, double y, double z) {
  const QString p = formatVec3(Vec3(x, y, z));
  if (static_cast<CurveRequest::Kind>(curveKind_->currentIndex()) == CurveRequest::Kind::Polyline) {
    polyline_->setText(polyline_->text().isEmpty() ? p : polyline_->text() + "; " + p);
  } else {
    point_->setText(p);
  }
  emit message(tr("Picked %1").arg(p));
}

void PhaseOnePanel::finish(const QString& text) {
  lastMessage_ = text;
  result_->setText(text);
  emit message(text);
}

void PhaseOnePanel::runJob(std::function<std::function<void()>()> work) {
  apply_ = std::make_shared<std::function<void()>>([] {});
  auto apply = apply_;
  setEnabled(false);
  emit message(tr("Working…"));
  job_.start([work, apply](const std::atomic<bool>&) { *apply = work(); });
}

void PhaseOnePanel::addCurve() {
  if (isBusy()) return;
  CurveRequest req;
  try {
    req.kind = static_cast<CurveRequest::Kind>(curveKind_->currentIndex());
    if (req.kind == CurveRequest::Kind::Polyline) {
      const auto v = parseNumbers(polyline_->text());
      if (v.size() < 6 || v.size() % 3) throw WireMeshError(ErrorKind::Usage, "a polyline needs at least two points \"x y z; x y z\"");
      for (size_t k = 0; k < v.size(); k += 3) req.points.emplace_back(v[k], v[k + 1], v[k + 2]);
      req.closed = closed_->isChecked();
    } else {
      req.origin = req.near = parseVec3(point_->text(), "point");
      (req.kind == CurveRequest::Kind::PlaneSection ? req.normal : req.direction) = parseVec3(vector_->text(), "vector");
      req.length = length_->value();
    }
    for (double d : parseNumbers(angles_->text())) req.angles.push_back(d * kPi / 180);
  } catch (const std::exception& e) {
    finish(QString::fromStdString(e.what()));
    emit failed(lastMessage_);
    return;
  }
  const DocumentState snapshot{doc_->state().guide, {}, true, {}, {}, doc_->settings(), {}};
  const double ell = doc_->settings().edgeLength;
  Document* doc = doc_;
  QPointer<PhaseOnePanel> self(this);
  runJob([snapshot, req, ell, doc, self]() -> std::function<void()> {
    auto ctx = guideContext(snapshot.guide);
    GuideCurve curve = buildCurve(*ctx->queries, req, ell);
    return [curve, doc, self]() mutable {
      const std::string name = freeLayerName(doc->state(), LayerKind::Curve, "curve");
      const QString text = tr("Added %1: %2, %3 points, length %4%5")
                               .arg(QString::fromStdString(name))
                               .arg(curveKindName(curve.kind))
                               .arg(curve.points.size())
                               .arg(curve.length(), 0, 'g', 5)
                               .arg(curve.closed ? tr(", closed") : QString());
      wm::addCurve(*doc, std::move(curve), name);
      if (self) self->finish(text);
    };
  });
}

void PhaseOnePanel::integrate() {
  if (isBusy()) return;
  IntegrationRequest req;
  req.method = static_cast<IntegrationMethod>(method_->currentIndex());
  req.curveA = curveA_->currentIndex();
  req.curveB = curveB_->currentIndex();
  req.options = integrationOptionsFrom(doc_->settings());
  req.options.angle = angle_->value() * kPi / 180;
  req.options.maxExtent = extent_->value();
  if (req.method == IntegrationMethod::Cauchy && !startAt_->text().trimmed().isEmpty()) {
    try {
      req.options.cauchyAt = parseVec3(startAt_->text(), "start at");
    } catch (const std::exception& e) {
      finish(QString::fromStdString(e.what()));
      emit failed(lastMessage_);
      return;
    }
  }
  DocumentState snapshot{doc_->state().guide, {}, true, {}, doc_->curves(), doc_->settings(), {}};
  Document* doc = doc_;
  QPointer<PhaseOnePanel> self(this);
  runJob([snapshot, req, doc, self]() -> std::function<void()> {
    auto ctx = req.method == IntegrationMethod::Translation ? nullptr : guideContext(snapshot.guide);
    auto result = std::make_shared<IntegrationResult>(runIntegration(snapshot, ctx.get(), req));
    return [result, doc, self]() {
      if (!self) return;
      const std::string name = "net " + std::to_string(doc->nets().size() + 1);
      try {
        addIntegratedNet(*doc, *result, name);
      } catch (const std::exception& e) {
        self->finish(QString::fromStdString(e.what()));
        emit self->failed(self->lastMessage());
        return;
      }
      std::vector<std::pair<Vec3, int>> markers;
      for (const StopMarker& m : result->markers) markers.push_back({m.position, static_cast<int>(m.reason)});
      self->scene_->setStopMarkers(markers);
      QString text = QString::fromStdString(name + ": " + result->summary());
      for (const auto& n : result->notes) text += "\n" + QString::fromStdString(n);
      self->finish(text);
    };
  });
}

}  // namespace wm::ui
