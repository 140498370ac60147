#include "design/integration.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <queue>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "core/error.h"
#include "core/guide_surface.h"
#include "core/param_index.h"
#include "design/curve_tools.h"
#include "spatial/guide_queries.h"

namespace wm {
namespace {

// Cell corner offsets in the documented order v0..v3.
constexpr int kCorner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};

// Grows a net from initial vertices and cells by completing cells with three
// known corners, breadth first (one wavefront generation at a time).
class NetGrower {
 public:
  using FrontOf = std::function<int(int i, int j)>;

  NetGrower(const GuideQueries* q, const IntegrationOptions& opt, ChebyshevNet net, std::vector<std::string> frontNames,
            FrontOf frontOf)
      : q_(q), opt_(opt), net_(std::move(net)), frontOf_(std::move(frontOf)) {
    for (auto& n : frontNames) fronts_.push_back(FrontReport{n, 0, {}});
  }

  int vertexAt(int i, int j) const {
    const auto c = net_.canonicalParams(i, j);
    auto it = vertex_.find(pairKey(c[0], c[1]));
    return it == vertex_.end() ? -1 : it->second;
  }

  int addVertex(const Vec3& p, int i, int j, int generation) {
    const auto c = net_.canonicalParams(i, j);
    const int v = net_.addVertex(p, c[0], c[1]);
    vertex_[pairKey(c[0], c[1])] = v;
    generation_.push_back(generation);
    return v;
  }

  // Adds cell (i, j) if all four corners exist; returns whether it did.
  bool addCellIfComplete(int i, int j) {
    const auto c = net_.canonicalParams(i, j);
    if (attempted_.count(pairKey(c[0], c[1]))) return false;
    std::array<int, 4> v{};
    for (int k = 0; k < 4; ++k)
      if ((v[k] = vertexAt(i + kCorner[k][0], j + kCorner[k][1])) < 0) return false;
    attempted_.insert(pairKey(c[0], c[1]));
    net_.addCell(v, c[0], c[1]);
    return true;
  }

  void seedAround(int i, int j, int generation) {
    for (int di = -1; di <= 0; ++di)
      for (int dj = -1; dj <= 0; ++dj) queue_.push({generation, i + di, j + dj});
  }

  void run(const ProgressCallback& progress) {
    int processed = 0;
    while (!queue_.empty()) {
      const Item item = queue_.top();
      queue_.pop();
      tryCell(item.i, item.j);
      if (progress && (++processed % 2000) == 0 && !progress(std::min(0.99, processed / 1e6)))
        throw WireMeshError(ErrorKind::Cancelled, "integration: cancelled");
    }
  }

  IntegrationResult finish(std::vector<std::string> notes) {
    IntegrationResult r{std::move(net_), std::move(fronts_), std::move(markers_), std::move(notes)};
    return r;
  }

  ChebyshevNet& net() { return net_; }

 private:
  struct Item {
    int generation, i, j;
    bool operator<(const Item& o) const {  // min-heap by generation, then (i, j)
      if (generation != o.generation) return generation > o.generation;
      if (i != o.i) return i > o.i;
      return j > o.j;
    }
  };

  void stop(FrontStop reason, int i, int j, const Vec3& where) {
    const int f = frontOf_(i, j);
    if (f >= 0 && f < static_cast<int>(fronts_.size())) ++fronts_[f].stops[reason];
    markers_.push_back({reason, f, i, j, where});
  }

  double cornerShear(const Vec3& p, const Vec3& a, const Vec3& b) const {
    return std::abs(kPi / 2 - angleBetween(a - p, b - p));
  }

