#include "design/curve_tools.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include "core/format.h"
#include "core/error.h"
#include "core/guide_mesh.h"
#include "core/guide_surface.h"
#include "core/param_index.h"
#include "spatial/guide_queries.h"

namespace wm {
namespace {

int segmentCount(const GuideCurve& c) {
  const int m = static_cast<int>(c.points.size());
  if (m < 2) return 0;
  return c.closed ? m : m - 1;
}

Vec3 segA(const GuideCurve& c, int s) { return c.points[s]; }
Vec3 segB(const GuideCurve& c, int s) { return c.points[(s + 1) % c.points.size()]; }

// The same curve walked the other way, and the map of positions onto it.
GuideCurve reversed(const GuideCurve& c) {
  GuideCurve r = c;
  if (c.closed) {
    std::reverse(r.points.begin() + 1, r.points.end());  // keep point 0 first
  } else {
    std::reverse(r.points.begin(), r.points.end());
  }
  return r;
}

PolylinePosition reversedPosition(const GuideCurve& c, const PolylinePosition& p) {
  const int n = segmentCount(c);
  // Open: segment s (P_s → P_s+1) is reversed segment n−1−s. Closed with point 0
  // kept first: original segment s (P_s → P_s+1 mod m) is reversed segment n−1−s.
  return PolylinePosition{n - 1 - p.segment, 1.0 - p.t};
}

}  // namespace

// ----------------------------------------------------------------- plane sections

std::vector<GuideCurve> planeSections(const GuideSurface& guide, const Vec3& origin, const Vec3& normalIn) {
  if (normalIn.norm() == 0) throw WireMeshError(ErrorKind::Usage, "plane section: the normal must not be zero");
  const Vec3 n = normalIn.normalized();
  const int nv = guide.vertexCount();
  std::vector<double> s(nv);
  // Symbolic perturbation: a vertex exactly on the plane counts as above it,
  // so every crossing happens strictly inside an edge.
  for (int v = 0; v < nv; ++v) {
    s[v] = (guide.position(v) - origin).dot(n);
    if (s[v] == 0) s[v] = 1e-300;
  }
  std::unordered_map<std::uint64_t, int> edgePoint;  // crossing edge → point id
  std::vector<Vec3> pts;
  std::vector<std::array<int, 2>> pointFaces;  // up to two faces per crossing point
  auto pointOn = [&](int a, int b) {
    auto [it, inserted] = edgePoint.emplace(undirectedPairKey(a, b), static_cast<int>(pts.size()));
    if (inserted) {
      const double t = s[a] / (s[a] - s[b]);
      pts.push_back(guide.position(a) + t * (guide.position(b) - guide.position(a)));
      pointFaces.push_back({-1, -1});
    }
    return it->second;
  };
  std::vector<std::array<int, 2>> faceSegment(guide.faceCount(), {-1, -1});
  for (int f = 0; f < guide.faceCount(); ++f) {
    const auto t = guide.faceVertices(f);
    int found[2], k = 0;
    for (int e = 0; e < 3 && k < 2; ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      if ((s[a] > 0) != (s[b] > 0)) found[k++] = pointOn(a, b);
    }
    if (k != 2) continue;
    faceSegment[f] = {found[0], found[1]};
    for (int p : found) (pointFaces[p][0] < 0 ? pointFaces[p][0] : pointFaces[p][1]) = f;
  }
  // Chain segments through shared crossing points.
  std::vector<char> usedFace(guide.faceCount(), 0);
  std::vector<GuideCurve> out;
  auto otherFace = [&](int p, int f) { return pointFaces[p][0] == f ? pointFaces[p][1] : pointFaces[p][0]; };
  auto otherPoint = [&](int f, int p) { return faceSegment[f][0] == p ? faceSegment[f][1] : faceSegment[f][0]; };
  auto walk = [&](int startFace, int startPoint, std::vector<int>& chain) {
    int f = startFace, p = startPoint;
    while (f >= 0 && !usedFace[f]) {
      usedFace[f] = 1;
      p = otherPoint(f, p);
      chain.push_back(p);
      f = otherFace(p, f);
    }
    return f;
  };
  // Open chains first (start at points with a single face), then loops.
  for (int pass = 0; pass < 2; ++pass) {
    for (int p0 = 0; p0 < static_cast<int>(pts.size()); ++p0) {
      const int f0 = pointFaces[p0][0] >= 0 && !usedFace[pointFaces[p0][0]] ? pointFaces[p0][0] : pointFaces[p0][1];
      if (f0 < 0 || usedFace[f0]) continue;
      const bool endpoint = pointFaces[p0][1] < 0;
      if (pass == 0 && !endpoint) continue;
      std::vector<int> chain{p0};
      walk(f0, p0, chain);
      GuideCurve c;
      c.kind = CurveKind::PlaneSection;
      c.closed = pass == 1 && chain.size() > 3 && chain.back() == p0;
      if (c.closed) chain.pop_back();
      for (int id : chain) c.points.push_back(pts[id]);
      if (c.points.size() >= 2) out.push_back(std::move(c));
    }
  }
  return out;
}

GuideCurve planeSectionNear(const GuideSurface& guide, const Vec3& origin, const Vec3& normal, const Vec3& near) {
  std::vector<GuideCurve> all = planeSections(guide, origin, normal);
  if (all.empty()) throw WireMeshError(ErrorKind::Usage, "plane section: the plane does not cut the guide");
  size_t best = 0;
  double bestD = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < all.size(); ++k) {
    const double d = (pointAt(all[k], closestPosition(all[k], near)) - near).norm();
    if (d < bestD) {
      bestD = d;
      best = k;
    }
  }
  return all[best];
}

