#pragma once
// WireSeparation: wires of cells that share no vertex keep a clearance δ, so
// an optimization that starts free of self-intersections ends free of them
// (§4.2.4 Fig. 15: where the guide or the added material folds, the
// constraints alone let a net pass through itself).
//
// Contacts are vertex–triangle (each live cell as the two triangles
// self_intersections.h tests) and edge–edge pairs of such cells. Cells two
// apart in (i, j) are watched too: the shear limit does not stop a wire from
// bending back on itself (the cap's Phase II folds are that local). A watched
// contact has a side, read from an iterate where the two were at least δ/2
// apart, and is pushed back to that side when closer than δ: a
// position-based projection (Gauss–Seidel over the contacts, inverse mass 0
// for pinned vertices), as cloth and projective-dynamics solvers resolve
// collisions after their global step. Two sheets cross edge first as often as
// vertex first, which is why both kinds are needed (docs/solvers.md).
//
// Candidates come from a uniform grid over the cells' boxes swept from the
// previous iterate to the current one and grown by r = 3δ; the list stands
// while no vertex has moved more than (r − δ)/2 since it was made (a Verlet
// skin), so a pair missing from it is more than δ apart.
//
// Contacts closer than δ at the start, and the cells of the start's crossings
// (sheets that overlap already, as the
// quadrants of a Cauchy net that meet round a closed guide) have no side to
// keep: between the vertices of such contacts nothing is enforced, so sheets
// that overlapped may still slide over each other (the overlap is the
// design's to cut, §4.2.4). Elsewhere a contact closer than δ — only after a
// failed push — is enforced again once it has been δ apart.

#include <cstdint>
#include <vector>

#include "core/chebyshev_net.h"
#include "solvers/problem/constraint_rows.h"

namespace wm {

struct SeparationReport {
  int contacts = 0;      // watched contacts in the candidate list
  int pushed = 0;        // contacts that were closer than δ and moved
  double maxPush = 0;    // the largest correction (model units)
  bool rebuilt = false;  // the candidate list was made anew
};

class WireSeparation {
 public:
  // `movable` per net vertex (pinned and non-variable vertices: 0);
  // `clearance` δ > 0 in model units; `start` one position per net vertex;
  // `threads` for the contact tests (the pushes are sequential);
  // `startCrossings`, when the caller has them, findSelfIntersections(net, start).
  WireSeparation(const ChebyshevNet& net, std::vector<char> movable, double clearance, const std::vector<Vec3>& start,
                 int threads = 1, const std::vector<std::pair<int, int>>* startCrossings = nullptr);

  // Moves the movable vertices of `x` so every watched contact is at least δ
  // apart on its side. `previous` is the iterate x was computed from: the
  // sides are read there. The first call may come after some iterations
  // without contacts (AdmmSolver waits out the first, violent ones): its
  // `previous` is then read like a start, except that crossings it has and
  // the start had not stay crossings the start did not have.
  SeparationReport enforce(std::vector<Vec3>& x, const std::vector<Vec3>& previous);

  // Whether a net cell was part of an overlap at the start: one of its
  // vertices in a contact closer than δ there or in a crossing cell. Crossings between two such
  // cells move as the overlapping sheets slide; they are the start's.
  bool overlappedAtStart(int netCell) const;

  // How many of `pairs` (self-intersecting cell pairs of a later iterate)
  // the start did not have: neither among its pairs nor between two cells of
  // its overlaps. The one count of "crossings the optimizer made".
  int newCrossings(const std::vector<std::pair<int, int>>& pairs) const;
  // Those pairs themselves.
  std::vector<std::pair<int, int>> newCrossingPairs(const std::vector<std::pair<int, int>>& pairs) const;

  // The clearance constraints of positions x that are within `reach` of
  // binding, as rows h = δ − d ≤ 0 with their gradients (d ≤ reach): a
  // vertex q and a triangle of a cell sharing no vertex with q's
  // (∂d/∂q = u, ∂d/∂t_i = −β_i u, u the unit direction from the closest
  // point, β its barycentrics: the envelope of the distance), and two wires
  // whose closest points are interior to both (∂d/∂ends = ±(1 − s) u, ±s u).
  // Contacts between two parts of the start's overlaps are no constraints
  // (the sheets slide there, above) and are left out, as are points closer
  // than 10⁻¹² of δ (no direction). For the KKT residual of a result
  // (solvers/backend/stationarity.h): the push that holds wires δ apart is
  // a reaction, and without its row it reads as unbalanced force.
  std::vector<ConstraintRow> contactRows(const std::vector<Vec3>& x, double reach) const;

  // The start's self-intersecting cell pairs (spatial/self_intersections.h).
  const std::vector<std::pair<int, int>>& startCrossings() const { return startCrossings_; }

  double clearance() const { return delta_; }
  int rebuilds() const { return rebuilds_; }

 private:
  struct VertexTriangle {
    int v, a, b, c;
    std::uint64_t key;
    signed char side;  // ±1 watched, 0 not enforced (yet)
  };
  struct EdgeEdge {
    int a, b, c, d;
    std::uint64_t key;
    signed char side;
  };
  void rebuild(const std::vector<Vec3>& x, const std::vector<Vec3>& previous);
  // A contact's side after an iterate where its signed gap and distance
  // were these (0: not enforced).
  signed char updatedSide(signed char side, double signedGap, double gap) const;
  // Whether both parts of a contact (vertices a…, b…; −1: none) touch the
  // start's overlaps: such contacts are never enforced.
  bool withinStartOverlap(int a0, int a1, int a2, int b0, int b1, int b2, int b3) const;

  const ChebyshevNet& net_;
  std::vector<char> movable_;
  double delta_, radius_;
  std::vector<std::array<int, 4>> cells_;   // live cells' corners
  std::vector<std::array<int, 4>> cellEdges_;  // per live cell: its four edges
  std::vector<std::array<int, 2>> edges_;      // unique wire edges of live cells
  std::vector<VertexTriangle> vt_;
  std::vector<EdgeEdge> ee_;
  std::vector<Vec3> reference_;  // positions the candidate list was made at
  std::vector<std::pair<int, int>> startCrossings_;
  std::vector<char> overlapped_;  // per net vertex: in a start crossing or a contact closer than δ at the start
  std::vector<char> exempt_;      // per net vertex: no contact between two such is enforced (overlapped_ and
                                  // the crossings the first enforce() found)
  bool active_ = false, marking_ = false;
  int calls_ = 0;
  int threads_ = 1;
  bool initial_ = true;
  int rebuilds_ = 0;
};

}  // namespace wm