  void tryCell(int i, int j) {
    const auto c = net_.canonicalParams(i, j);
    if (attempted_.count(pairKey(c[0], c[1]))) return;
    std::array<int, 4> v{};
    int unknown = -1, known = 0;
    for (int k = 0; k < 4; ++k) {
      v[k] = vertexAt(i + kCorner[k][0], j + kCorner[k][1]);
      if (v[k] >= 0) ++known;
      else unknown = k;
    }
    if (known < 3) return;
    attempted_.insert(pairKey(c[0], c[1]));
    const int front = frontOf_(i + kCorner[std::max(unknown, 0)][0], j + kCorner[std::max(unknown, 0)][1]);
    if (known == 4) {
      // Fronts met (around a cylinder, or two quadrants): accept the cell if it is a rhombus.
      for (int k = 0; k < 4; ++k) {
        const double e = (net_.position(v[k]) - net_.position(v[(k + 1) % 4])).norm();
        if (std::abs(e - opt_.edgeLength) > 1e-6 * opt_.edgeLength) {
          stop(FrontStop::SeamMismatch, i, j, net_.position(v[0]));
          return;
        }
      }
      net_.addCell(v, c[0], c[1]);
      if (front >= 0 && front < static_cast<int>(fronts_.size())) ++fronts_[front].cells;
      return;
    }
    const int opposite = (unknown + 2) % 4, adj1 = (unknown + 1) % 4, adj2 = (unknown + 3) % 4;
    const Vec3 p = net_.position(v[opposite]), p1 = net_.position(v[adj1]), p2 = net_.position(v[adj2]);
    const Vec3 predicted = p1 + p2 - p;
    const int ui = i + kCorner[unknown][0], uj = j + kCorner[unknown][1];
    const int gen = 1 + std::max({generation_[v[opposite]], generation_[v[adj1]], generation_[v[adj2]]});
    if (gen > opt_.maxExtent) {
      stop(FrontStop::ExtentReached, ui, uj, predicted);
      return;
    }
    // (ii) the three known points already violate the shear limit at p.
    if (opt_.respectShearLimit && cornerShear(p, p1, p2) > opt_.shearLimit + 1e-12) {
      stop(FrontStop::ShearLimit, ui, uj, predicted);
      return;
    }
    Vec3 p3;
    if (q_) {
      const auto hit = completeRhombusOnGuide(*q_, p, p1, p2, opt_.edgeLength);
      if (!hit) {
        // (iii) vs (i): did the front run off the guide, or did the circle miss it?
        const SurfacePoint near = q_->closestPoint(predicted);
        stop(q_->onBoundary(near, 1e-6) ? FrontStop::GuideBoundary : FrontStop::NoIntersection, ui, uj, predicted);
        return;
      }
      p3 = hit->point;
    } else {
      p3 = predicted;  // translation surface: the planar rhombus
    }
    if (opt_.respectShearLimit) {
      const double worst = std::max({cornerShear(p3, p1, p2), cornerShear(p1, p, p3), cornerShear(p2, p, p3)});
      if (worst > opt_.shearLimit + 1e-12) {
        stop(FrontStop::ShearLimit, ui, uj, p3);
        return;
      }
    }
    v[unknown] = addVertex(p3, ui, uj, gen);
    net_.addCell(v, c[0], c[1]);
    if (front >= 0 && front < static_cast<int>(fronts_.size())) ++fronts_[front].cells;
    seedAround(ui, uj, gen);
  }