// ----------------------------------------------------------------- geodesics

GuideCurve traceGeodesic(const GuideQueries& q, const Vec3& start, const Vec3& direction, double length) {
  if (!(length > 0) || !std::isfinite(length)) throw WireMeshError(ErrorKind::Usage, "geodesic: the length must be positive and finite");
  const GuideSurface& g = q.guide();
  if (!g.boundingBox().near(start, kFarFromGuide))
    throw WireMeshError(ErrorKind::Usage, "geodesic: the start " + pointText(start) + " lies more than " +
                                              numberText(kFarFromGuide) + " guide diagonals (" +
                                              numberText(g.boundingBox().diagonal()) + ") from the guide");
  const GuideMesh& m = g.mesh();
  SurfacePoint sp = q.closestPoint(start);
  if (!sp.valid()) throw WireMeshError(ErrorKind::Usage, "geodesic: the guide is empty");
  const double scale = std::max(g.boundingBox().diagonal(), 1e-300);
  const double eps = 1e-9 * scale;
  Vec3 x = sp.point;
  // The face the path leaves through: the one containing a point a little way
  // along the direction (the start may sit on a vertex or an edge).
  auto locate = [&](const Vec3& from, const Vec3& dir, int* face, Vec3* nrm, Vec3* d) {
    const SurfacePoint ahead = q.closestPoint(from + 1e3 * eps * dir.normalized());
    *face = ahead.face;
    *nrm = g.faceNormal(*face);
    *d = dir - dir.dot(*nrm) * *nrm;
    return d->norm() > 1e-12 * std::max(1.0, dir.norm());
  };
  int f = -1;
  Vec3 nf, d;
  {
    const Vec3 n0 = g.faceNormal(sp.face);
    const Vec3 t0 = direction - direction.dot(n0) * n0;
    if (t0.norm() < 1e-12 * std::max(1.0, direction.norm()) || !locate(x, t0, &f, &nf, &d))
      throw WireMeshError(ErrorKind::Usage, "geodesic: the direction is normal to the surface");
  }
  d.normalize();
  GuideCurve c;
  c.kind = CurveKind::Geodesic;
  c.points.push_back(x);
  double remaining = length;
  int prevEdgeFrom = -1, prevEdgeTo = -1;
  for (int guard = 0; guard < 10 * g.faceCount() + 10 && remaining > 0; ++guard) {
    const auto t = g.faceVertices(f);
    // Exit edge: smallest positive ray parameter across an edge of f.
    double bestT = std::numeric_limits<double>::infinity();
    int bestE = -1;
    double bestU = 0;
    for (int e = 0; e < 3; ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      if ((a == prevEdgeFrom && b == prevEdgeTo) || (a == prevEdgeTo && b == prevEdgeFrom)) continue;
      const Vec3 A = g.position(a), B = g.position(b), e1 = B - A;
      // Solve x + s·d = A + u·e1 in the face plane (least squares in 3D).
      const Vec3 w = A - x;
      const double a11 = d.dot(d), a12 = -d.dot(e1), a22 = e1.dot(e1);
      const double b1 = d.dot(w), b2 = -e1.dot(w);
      const double det = a11 * a22 - a12 * a12;
      if (std::abs(det) < 1e-300) continue;
      const double s = (b1 * a22 - a12 * b2) / det, u = (a11 * b2 - a12 * b1) / det;
      if (s > eps && u >= -1e-12 && u <= 1 + 1e-12 && s < bestT) {
        bestT = s;
        bestE = e;
        bestU = std::clamp(u, 0.0, 1.0);
      }
    }
    if (bestE < 0 || bestT >= remaining) {
      c.points.push_back(x + std::min(remaining, bestE < 0 ? 0.0 : remaining) * d);
      break;
    }
    const int a = t[bestE], b = t[(bestE + 1) % 3];
    const Vec3 A = g.position(a), B = g.position(b);
    x = A + bestU * (B - A);
    remaining -= bestT;
    c.points.push_back(x);
    // Cross to the neighbouring face.
    if (bestU < 1e-9 || bestU > 1 - 1e-9) {
      // Through a vertex: geodesics are not unique there; continue straight
      // into whichever face lies ahead.
      Vec3 nd;
      int nfIdx;
      Vec3 nn;
      if (!locate(x, d, &nfIdx, &nn, &nd)) break;
      // Past the guide's edge the point ahead is far from the surface; across a
      // crease it is only a fraction of the step away.
      if ((q.closestPoint(x + 1e3 * eps * d).point - (x + 1e3 * eps * d)).norm() > 0.5e3 * eps) break;
      f = nfIdx;
      nf = nn;
      d = nd.normalized();
      prevEdgeFrom = prevEdgeTo = -1;
      continue;
    }
    GuideMesh::HalfedgeHandle he = m.find_halfedge(GuideMesh::VertexHandle(a), GuideMesh::VertexHandle(b));
    GuideMesh::FaceHandle nbF = m.opposite_face_handle(he);
    if (!nbF.is_valid()) break;  // reached the guide's boundary
    const int nb = nbF.idx();
    // Unfold: keep the component along the edge, rotate the normal component
    // into the neighbour's plane (straightest continuation).
    const Vec3 e = (B - A).normalized();
    const Vec3 nNext = g.faceNormal(nb);
    Vec3 mIn = nf.cross(e);
    if (mIn.dot(d) < 0) mIn = -mIn;
    // mOut lies in the neighbour's plane, perpendicular to the edge, pointing
    // into the neighbour (towards its third vertex).
    Vec3 mOut = nNext.cross(e);
    for (int c3 : g.faceVertices(nb))
      if (c3 != a && c3 != b && (g.position(c3) - A).dot(mOut) < 0) mOut = -mOut;
    d = (d.dot(e) * e + d.dot(mIn) * mOut).normalized();
    f = nb;
    nf = nNext;
    prevEdgeFrom = a;
    prevEdgeTo = b;
  }
  // Drop zero-length steps (ray through a vertex).
  std::vector<Vec3> clean{c.points.front()};
  for (size_t k = 1; k < c.points.size(); ++k)
    if ((c.points[k] - clean.back()).norm() > 1e-12 * std::max(1.0, length)) clean.push_back(c.points[k]);
  c.points = clean;
  return c;
}

