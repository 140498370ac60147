#include "operations/seed_sweep.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QUndoStack>

#include <algorithm>
#include <array>
#include <climits>
#include <atomic>
#include <cmath>
#include <iomanip>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "core/error.h"
#include "core/format.h"
#include "document/commands.h"
#include "document/project_file.h"
#include "fabrication/flat_pattern.h"
#include "io/json_reader.h"
#include "io/mesh_io.h"
#include "operations/document_actions.h"
#include "solvers/backend/optimize_net.h"
#include "spatial/guide_queries.h"

namespace wm {

namespace {

constexpr int kMaxSamples = 1000000;

Vec3 vec3(const JsonReader& r, const QJsonValue& v, const QString& where) {
  if (!v.isArray()) r.fail(where, "expected [x, y, z]");
  const std::vector<double> d = r.doubles(v.toArray(), where);
  if (d.size() != 3) r.fail(where, "expected 3 numbers [x, y, z]");
  return Vec3(d[0], d[1], d[2]);
}

// A unit tangent frame at the guide point: t1 along the world axis least
// aligned with the normal (projected), t2 = n × t1.
std::pair<Vec3, Vec3> tangentFrame(const Vec3& n) {
  const Vec3 ref = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 t1 = (ref - ref.dot(n) * n).normalized();
  return {t1, n.cross(t1)};
}

// Rays cast from beyond the bounding box along the view direction; a grid
// point whose ray misses the guide gives no seed.
std::vector<Vec3> gridSeeds(const GuideQueries& q, int nx, int ny, int axis, double sign) {
  const BoundingBox& b = q.guide().boundingBox();
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  std::vector<Vec3> seeds;
  const double pad = 0.01 * b.diagonal();
  for (int jy = 0; jy < ny; ++jy)
    for (int ix = 0; ix < nx; ++ix) {
      Vec3 o = Vec3::Zero();
      o[u] = b.min[u] + (ix + 0.5) / nx * (b.max[u] - b.min[u]);
      o[v] = b.min[v] + (jy + 0.5) / ny * (b.max[v] - b.min[v]);
      o[axis] = sign > 0 ? b.max[axis] + pad : b.min[axis] - pad;
      Vec3 dir = Vec3::Zero();
      dir[axis] = -sign;
      const SurfacePoint hit = q.bvh().raycast(o, dir);
      if (hit.valid()) seeds.push_back(hit.point);
    }
  return seeds;
}

// "+z" → (2, +1); false for anything else.
bool viewSide(const std::string& from, int* axis, double* sign) {
  if (from.size() != 2 || (from[0] != '+' && from[0] != '-') || std::string("xyz").find(from[1]) == std::string::npos) return false;
  *axis = static_cast<int>(std::string("xyz").find(from[1]));
  *sign = from[0] == '+' ? 1 : -1;
  return true;
}

// Area of a live cell as two triangles.
double cellArea(const ChebyshevNet& net, const NetCell& c) {
  const Vec3 a = net.position(c.v[0]), b = net.position(c.v[1]), d = net.position(c.v[2]), e = net.position(c.v[3]);
  return 0.5 * ((b - a).cross(d - a).norm() + (d - a).cross(e - a).norm());
}

}  // namespace

std::vector<double> singleCoverShares(const ChebyshevNet& net, const std::vector<int>& cells) {
  std::vector<double> share(cells.size(), 1.0);
  const double ell = net.edgeLength();
  if (cells.empty() || !(ell > 0)) return share;
  std::vector<Vec3> centre(cells.size());
  for (size_t k = 0; k < cells.size(); ++k) {
    centre[k] = Vec3::Zero();
    for (int v : net.cells()[cells[k]].v) centre[k] += net.position(v) / 4;
  }
  // A hash of ℓ-sized boxes: the centres within ℓ of a centre are in its box
  // or the 26 around it.
  auto key = [&](const Vec3& p) {
    return std::array<long long, 3>{static_cast<long long>(std::floor(p.x() / ell)), static_cast<long long>(std::floor(p.y() / ell)),
                                    static_cast<long long>(std::floor(p.z() / ell))};
  };
  std::map<std::array<long long, 3>, std::vector<int>> boxes;
  for (size_t k = 0; k < cells.size(); ++k)
    if (isFinite(centre[k])) boxes[key(centre[k])].push_back(static_cast<int>(k));
  for (size_t k = 0; k < cells.size(); ++k) {
    if (!isFinite(centre[k])) continue;  // no box (and a NaN has no integer box index)
    const NetCell& c = net.cells()[cells[k]];
    const auto b = key(centre[k]);
    bool covered = false;
    for (long long dx = -1; dx <= 1 && !covered; ++dx)
      for (long long dy = -1; dy <= 1 && !covered; ++dy)
        for (long long dz = -1; dz <= 1 && !covered; ++dz) {
          const auto it = boxes.find({b[0] + dx, b[1] + dy, b[2] + dz});
          if (it == boxes.end()) continue;
          for (int o : it->second) {
            const NetCell& d = net.cells()[cells[o]];
            if (std::max(std::abs(d.i - c.i), std::abs(d.j - c.j)) <= 2) continue;
            if ((centre[o] - centre[k]).squaredNorm() < ell * ell) {
              covered = true;
              break;
            }
          }
        }
    if (covered) share[k] = 0.5;
  }
  return share;
}

namespace {

double targetArea(const GuideSurface& g, const std::optional<BoundingBox>& box) {
  double area = 0;
  for (int f = 0; f < g.faceCount(); ++f) {
    const auto t = g.faceVertices(f);
    const Vec3 a = g.position(t[0]), b = g.position(t[1]), c = g.position(t[2]);
    if (box && box->distanceTo((a + b + c) / 3) > 0) continue;  // centroid outside the target
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  return area;
}

// The sample's start curves on its own copy of the design.
DocumentState withStartCurves(const SweepPlan& plan, const GuideQueries& q, int index, Vec3* seedOut, double* angleOut) {
  const int nA = static_cast<int>(plan.anglesDeg.size());
  const Vec3 near = plan.seeds.at(index / nA);
  const double theta = plan.anglesDeg.at(index % nA) * kPi / 180;
  const SurfacePoint foot = q.closestPoint(near);
  if (!foot.valid()) throw WireMeshError(ErrorKind::Usage, "the seed is not near the guide");
  const Vec3 seed = foot.point;
  const Vec3 n = q.guide().faceNormal(foot.face);
  if (seedOut) *seedOut = seed;
  if (angleOut) *angleOut = plan.anglesDeg[index % nA];
  DocumentState s = sweepBase(plan.design);
  const double ell = s.settings.edgeLength;
  auto section = [&](const Vec3& normal, const char* name) {
    CurveRequest c;
    c.kind = CurveRequest::Kind::PlaneSection;
    c.origin = seed;
    c.normal = normal;
    c.near = seed;
    s.curves.push_back(CurveLayer{name, buildCurve(q, c, ell), true});
  };
  const auto [t1, t2] = tangentFrame(n);
  if (plan.method == IntegrationMethod::Cauchy) {
    // Two plane sections through the seed, each holding the normal and a
    // start direction: θ and θ + the crossing angle.
    const double phi = plan.crossingDeg * kPi / 180;
    const Vec3 d1 = std::cos(theta) * t1 + std::sin(theta) * t2, d2 = std::cos(theta + phi) * t1 + std::sin(theta + phi) * t2;
    section(n.cross(d1).normalized(), "sweep i");
    section(n.cross(d2).normalized(), "sweep j");
  } else {
    // One loop: the section through the seed whose plane normal is the axis
    // tilted by θ about the tangent perpendicular to it.
    const Vec3 axis = plan.axis.normalized();
    Vec3 tilt = axis.cross(n);
    if (tilt.norm() < 1e-9) tilt = t1;
    tilt.normalize();
    const Vec3 normal = std::cos(theta) * axis + std::sin(theta) * tilt.cross(axis);
    section(normal, "sweep loop");
  }
  return s;
}

IntegrationRequest requestFor(const SweepPlan& plan, const DocumentState& s) {
  IntegrationRequest r;
  r.method = plan.method;
  r.curveA = 0;
  r.curveB = plan.method == IntegrationMethod::Cauchy ? 1 : 0;
  r.options = integrationOptionsFrom(s.settings);
  return r;
}

// The net of a sample on its design (optimized when the plan says so).
ChebyshevNet sampleNet(const SweepPlan& plan, const GuideContext* ctx, DocumentState& s) {
  ChebyshevNet net = runIntegration(s, ctx, requestFor(plan, s)).net;
  if (plan.optimizeIterations > 0 && net.liveCellCount() > 0) {
    s.nets.push_back(NetLayer{"sweep", net, true});
    OptimizeRequest o = optimizeRequestFrom(s.settings, static_cast<int>(s.nets.size()) - 1);
    o.solver.maxIterations = plan.optimizeIterations;
    o.solver.threads = 1;  // the sweep runs samples side by side
    net = runOptimization(s, o).net;
    s.nets.pop_back();
  }
  return net;
}

}  // namespace

std::vector<Vec3> sweepGridSeeds(const std::shared_ptr<GuideSurface>& guide, int nx, int ny, const std::string& from) {
  int axis = 2;
  double sign = 1;
  if (!viewSide(from, &axis, &sign)) throw WireMeshError(ErrorKind::Usage, "sweep: seen from '" + from + "'? (+x, -x, +y, -y, +z or -z)");
  if (nx < 1 || ny < 1 || nx > 1000 || ny > 1000) throw WireMeshError(ErrorKind::Usage, "sweep: a seed grid is 1…1000 each way");
  return gridSeeds(*guideContext(guide)->queries, nx, ny, axis, sign);
}

DocumentState sweepBase(const DocumentState& design) {
  DocumentState s;
  s.guide = design.guide;
  s.guideSource = design.guideSource;
  s.guideVisible = design.guideVisible;
  s.settings = design.settings;
  s.weights = design.weights;
  return s;
}

SweepPlan readSweepPlan(const QString& path) {
  QFile f(path);
  if (!f.exists()) throw WireMeshError(ErrorKind::Io, (path + ": no such file").toStdString());
  if (f.size() > (16 << 20)) throw WireMeshError(ErrorKind::Parse, (path + ": larger than a sweep plan may be (16 MiB)").toStdString());
  if (!f.open(QIODevice::ReadOnly)) throw WireMeshError(ErrorKind::Io, (path + ": cannot be read").toStdString());
  QJsonParseError err;
  const QJsonDocument json = QJsonDocument::fromJson(f.readAll(), &err);
  const JsonReader r(path);
  if (err.error != QJsonParseError::NoError || !json.isObject())
    r.fail({}, QStringLiteral("not a valid JSON sweep plan (%1)").arg(err.error != QJsonParseError::NoError ? err.errorString() : "top level is not an object"));
  const QJsonObject o = json.object();
  const QDir base = QFileInfo(path).absoluteDir();
  SweepPlan plan;
  plan.file = path;
  if (o.contains("project")) {
    plan.design = loadProject(base.absoluteFilePath(r.string(o, {}, "project")));
  } else if (o.contains("guide")) {
    Document doc;
    GuideImportOptions options;
    if (o.contains("unit")) options.unit = lengthUnitOrThrow(r.string(o, {}, "unit").toStdString(), path.toStdString() + ": unit");
    importGuide(doc, base.absoluteFilePath(r.string(o, {}, "guide")).toStdString(), nullptr, false, nullptr, options);
    plan.design = doc.state();
  } else {
    r.fail({}, "needs a 'project' (a .wmd) or a 'guide' (a mesh) to sweep on");
  }
  if (!plan.design.guide) r.fail({}, "the design has no guide to sweep on");
  DesignSettings& st = plan.design.settings;
  st.edgeLength = r.numberOr(o, {}, "edgeLength", st.edgeLength);
  if (!(st.edgeLength > 0)) r.fail("edgeLength", "must be positive");
  if (o.contains("shearLimitDeg")) st.shearLimit = r.number(o, {}, "shearLimitDeg") * kPi / 180;
  const QString tool = r.string(o, {}, "tool", "cauchy");
  if (tool == "cauchy") plan.method = IntegrationMethod::Cauchy;
  else if (tool == "zigzag") plan.method = IntegrationMethod::ZigZag;
  else r.fail("tool", "expected \"cauchy\" or \"zigzag\", not \"" + tool + "\"");
  plan.crossingDeg = r.numberOr(o, {}, "crossingDeg", 90);
  if (!(plan.crossingDeg > 0 && plan.crossingDeg < 180)) r.fail("crossingDeg", "must lie strictly between 0 and 180");
  if (o.contains("axis")) plan.axis = vec3(r, o.value("axis"), "axis");
  if (!(plan.axis.norm() > 0)) r.fail("axis", "must not be zero");
  plan.optimizeIterations = o.contains("optimize") ? r.integer(o, {}, "optimize") : 0;
  if (plan.optimizeIterations < 0 || plan.optimizeIterations > 100000) r.fail("optimize", "expected 0…100000 iterations");
  if (o.contains("target")) {
    const std::vector<double> t = r.doubles(r.array(o, {}, "target"), "target");
    if (t.size() != 6) r.fail("target", "expected [x0, y0, z0, x1, y1, z1]");
    BoundingBox box;
    box.extend(Vec3(t[0], t[1], t[2]));
    box.extend(Vec3(t[3], t[4], t[5]));
    plan.target = box;
  }
  // Angles: a list, or {"from", "to", "count"} evenly (both ends included).
  const QJsonValue angles = o.value("angles");
  if (angles.isArray()) {
    plan.anglesDeg = r.doubles(angles.toArray(), "angles");
  } else if (angles.isObject()) {
    const QJsonObject a = angles.toObject();
    const double from = r.numberOr(a, "angles", "from", 0), to = r.numberOr(a, "angles", "to", 90);
    const int count = r.integer(a, "angles", "count");
    if (count < 1 || count > 3600) r.fail("angles.count", "expected 1…3600");
    for (int k = 0; k < count; ++k) plan.anglesDeg.push_back(count == 1 ? from : from + (to - from) * k / (count - 1));
  } else if (angles.isUndefined()) {
    plan.anglesDeg = {0};
  } else {
    r.fail("angles", "expected a list of degrees or {\"from\", \"to\", \"count\"}");
  }
  if (plan.anglesDeg.empty()) r.fail("angles", "needs at least one angle");
  // Seeds: {"grid": [nx, ny], "from": "+z"} or {"points": [[x, y, z], …]}.
  const QJsonObject seeds = r.object(o, {}, "seeds");
  if (seeds.contains("points")) {
    const QJsonArray pts = r.array(seeds, "seeds", "points");
    for (qsizetype k = 0; k < pts.size(); ++k) plan.seeds.push_back(vec3(r, pts[k], QStringLiteral("seeds.points[%1]").arg(k)));
  } else if (seeds.contains("grid")) {
    const std::vector<int> g = r.ints(r.array(seeds, "seeds", "grid"), "seeds.grid");
    if (g.size() != 2 || g[0] < 1 || g[1] < 1 || g[0] > 1000 || g[1] > 1000) r.fail("seeds.grid", "expected [nx, ny], each 1…1000");
    int axis = 2;
    double sign = 1;
    if (!viewSide(r.string(seeds, "seeds", "from", "+z").toStdString(), &axis, &sign))
      r.fail("seeds.from", "expected one of +x, -x, +y, -y, +z, -z");
    plan.seeds = gridSeeds(*guideContext(plan.design.guide)->queries, g[0], g[1], axis, sign);
  } else {
    r.fail("seeds", "expected 'grid' or 'points'");
  }
  if (plan.seeds.empty()) r.fail("seeds", "no seed lies on the guide (a grid seen from the other side?)");
  if (static_cast<long long>(plan.seeds.size()) * static_cast<long long>(plan.anglesDeg.size()) > kMaxSamples)
    r.fail({}, "more than a million samples; split the plan");
  return plan;
}

std::vector<SweepSample> runSweep(const SweepPlan& plan, int shard, int shards, int threads,
                                  const std::function<bool(int, int)>& progress) {
  if (shards < 1 || shard < 1 || shard > shards)
    throw WireMeshError(ErrorKind::Usage, "sweep: shard " + std::to_string(shard) + "/" + std::to_string(shards) +
                                              " does not exist (K/N with 1 ≤ K ≤ N)");
  const auto ctx = guideContext(plan.design.guide);
  const GuideQueries& q = *ctx->queries;
  const double target = targetArea(*plan.design.guide, plan.target);
  std::vector<int> mine;
  for (int k = shard - 1; k < plan.sampleCount(); k += shards) mine.push_back(k);
  std::vector<SweepSample> out(mine.size());
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min<int>(threads, std::max<size_t>(1, mine.size()));
  std::atomic<int> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::mutex report;
  auto work = [&] {
    for (int k; !stop && (k = next++) < static_cast<int>(mine.size());) {
      SweepSample& s = out[k];
      s.index = mine[k];
      try {
        DocumentState d = withStartCurves(plan, q, s.index, &s.seed, &s.angleDeg);
        const ChebyshevNet net = sampleNet(plan, ctx.get(), d);
        const double limit = d.settings.shearLimit;
        double sumShear = 0;
        int corners = 0;
        std::vector<int> within;  // the live cells within γmax
        for (const NetCell& c : net.cells()) {
          if (!c.live) continue;
          ++s.liveCells;
          const int index = static_cast<int>(&c - net.cells().data());
          double peak = 0;
          for (double g : net.cornerShear(index)) {
            peak = std::max(peak, std::abs(g));
            sumShear += std::abs(g);
            ++corners;
          }
          s.peakShearDeg = std::max(s.peakShearDeg, peak * 180 / kPi);
          if (peak <= limit * (1 + 1e-9)) within.push_back(index);
        }
        const std::vector<double> share = singleCoverShares(net, within);
        for (size_t k = 0; k < within.size(); ++k) {
          const NetCell& c = net.cells()[within[k]];
          const double a = share[k] * cellArea(net, c);
          s.coveredArea += a;
          if (plan.target) {
            Vec3 mid = Vec3::Zero();
            for (int v : c.v) mid += net.position(v) / 4;
            if (plan.target->distanceTo(mid) > 0) continue;
          }
          s.targetFraction += a;
        }
        s.targetFraction = target > 0 ? std::min(1.0, s.targetFraction / target) : 0;
        s.meanShearDeg = corners ? sumShear / corners * 180 / kPi : 0;
        const SheetExtent e = sheetExtent(net);
        s.sheetWidth = e.width() * net.edgeLength();
        s.sheetHeight = e.height() * net.edgeLength();
        if (s.liveCells == 0) s.status = "no cells";
      } catch (const WireMeshError& e) {
        s.status = e.what();
        std::replace(s.status.begin(), s.status.end(), ',', ';');  // one CSV field
        std::replace(s.status.begin(), s.status.end(), '\n', ' ');
      }
      const int n = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(report);
        if (!progress(n, static_cast<int>(mine.size()))) stop = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (stop) throw WireMeshError(ErrorKind::Cancelled, "sweep: stopped");
  return out;
}

DocumentState sampleDesign(const SweepPlan& plan, int index) {
  if (index < 0 || index >= plan.sampleCount())
    throw WireMeshError(ErrorKind::Usage, "sweep: there is no sample " + std::to_string(index) + " (the plan has " +
                                              std::to_string(plan.sampleCount()) + ")");
  const auto ctx = guideContext(plan.design.guide);
  DocumentState s = withStartCurves(plan, *ctx->queries, index, nullptr, nullptr);
  const ChebyshevNet net = sampleNet(plan, ctx.get(), s);
  s.nets.push_back(NetLayer{"sample " + std::to_string(index), net, true});
  return s;
}

namespace {

// The guide is immutable and shared: the same object, or the sweep was made
// on another (or a rescaled) guide and its seeds mean nothing here.
void checkSweepGuide(const Document& doc, const SweepPlan& plan) {
  if (doc.state().guide != plan.design.guide)
    throw WireMeshError(ErrorKind::Usage, "sweep: the design's guide changed since the seeds were explored; explore them again");
}

}  // namespace

int useSweepSample(Document& doc, const SweepPlan& plan, int index) {
  checkSweepGuide(doc, plan);
  return addSweepSample(doc, plan, index, sampleDesign(plan, index));  // may throw: the document is untouched
}

int addSweepSample(Document& doc, const SweepPlan& plan, int index, DocumentState s) {
  checkSweepGuide(doc, plan);
  doc.undoStack()->beginMacro(QString("Use the seed of sample %1").arg(index));
  auto taken = [](const auto& layers, const std::string& name) {
    return std::any_of(layers.begin(), layers.end(), [&](const auto& l) { return l.name == name; });
  };
  for (CurveLayer& c : s.curves) {
    if (taken(doc.curves(), c.name)) c.name = freeLayerName(doc.state(), LayerKind::Curve, c.name);
    doc.push(new AddCurveCommand(&doc, std::move(c)));
  }
  NetLayer net = std::move(s.nets.back());
  if (taken(doc.nets(), net.name)) net.name = freeLayerName(doc.state(), LayerKind::Net, net.name);
  doc.push(new AddNetCommand(&doc, std::move(net)));
  doc.undoStack()->endMacro();
  return static_cast<int>(doc.nets().size()) - 1;
}

std::vector<std::pair<Vec3, double>> seedShares(const std::vector<SweepSample>& samples) {
  std::map<std::array<double, 3>, std::pair<Vec3, double>> perSeed;  // ordered: the same map on every run
  for (const SweepSample& s : samples) {
    auto& e = perSeed[{s.seed.x(), s.seed.y(), s.seed.z()}];
    e.first = s.seed;
    e.second = std::max(e.second, s.status == "ok" ? s.targetFraction : 0.0);
  }
  std::vector<std::pair<Vec3, double>> out;
  out.reserve(perSeed.size());
  for (auto& [key, v] : perSeed) out.push_back(v);
  return out;
}

int bestSample(const std::vector<SweepSample>& samples) {
  int best = -1;
  for (size_t k = 0; k < samples.size(); ++k)
    if (samples[k].status == "ok" && (best < 0 || samples[k].coveredArea > samples[best].coveredArea)) best = static_cast<int>(k);
  return best;
}

namespace {
const char* kCsvHeader = "index,seed_x,seed_y,seed_z,angle_deg,status,live_cells,covered_area,target_fraction,peak_shear_deg,mean_shear_deg,sheet_width,sheet_height";
}

std::string sweepCsv(const std::vector<SweepSample>& samples) {
  std::ostringstream o;
  o.precision(17);
  o << kCsvHeader << "\n";
  for (const SweepSample& s : samples)
    o << s.index << ',' << s.seed.x() << ',' << s.seed.y() << ',' << s.seed.z() << ',' << s.angleDeg << ',' << s.status << ','
      << s.liveCells << ',' << s.coveredArea << ',' << s.targetFraction << ',' << s.peakShearDeg << ',' << s.meanShearDeg << ','
      << s.sheetWidth << ',' << s.sheetHeight << "\n";
  return o.str();
}

std::vector<SweepSample> parseSweepCsv(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kCsvHeader)
    throw WireMeshError(ErrorKind::Parse, source + ": line 1: not a sweep result (expected the header " + kCsvHeader + ")");
  std::vector<SweepSample> out;
  for (int lineNo = 2; std::getline(in, line); ++lineNo) {
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    if (f.size() != 13) throw WireMeshError(ErrorKind::Parse, source + ": line " + std::to_string(lineNo) + ": expected 13 fields");
    // Numbers as written (17 digits, no locale), read the same way on any machine.
    SweepSample s;
    long long index = 0, cells = 0;
    constexpr int kNumeric[10] = {1, 2, 3, 4, 7, 8, 9, 10, 11, 12};  // the fields that are reals
    double v[10];
    bool ok = parseInteger(f[0], &index) && parseInteger(f[6], &cells) && index >= 0 && index <= INT_MAX && cells >= 0 && cells <= INT_MAX;
    for (int k = 0; ok && k < 10; ++k) ok = parseDouble(f[kNumeric[k]], &v[k]);
    if (!ok) throw WireMeshError(ErrorKind::Parse, source + ": line " + std::to_string(lineNo) + ": a field is not a number");
    s.index = static_cast<int>(index);
    s.seed = Vec3(v[0], v[1], v[2]);
    s.angleDeg = v[3];
    s.status = f[5];
    s.liveCells = static_cast<int>(cells);
    s.coveredArea = v[4];
    s.targetFraction = v[5];
    s.peakShearDeg = v[6];
    s.meanShearDeg = v[7];
    s.sheetWidth = v[8];
    s.sheetHeight = v[9];
    out.push_back(s);
  }
  return out;
}

std::vector<SweepSample> mergeSweeps(const std::vector<std::vector<SweepSample>>& parts) {
  std::map<int, SweepSample> all;
  for (const auto& p : parts)
    for (const SweepSample& s : p)
      if (!all.emplace(s.index, s).second)
        throw WireMeshError(ErrorKind::Validation, "sweep merge: sample " + std::to_string(s.index) + " is in two parts (the same shard twice?)");
  std::vector<SweepSample> out;
  out.reserve(all.size());
  for (auto& [k, s] : all) out.push_back(s);
  return out;
}

}  // namespace wm