  const GuideQueries* q_;
  IntegrationOptions opt_;
  ChebyshevNet net_;
  FrontOf frontOf_;
  std::vector<FrontReport> fronts_;
  std::vector<StopMarker> markers_;
  std::unordered_map<std::uint64_t, int> vertex_;
  std::unordered_set<std::uint64_t> attempted_;
  std::vector<int> generation_;
  std::priority_queue<Item> queue_;
};

void validateOptions(const IntegrationOptions& o) {
  if (!(o.edgeLength > 0) || !std::isfinite(o.edgeLength))
    throw WireMeshError(ErrorKind::Usage, "integration: edge length ℓ must be positive");
  if (!(o.shearLimit > 0 && o.shearLimit < kPi / 2))
    throw WireMeshError(ErrorKind::Usage, "integration: shear limit γmax must lie in (0°, 90°)");
  if (o.maxExtent < 1) throw WireMeshError(ErrorKind::Usage, "integration: the maximum extent must be at least 1");
}

// Where two polylines cross: every closest pair of segments within `tolerance`,
// one per crossing (pairs nearer than `separation` to a closer one are the same
// crossing), in the order of curve a's arc from its first point.
struct Crossing {
  PolylinePosition a, b;
  Vec3 point;
  double gap = 0;
};
std::vector<Crossing> crossings(const GuideCurve& a, const GuideCurve& b, double tolerance, double separation,
                                Crossing* closest) {
  auto segs = [](const GuideCurve& c) {
    const int m = static_cast<int>(c.points.size());
    return m < 2 ? 0 : (c.closed ? m : m - 1);
  };
  double best = std::numeric_limits<double>::infinity();
  std::vector<Crossing> near;
  for (int s = 0; s < segs(a); ++s) {
    const Vec3 p0 = a.points[s], u = a.points[(s + 1) % a.points.size()] - p0;
    for (int t = 0; t < segs(b); ++t) {
      const Vec3 q0 = b.points[t], v = b.points[(t + 1) % b.points.size()] - q0;
      // Closest points of two segments (clamped least squares, two passes).
      const Vec3 w = p0 - q0;
      const double aa = u.dot(u), bb = u.dot(v), cc = v.dot(v), dd = u.dot(w), ee = v.dot(w);
      const double den = aa * cc - bb * bb;
      double sc = den > 1e-300 ? std::clamp((bb * ee - cc * dd) / den, 0.0, 1.0) : 0.0;
      double tc = cc > 0 ? std::clamp((bb * sc + ee) / cc, 0.0, 1.0) : 0.0;
      sc = aa > 0 ? std::clamp((bb * tc - dd) / aa, 0.0, 1.0) : 0.0;
      const Vec3 pa = p0 + sc * u, pb = q0 + tc * v;
      const double d = (pa - pb).norm();
      if (d < best) {
        best = d;
        *closest = {{s, sc}, {t, tc}, pb, d};  // `point` here: the nearest point of b
      }
      if (d <= tolerance) near.push_back({{s, sc}, {t, tc}, pa, d});
    }
  }
  std::sort(near.begin(), near.end(), [](const Crossing& x, const Crossing& y) { return x.gap < y.gap; });
  std::vector<Crossing> out;
  for (const Crossing& c : near) {
    bool same = false;
    for (const Crossing& o : out) same = same || (c.point - o.point).norm() <= separation;
    if (!same) out.push_back(c);
  }
  std::sort(out.begin(), out.end(), [](const Crossing& x, const Crossing& y) {
    return x.a.segment + x.a.t < y.a.segment + y.a.t;
  });
  return out;
}

struct CauchyAxes {
  std::vector<Vec3> aPos, aNeg, bPos, bNeg;  // samples from the crossing, both ways (index 0 = crossing)
  std::vector<Crossing> crossings;           // every crossing of the two curves
  int start = 0;                             // the one the net starts at
  bool chosenByPoint = false;                // by IntegrationOptions::cauchyAt
};

CauchyAxes sampleCauchyAxes(const GuideCurve& a, const GuideCurve& b, const IntegrationOptions& opt,
                            const GuideQueries* q) {
  if (a.points.size() < 2 || b.points.size() < 2)
    throw WireMeshError(ErrorKind::Usage, "Cauchy data: each curve needs at least two points");
  const double scale = std::max({a.length(), b.length(), opt.edgeLength});
  // Segment pairs next to a crossing come within the tolerance too: those
  // within a few segments' length of a closer pair are the same crossing.
  double longest = opt.edgeLength;
  for (const GuideCurve* c : {&a, &b})
    for (size_t k = 0; k + 1 < c->points.size(); ++k) longest = std::max(longest, (c->points[k + 1] - c->points[k]).norm());
  CauchyAxes ax;
  Crossing closest;
  ax.crossings = crossings(a, b, 1e-3 * scale, 4 * longest, &closest);
  if (ax.crossings.empty()) {
    // Where they come nearest, so the user can see which section to move.
    const Vec3 onA = pointAt(a, closest.a), onB = closest.point;
    std::ostringstream t;
    t << std::setprecision(5) << "Cauchy data: the two curves do not cross; they come no nearer than " << closest.gap
      << " model units, from (" << onA.x() << ", " << onA.y() << ", " << onA.z() << ") on the first to (" << onB.x() << ", "
      << onB.y() << ", " << onB.z() << ") on the second (two plane sections cross only where both planes' line meets "
      << "the guide, and only when both sections are components through that point)";
    throw WireMeshError(ErrorKind::Usage, t.str());
  }
  if (opt.cauchyAt) {
    ax.chosenByPoint = true;
    for (int k = 1; k < static_cast<int>(ax.crossings.size()); ++k)
      if ((ax.crossings[k].point - *opt.cauchyAt).norm() < (ax.crossings[ax.start].point - *opt.cauchyAt).norm()) ax.start = k;
  }
  const PolylinePosition pa = ax.crossings[ax.start].a, pb = ax.crossings[ax.start].b;
  const std::vector<double> ell{opt.edgeLength};
  // A closed curve (a great circle, a plane section of a closed guide) gives
  // each direction half the loop, so the two halves of an axis never overlap.
  auto half = [&](const GuideCurve& c) {
    return c.closed ? std::max(2, static_cast<int>(0.5 * c.length() / opt.edgeLength)) : 100000;
  };
  ax.aPos = sampleByChords(a, pa, true, ell, half(a), q);
  ax.aNeg = sampleByChords(a, pa, false, ell, half(a), q);
  ax.bPos = sampleByChords(b, pb, true, ell, half(b), q);
  ax.bNeg = sampleByChords(b, pb, false, ell, half(b), q);
  // One shared origin: curve a's crossing point.
  ax.bPos[0] = ax.bNeg[0] = ax.aPos[0];
  // Orient the (i, j) frame with the guide's normal: a × b along +n.
  if (q && ax.aPos.size() > 1 && ax.bPos.size() > 1) {
    const SurfacePoint sp = q->closestPoint(ax.aPos[0]);
    const Vec3 n = q->guide().faceNormal(sp.face);
    if ((ax.aPos[1] - ax.aPos[0]).cross(ax.bPos[1] - ax.bPos[0]).dot(n) < 0) std::swap(ax.bPos, ax.bNeg);
  }
  return ax;
}

IntegrationResult growFromCauchy(const GuideQueries* q, const CauchyAxes& ax, const IntegrationOptions& opt,
                                 const ProgressCallback& progress) {
  NetGrower g(q, opt, ChebyshevNet(opt.edgeLength),
              {"quadrant I (+i, +j)", "quadrant II (−i, +j)", "quadrant III (−i, −j)", "quadrant IV (+i, −j)"},
              [](int i, int j) { return i > 0 ? (j > 0 ? 0 : 3) : (j > 0 ? 1 : 2); });
  g.addVertex(ax.aPos[0], 0, 0, 0);
  for (size_t k = 1; k < ax.aPos.size(); ++k) g.addVertex(ax.aPos[k], static_cast<int>(k), 0, 0);
  for (size_t k = 1; k < ax.aNeg.size(); ++k) g.addVertex(ax.aNeg[k], -static_cast<int>(k), 0, 0);
  for (size_t k = 1; k < ax.bPos.size(); ++k) g.addVertex(ax.bPos[k], 0, static_cast<int>(k), 0);
  for (size_t k = 1; k < ax.bNeg.size(); ++k) g.addVertex(ax.bNeg[k], 0, -static_cast<int>(k), 0);
  g.seedAround(0, 0, 0);
  for (size_t k = 1; k < ax.aPos.size(); ++k) g.seedAround(static_cast<int>(k), 0, 0);
  for (size_t k = 1; k < ax.aNeg.size(); ++k) g.seedAround(-static_cast<int>(k), 0, 0);
  for (size_t k = 1; k < ax.bPos.size(); ++k) g.seedAround(0, static_cast<int>(k), 0);
  for (size_t k = 1; k < ax.bNeg.size(); ++k) g.seedAround(0, -static_cast<int>(k), 0);
  g.run(progress);
  std::vector<std::string> notes;
  notes.push_back("Cauchy data: " + std::to_string(ax.aPos.size() + ax.aNeg.size() - 1) + " samples along the i curve, " +
                  std::to_string(ax.bPos.size() + ax.bNeg.size() - 1) + " along the j curve");
  if (ax.crossings.size() > 1) {
    auto pointText = [](const Vec3& x) {
      // Rounding residue (2.2e-16 on a plane section's own plane) printed as 0.
      auto clean = [&](double c) { return std::abs(c) <= 1e-9 * x.norm() ? 0.0 : c; };
      std::ostringstream t;
      t << std::setprecision(6) << "(" << clean(x.x()) << ", " << clean(x.y()) << ", " << clean(x.z()) << ")";
      return t.str();
    };
    std::string text = "the curves cross " + std::to_string(ax.crossings.size()) + " times; the net starts at " +
                       pointText(ax.crossings[ax.start].point) +
                       (ax.chosenByPoint ? ", the crossing nearest the point given" : ", the first along the i curve") +
                       "; the others:";
    for (int k = 0; k < static_cast<int>(ax.crossings.size()); ++k)
      if (k != ax.start) text += " " + pointText(ax.crossings[k].point);
    notes.push_back(text + " (start at another: --at X Y Z, the recipe's \"at\", or Start at in the workbench)");
  }
  return g.finish(notes);
}

}  // namespace