// ----------------------------------------------------------------- projected polyline

GuideCurve projectPolyline(const GuideQueries& q, const std::vector<Vec3>& picks, bool closed, double maxSegment) {
  if (picks.size() < 2) throw WireMeshError(ErrorKind::Usage, "polyline: needs at least two points");
  GuideCurve c;
  c.kind = CurveKind::Polyline;
  c.closed = closed && picks.size() > 2;
  const size_t n = picks.size(), segs = c.closed ? n : n - 1;
  // Picks come from a user, a recipe or a file: refuse what no curve on this
  // guide can be before sampling it (a point 1e8 away would make 10¹¹ samples).
  const BoundingBox& box = q.guide().boundingBox();
  for (size_t k = 0; k < n; ++k)
    if (!box.near(picks[k], kFarFromGuide))
      throw WireMeshError(ErrorKind::Usage, "polyline: point " + std::to_string(k) + " at " + pointText(picks[k]) +
                                                " lies more than " + numberText(kFarFromGuide) + " guide diagonals (" +
                                                numberText(box.diagonal()) + ") from the guide");
  if (maxSegment > 0) {
    double samples = 0;
    for (size_t k = 0; k < segs; ++k) samples += std::ceil((picks[(k + 1) % n] - picks[k]).norm() / maxSegment);
    if (samples > kMaxCurveSamples)
      throw WireMeshError(ErrorKind::Usage, "polyline: would make " + std::to_string(static_cast<long long>(samples)) +
                                                " samples at spacing " + numberText(maxSegment) + ", more than " +
                                                std::to_string(kMaxCurveSamples) + "; use a longer ℓ or a shorter polyline");
  }
  for (size_t k = 0; k < segs; ++k) {
    const Vec3 a = picks[k], b = picks[(k + 1) % n];
    const int steps = maxSegment > 0 ? std::max(1, static_cast<int>(std::ceil((b - a).norm() / maxSegment))) : 1;
    for (int s = 0; s < steps; ++s) c.points.push_back(q.closestPoint(a + (b - a) * (double(s) / steps)).point);
  }
  if (!c.closed) c.points.push_back(q.closestPoint(picks.back()).point);
  return c;
}

