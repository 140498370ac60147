#include "analysis/analysis_json.h"

#include <QDateTime>
#include <QJsonArray>

namespace wm {
namespace {

constexpr double kDeg = 180 / kPi;

QJsonObject totalsJson(const CurvatureTotals& t) {
  return {{"total", t.total}, {"positive", t.positive}, {"negative", t.negative}, {"absolute", t.absolute}};
}

QJsonObject histogramJson(const Histogram& h) {
  QJsonArray counts, pct;
  for (int c : h.counts) counts.append(c);
  for (double p : h.percentiles) pct.append(p);
  return {{"lo", h.lo}, {"hi", h.hi}, {"counts", counts}, {"total", h.total}, {"mean", h.mean}, {"min", h.min}, {"max", h.max},
          {"percentiles50_90_95_99", pct}};
}

QJsonArray rectJson(const ParamRect& r) { return {r.i0, r.j0, r.i1, r.j1}; }
QString q(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

AnalysisMeta analysisMeta(const DocumentState& state, int net, const std::string& project, const std::string& softwareVersion) {
  AnalysisMeta m;
  m.project = project;
  if (net >= 0 && net < static_cast<int>(state.nets.size())) {
    m.netIndex = net;
    m.netName = state.nets[net].name;
  }
  if (state.guide) {
    m.guide = state.guide->sourceName();
    m.unit = state.guide->unit();
  }
  // The net's own ℓ: the settings' is only what the next new net gets.
  m.edgeLength = m.netIndex >= 0 ? state.nets[net].net.edgeLength() : state.settings.edgeLength;
  m.shearLimit = state.settings.shearLimit;
  m.softwareVersion = softwareVersion;
  m.generated = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
  return m;
}

QJsonObject analysisJson(const AnalysisResult& r, const AnalysisMeta& meta) {
  QJsonObject root{{"format", "wiremesh-analysis"}, {"version", kAnalysisSchemaVersion}};
  QJsonObject design{{"project", q(meta.project)},
                     {"guide", q(meta.guide)},
                     {"edgeLength", meta.edgeLength},
                     {"unit", q(meta.unit)},
                     {"shearLimitDeg", meta.shearLimit * kDeg},
                     {"software", q(meta.softwareVersion)},
                     {"generated", q(meta.generated)}};
  if (meta.netIndex >= 0) design["net"] = QJsonObject{{"index", meta.netIndex}, {"name", q(meta.netName)}};
  root["design"] = design;

  const CurvatureBudget& b = r.budget;
  QJsonObject budget{{"guide", totalsJson(b.guide)},
                     {"hazzidakisBudget", b.hazzidakisBudget},
                     {"shearBudget", b.shearBudget},
                     {"fractionOfHazzidakis", b.fractionOfHazzidakis},
                     {"fractionOfShearBudget", b.fractionOfShearBudget}};
  if (b.domainCorners) {
    QJsonObject domain{{"corners", static_cast<qint64>(*b.domainCorners)},
                       {"axisAlignedRectangle", b.domainIsRectangle},
                       {"shearBound", b.domainShearBound},
                       {"hazzidakisBound", b.domainHazzidakisBound}};
    // null for a domain without corners: its bound is ∫K = 0 itself.
    domain["fractionUsed"] = b.fractionOfDomainBound ? QJsonValue(*b.fractionOfDomainBound) : QJsonValue();
    budget["netDomain"] = domain;
  }
  if (b.covered) budget["underTheNet"] = totalsJson(*b.covered);
  if (b.region) budget["region"] = totalsJson(*b.region);
  if (b.net)
    budget["net"] = QJsonObject{{"covered", b.net->covered},
                                {"vertexDefects", QJsonObject{{"total", b.net->total},
                                                              {"positive", b.net->positive},
                                                              {"negative", b.net->negative},
                                                              {"interiorVertices", b.net->interiorVertices}}},
                                {"cellDeficit", b.net->cellDeficit},
                                {"boundaryTurning", b.net->boundaryTurning},
                                {"boundaryVertices", b.net->boundaryVertices}};
  root["curvatureBudget"] = budget;

  if (r.hazzidakis) {
    const HazzidakisCheck& h = *r.hazzidakis;
    QJsonArray corners;
    for (double c : h.cornerAngles) corners.append(c * kDeg);
    QJsonObject block{{"cells", h.rect.width() * h.rect.height()}, {"area", h.blockArea}, {"netCovered", h.blockNetCurvature}};
    QJsonObject dual{{"area", h.dualArea}, {"twoPiMinusSumAlpha", h.hazzidakis}};
    if (h.guideCurvatureCells) {
      block["guideCurvature"] = *h.guideCurvatureCells;
      dual["guideCurvature"] = *h.guideCurvatureDual;
      dual["guideResidual"] = h.guideResidual;
      block["guideVertices"] = h.guideVertices;
    }
    root["hazzidakis"] = QJsonObject{{"rect", rectJson(h.rect)},
                                     {"cornerAnglesDeg", corners},
                                     {"block", block},
                                     {"dualRectangle", dual},
                                     {"netVertexDefects", h.netCurvature},
                                     {"skewTerm", h.skewTerm},
                                     {"identityResidual", h.identityResidual},
                                     {"curvatureUsed", h.curvatureUsed},
                                     {"realizable", h.realizable},
                                     {"realizableWithinShearLimit", h.realizableWithinShearLimit},
                                     {"blockMaxShearDeg", h.blockMaxShear * kDeg},
                                     {"contradictedByTheNet", h.contradictedByTheNet},
                                     {"verdict", q(h.verdict)}};
  } else if (!r.hazzidakisError.empty()) {
    root["hazzidakisNote"] = q(r.hazzidakisError);
  }

  if (r.distributions) {
    const NetDistributions& d = *r.distributions;
    root["distributions"] = QJsonObject{{"shearDeg", histogramJson(d.shear)},
                                        {"deviation", histogramJson(d.deviationHistogram)},
                                        {"maxEdgeError", d.maxEdgeError},
                                        {"meanEdgeError", d.meanEdgeError},
                                        {"cornersOverLimit", d.cornersOverLimit},
                                        {"corners", d.corners},
                                        {"maxShearViolationDeg", d.maxShearViolationDeg}};
  }
  if (r.selfIntersections) {
    const SelfIntersectionReport& si = *r.selfIntersections;
    QJsonArray list;
    for (size_t k = 0; k < si.pairs.size(); ++k) {
      const Vec3& at = si.locations[k];
      const auto& ij = si.ij[k];
      list.append(QJsonObject{{"cells", QJsonArray{si.pairs[k].first, si.pairs[k].second}},
                              {"ij", QJsonArray{QJsonArray{ij[0], ij[1]}, QJsonArray{ij[2], ij[3]}}},
                              {"at", QJsonArray{at.x(), at.y(), at.z()}}});
    }
    root["selfIntersections"] = QJsonObject{{"pairs", static_cast<int>(si.pairs.size())}, {"cells", si.cells}, {"list", list}};
    root["parametricOverlapCells"] = r.parametricOverlapCells;
  }
  if (r.stationarity) {
    const Stationarity& st = *r.stationarity;
    QJsonArray unbalanced;
    for (int v : st.mostUnbalanced) unbalanced.append(v);
    root["stationarity"] = QJsonObject{{"unbalancedForceRelative", st.relative()},
                                       {"heldCorners", st.heldCorners},
                                       {"heldContacts", st.heldContacts},
                                       {"worstVertexIJ", st.worstVertex >= 0 ? QJsonValue(QJsonArray{st.worstI, st.worstJ}) : QJsonValue()},
                                       {"shareOnTheMostUnbalancedOnePercent", st.topPercentShare},
                                       {"mostUnbalancedVertices", unbalanced},
                                       // as compare's: the run's crossing guard, where the net is its result
                                       {"guardHeldVertices", st.guardHeld},
                                       {"unbalancedWithGuardHeldPinned",
                                        st.guardHeld > 0 ? QJsonValue(st.guardPinnedRelative) : QJsonValue()}};
  } else if (!r.stationarityError.empty()) {
    root["stationarityNote"] = q(r.stationarityError);
  }
  if (r.table1) {
    const Table1Row& t = *r.table1;
    root["table1"] = QJsonObject{{"vertices", t.vertices},   {"K", t.curvature},   {"shearLimitDeg", t.shearLimitDeg},
                                 {"edgeLength", t.edgeLength}, {"cells", t.cells}, {"sheetWidth", t.sheetWidth},
                                 {"sheetHeight", t.sheetHeight}};
  }
  if (r.scanAsked) root["scan"] = r.scanned ? QJsonValue(rectJson(*r.scanned)) : QJsonValue();
  return root;
}

}  // namespace wm