const char* frontStopName(FrontStop s) {
  switch (s) {
    case FrontStop::NoIntersection: return "no second intersection";
    case FrontStop::ShearLimit: return "shear limit";
    case FrontStop::GuideBoundary: return "guide boundary";
    case FrontStop::ExtentReached: return "parametric extent reached";
    case FrontStop::SeamMismatch: return "fronts met without a rhombus";
  }
  return "?";
}

std::string IntegrationResult::summary() const {
  std::ostringstream s;
  s << cellCount() << " cells, " << net.vertexCount() << " vertices";
  for (const FrontReport& f : fronts) {
    s << "; " << f.name << ": " << f.cells << " cells";
    if (f.stops.empty()) {
      s << ", initial data exhausted";
    } else {
      s << ", stopped:";
      bool first = true;
      for (const auto& [reason, n] : f.stops) {
        s << (first ? " " : ", ") << n << " × " << frontStopName(reason);
        first = false;
      }
    }
  }
  return s.str();
}

std::optional<SurfacePoint> completeRhombusOnGuide(const GuideQueries& q, const Vec3& p, const Vec3& p1,
                                                   const Vec3& p2, double ell) {
  const Vec3 c = 0.5 * (p1 + p2);
  const Vec3 axis = p2 - p1;
  const double half = 0.5 * axis.norm();
  if (half >= ell || half == 0) return std::nullopt;
  const Vec3 n = axis / (2 * half);
  const double r = std::sqrt(ell * ell - half * half);
  const Vec3 predicted = p1 + p2 - p;
  const GuideSurface& g = q.guide();
  const double exclude = 1e-6 * ell;  // candidates this close to p are p itself
  std::optional<SurfacePoint> best;
  double bestD = std::numeric_limits<double>::infinity();
  const Vec3 pad = Vec3::Constant(r * (1 + 1e-9));
  q.hash().forEachTriangleIn(c - pad, c + pad, [&](int f) {
    const auto t = g.faceVertices(f);
    const Vec3 V[3] = {g.position(t[0]), g.position(t[1]), g.position(t[2])};
    double s[3];
    for (int k = 0; k < 3; ++k) s[k] = (V[k] - c).dot(n);
    // The plane of the circle cuts the triangle in a segment [e0, e1].
    Vec3 e[2];
    Vec3 eb[2];  // barycentric coordinates of the segment ends
    int ne = 0;
    for (int k = 0; k < 3 && ne < 2; ++k) {
      const int a = k, b = (k + 1) % 3;
      if ((s[a] > 0) == (s[b] > 0) && s[a] != 0 && s[b] != 0) continue;
      if (s[a] == s[b]) continue;  // edge in the plane: its ends are found through the other edges
      const double tt = s[a] / (s[a] - s[b]);
      if (tt < 0 || tt > 1) continue;
      const Vec3 x = V[a] + tt * (V[b] - V[a]);
      if (ne == 1 && (x - e[0]).squaredNorm() < 1e-30) continue;
      Vec3 bc = Vec3::Zero();
      bc[a] = 1 - tt;
      bc[b] = tt;
      e[ne] = x;
      eb[ne] = bc;
      ++ne;
    }
    if (ne < 2) return;
    // Points of the segment at distance r from c.
    const Vec3 u = e[1] - e[0], w = e[0] - c;
    const double A = u.dot(u), B = 2 * u.dot(w), C = w.dot(w) - r * r;
    const double disc = B * B - 4 * A * C;
    if (A <= 0 || disc < 0) return;
    const double sq = std::sqrt(disc);
    for (double tau : {(-B - sq) / (2 * A), (-B + sq) / (2 * A)}) {
      if (tau < -1e-12 || tau > 1 + 1e-12) continue;
      tau = std::clamp(tau, 0.0, 1.0);
      Vec3 x = e[0] + tau * u;
      if ((x - p).norm() < exclude) continue;
      // Snap onto the circle exactly (removes the rounding of the quadratic).
      Vec3 radial = x - c;
      radial -= radial.dot(n) * n;
      if (radial.norm() == 0) continue;
      x = c + r * radial.normalized();
      const double d = (x - predicted).squaredNorm();
      if (d < bestD) {
        bestD = d;
        SurfacePoint sp;
        sp.point = x;
        sp.face = f;
        sp.barycentric = (1 - tau) * eb[0] + tau * eb[1];
        sp.distance = 0;
        best = sp;
      }
    }
  });
  return best;
}