// ----------------------------------------------------------------- positions and resampling

PolylinePosition closestPosition(const GuideCurve& c, const Vec3& x) {
  PolylinePosition best;
  double bestD = std::numeric_limits<double>::infinity();
  for (int s = 0; s < segmentCount(c); ++s) {
    const Vec3 a = segA(c, s), u = segB(c, s) - a;
    const double uu = u.squaredNorm();
    const double t = uu > 0 ? std::clamp((x - a).dot(u) / uu, 0.0, 1.0) : 0.0;
    const double d = (a + t * u - x).squaredNorm();
    if (d < bestD) {
      bestD = d;
      best = {s, t};
    }
  }
  return best;
}

Vec3 pointAt(const GuideCurve& c, const PolylinePosition& p) {
  if (c.points.empty()) return Vec3::Zero();
  if (segmentCount(c) == 0) return c.points[0];
  return segA(c, p.segment) + p.t * (segB(c, p.segment) - segA(c, p.segment));
}

Vec3 onGuideAtDistance(const GuideQueries& q, const Vec3& from, const Vec3& guess, double d) {
  Vec3 x = guess;
  for (int k = 0; k < 8; ++k) {
    const Vec3 u = x - from;
    if (u.squaredNorm() == 0) break;
    const Vec3 next = q.closestPoint(from + d * u.normalized()).point;
    const bool settled = (next - x).norm() <= 1e-13 * d;
    x = next;
    if (settled) break;
  }
  // The last projection is on the guide; the chord it leaves is d to the
  // fixed point's accuracy (the steps contract by about the chord's angle
  // to the tangent plane).
  return x;
}