IntegrationResult integrateCauchy(const GuideQueries& q, const GuideCurve& a, const GuideCurve& b,
                                  const IntegrationOptions& opt, const ProgressCallback& progress) {
  validateOptions(opt);
  return growFromCauchy(&q, sampleCauchyAxes(a, b, opt, &q), opt, progress);
}

IntegrationResult integrateTranslation(const GuideCurve& a, const GuideCurve& b, const IntegrationOptions& opt) {
  validateOptions(opt);
  IntegrationOptions o = opt;
  return growFromCauchy(nullptr, sampleCauchyAxes(a, b, o, nullptr), o, {});
}

IntegrationResult integrateZigZag(const GuideQueries& q, const GuideCurve& diagonal, const IntegrationOptions& opt,
                                  const ProgressCallback& progress) {
  validateOptions(opt);
  if (diagonal.points.size() < 2) throw WireMeshError(ErrorKind::Usage, "zig-zag: the diagonal needs two points");
  const double ell = opt.edgeLength;
  std::vector<double> angles = !opt.angles.empty() ? opt.angles : diagonal.angles;
  if (angles.empty()) angles = {opt.angle};
  for (double th : angles) {
    if (!(th > 0 && th < kPi)) throw WireMeshError(ErrorKind::Usage, "zig-zag: every angle must lie in (0°, 180°)");
    if (opt.respectShearLimit && std::abs(th - kPi / 2) > opt.shearLimit + 1e-12)
      throw WireMeshError(ErrorKind::Usage, "zig-zag: an angle of " + std::to_string(th * 180 / kPi) +
                                                "° violates the shear limit");
  }
  // d_k = 2ℓ·sin(θ_k/2): the diagonal of a rhombus of side ℓ and angle θ_k.
  auto chordsFor = [&](double scale) {
    std::vector<double> d;
    for (double th : angles) d.push_back(scale * 2 * ell * std::sin(th / 2));
    return d;
  };
  std::vector<std::string> notes;
  std::vector<Vec3> qk;
  int period = 0;
  const PolylinePosition start{0, 0.0};
  if (!diagonal.closed) {
    qk = sampleByChords(diagonal, start, true, chordsFor(1.0));
  } else {
    // A closed loop must be cut into a whole number n of diagonals. Scale the
    // chords by s (as close to 1 as possible) so that n of them close exactly.
    const double loop = diagonal.length();
    const double mean = chordsFor(1.0).front();
    const int n = std::max(3, static_cast<int>(std::lround(loop / mean)));
    // How far past the start, along the loop, n chords of scale s end (< 0:
    // short of it). The chord walk goes on past the start for up to a
    // segment, so the sign must come from where the n-th sample lies, not
    // from whether the walk ran out: a section whose segments are longer
    // than a chord (the femur's at ℓ = 0.004) otherwise "closed" up to a
    // segment away, and the last rhombus could not be made.
    auto overshoot = [&](double s) {
      std::vector<double> along;
      const auto pts = sampleByChords(diagonal, start, true, chordsFor(s), n + 1, nullptr, &along);
      if (static_cast<int>(pts.size()) < n + 1) return loop;  // the walk ran out, a segment past the start
      return along[n] - loop;
    };
    double lo = 0.5, hi = 1.5;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (overshoot(mid) > 0 ? hi : lo) = mid;
      if (hi - lo < 1e-15) break;
    }
    const double s = lo;
    qk = sampleByChords(diagonal, start, true, chordsFor(s), n + 1);
    if (static_cast<int>(qk.size()) < n + 1)
      throw WireMeshError(ErrorKind::Numerical, "zig-zag: could not close the diagonal loop");
    const double closeErr = (qk[n] - qk[0]).norm();
    // Closed to rounding, or the last rhombus would join diagonals of other
    // lengths (or none at all): a cylinder with a seam no rhombus spans.
    if (!(closeErr <= 1e-6 * ell))
      throw WireMeshError(ErrorKind::Numerical, "zig-zag: " + std::to_string(n) + " rhombi do not close the diagonal loop (gap " +
                                                    std::to_string(closeErr) + " after the chords were scaled by " +
                                                    std::to_string(s) + "); try another edge length or angle");
    qk.resize(n);
    period = n;
    // Keep ℓ and change the angles when the shear limit allows it; else keep the angles and change ℓ.
    std::vector<double> adjusted;
    bool anglesOk = true;
    for (double d : chordsFor(s)) {
      const double th = 2 * std::asin(std::min(1.0, d / (2 * ell)));
      adjusted.push_back(th);
      if (opt.respectShearLimit && std::abs(th - kPi / 2) > opt.shearLimit) anglesOk = false;
    }
    std::ostringstream note;
    note.precision(6);
    if (anglesOk) {
      note << "closed the loop with " << n << " rhombi by changing the angle " << angles.front() * 180 / kPi
           << "° to " << adjusted.front() * 180 / kPi << "° (chords scaled by " << s << ", closing error "
           << closeErr << ")";
      angles = adjusted;
    } else {
      note << "closed the loop with " << n << " rhombi by changing ℓ from " << ell << " to " << ell * s
           << " (closing error " << closeErr << ")";
    }
    notes.push_back(note.str());
    if (!anglesOk) {
      IntegrationOptions o = opt;
      o.edgeLength = ell * s;
      o.angles = angles;
      GuideCurve d = diagonal;
      return integrateZigZag(q, d, [&] {
        // The rescaled problem has chords that already close: it is solved with scale 1.
        return o;
      }(), progress);
    }
  }
  if (qk.size() < 2) throw WireMeshError(ErrorKind::Usage, "zig-zag: the diagonal is shorter than one rhombus");

  ChebyshevNet net = period > 0 ? ChebyshevNet(ell, NetTopology::Cylinder, {period, period}) : ChebyshevNet(ell);
  NetGrower g(&q, opt, std::move(net), {"right of the diagonal (i > j)", "left of the diagonal (i < j)"},
              [](int i, int j) { return i > j ? 0 : 1; });
  for (size_t k = 0; k < qk.size(); ++k) g.addVertex(qk[k], static_cast<int>(k), static_cast<int>(k), 0);
  const int segments = period > 0 ? period : static_cast<int>(qk.size()) - 1;
  // The two zig-zag curves (Fig. 6 bottom): for each diagonal q_k q_k+1 the
  // corners (k+1, k) on the right and (k, k+1) on the left, on the guide.
  for (int k = 0; k < segments; ++k) {
    const Vec3 a = qk[k], b = qk[(k + 1) % qk.size()];
    const Vec3 mid = 0.5 * (a + b);
    const SurfacePoint sp = q.closestPoint(mid);
    const Vec3 nrm = q.guide().faceNormal(sp.face);
    const Vec3 t = (b - a).normalized();
    Vec3 side = t.cross(nrm);
    if (side.norm() == 0) continue;
    side.normalize();
    const double half = 0.5 * (b - a).norm();
    const double h = std::sqrt(std::max(0.0, ell * ell - half * half));
    for (int sgn : {+1, -1}) {
      const int vi = sgn > 0 ? k + 1 : k, vj = sgn > 0 ? k : k + 1;
      // Treat the predicted corner's mirror image as "p" so the nearest candidate is on this side.
      const Vec3 guess = mid + sgn * h * side;
      const auto hit = completeRhombusOnGuide(q, mid - sgn * h * side, a, b, ell);
      if (!hit || (hit->point - guess).dot(side * sgn) < -h) continue;
      if (g.vertexAt(vi, vj) < 0) g.addVertex(hit->point, vi, vj, 0);
    }
    g.addCellIfComplete(k, k);
  }
  for (int k = 0; k <= segments; ++k) {
    g.seedAround(k + 1, k, 0);
    g.seedAround(k, k + 1, 0);
  }
  g.run(progress);
  notes.push_back("diagonal data: " + std::to_string(segments) + " rhombi along the " +
                  (period > 0 ? std::string("closed loop (cylindrical net)") : std::string("diagonal")));
  return g.finish(notes);
}

}  // namespace wm