std::vector<Vec3> sampleByChords(const GuideCurve& curveIn, const PolylinePosition& startIn, bool forward,
                                 const std::vector<double>& chords, int maxSamples, const GuideQueries* guide,
                                 std::vector<double>* along) {
  if (chords.empty()) throw WireMeshError(ErrorKind::Usage, "resampling: no chord length given");
  for (double d : chords)
    if (!(d > 0)) throw WireMeshError(ErrorKind::Usage, "resampling: chord lengths must be positive");
  const GuideCurve curve = forward ? curveIn : reversed(curveIn);
  PolylinePosition pos = forward ? startIn : reversedPosition(curveIn, startIn);
  const int nseg = segmentCount(curve);
  std::vector<Vec3> out;
  if (nseg == 0) return out;
  Vec3 cur = pointAt(curve, pos);
  out.push_back(cur);
  double walked = 0;  // along the curve, from the start to pos
  if (along) along->assign(1, 0.0);
  int segmentsWalked = 0;  // closed curves: stop before going around twice
  for (int k = 0; static_cast<int>(out.size()) < maxSamples; ++k) {
    const double d = chords[std::min<size_t>(k, chords.size() - 1)];
    bool found = false;
    int s = pos.segment;
    double t0 = pos.t;
    while (true) {
      const Vec3 a = segA(curve, s), u = segB(curve, s) - a;
      const double qa = u.squaredNorm(), qb = 2 * u.dot(a - cur), qc = (a - cur).squaredNorm() - d * d;
      if (qa > 0) {
        const double disc = qb * qb - 4 * qa * qc;
        if (disc >= 0) {
          double tau = (-qb + std::sqrt(disc)) / (2 * qa);  // leaving the sphere of radius d
          // A root a rounding error past either end still belongs to this segment.
          if (tau >= t0 - 1e-9 && tau <= 1 + 1e-9) {
            tau = std::clamp(tau, t0, 1.0);
            walked += (tau - t0) * std::sqrt(qa);
            pos = {s, tau};
            // Land exactly on the sphere: correct the rounding of the root.
            const Vec3 p = a + tau * u;
            cur = guide ? onGuideAtDistance(*guide, cur, p, d) : Vec3(cur + d * (p - cur).normalized());
            found = true;
            break;
          }
        }
      }
      // Next segment.
      walked += (1 - t0) * std::sqrt(qa);
      ++s;
      ++segmentsWalked;
      t0 = 0;
      if (s >= nseg) {
        if (!curve.closed) break;
        s = 0;
      }
      if (curve.closed && segmentsWalked > nseg) break;
    }
    if (!found) {
      // An open curve's end just short of the next chord: the sample goes
      // on along the end's direction, onto the guide.
      const Vec3 end = curve.points.back();
      if (guide && !curve.closed && (end - cur).norm() >= 0.95 * d && (end - cur).norm() < d) {
        // Only where the guide goes on: at an open guide's boundary the foot
        // stops short, and a short chord would break the net's exactness.
        const Vec3 straight = cur + d * (end - cur).normalized();
        const Vec3 x = onGuideAtDistance(*guide, cur, straight, d);
        // The chord exact, and the sample where the curve would go on (not
        // slid sideways along a boundary to find a point at distance d).
        if (std::abs((x - cur).norm() - d) <= 1e-9 * d && (x - straight).norm() <= 0.05 * d) {
          out.push_back(x);
          if (along) along->push_back(walked + (x - end).norm());
        }
      }
      break;
    }
    out.push_back(cur);
    if (along) along->push_back(walked);
  }
  return out;
}

}  // namespace wm
