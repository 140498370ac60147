#pragma once
// A net's coarse level, for a coarse-to-fine start of the global optimizer.
//
// The first-order iteration's slow modes are the net's long ones: where a
// Phase I net must slide a quarter of the guide over to close, information
// crosses one cell per iteration, so the iterations to converge grow with the
// net's width (169 → 405 → 521 from 15k to 230k, docs/performance.md). On the
// coarse net those modes are a quarter as many cells long. Solved there, the
// coarse displacement is carried back to the fine start, and the fine run has
// the short modes left.
//
// The coarse net keeps every other vertex in both parameter directions: the
// vertices whose (i, j) have one parity (pi, pj), and a cell for each 2 × 2
// block of live fine cells over such a vertex, with ℓ_c = 2ℓ. It is the
// inverse of §4.2.5's subdivision: subdividing the coarse net gives the
// fine net's topology back where the blocks cover it.

#include <array>
#include <optional>
#include <utility>
#include <vector>

#include "core/chebyshev_net.h"

namespace wm {

struct CoarseNet {
  ChebyshevNet net;                     // ℓ_c = 2ℓ; (i, j) are the fine coordinates halved
  std::vector<int> fineOf;              // coarse vertex → the fine vertex it is
  std::array<int, 2> parity{0, 0};      // (pi, pj): the fine coordinates kept
  // Per fine vertex f, its interpolation from the coarse vertices:
  // taps[offsets[f] .. offsets[f + 1]) as (coarse vertex, weight), the
  // weights summing to 1; none: the vertex lies beside the blocks and is
  // filled from its neighbours (prolongPositions).
  std::vector<int> offsets;
  std::vector<std::pair<int, double>> taps;
  // The same by the two-point rule (bilinear), where the four-point one
  // would overshoot (prolongPositions).
  std::vector<int> linearOffsets;
  std::vector<std::pair<int, double>> linearTaps;
  // Per fine vertex, the vertex one wire edge away along +i, −i, +j, −j
  // (−1: none), from the live cells: the fill walks the wires on these.
  std::vector<std::array<int, 4>> wireSteps;
};

// The coarse level of `fine`'s live cells, with the parity that keeps the
// most blocks; nullopt when there is none worth solving: a cylinder (its
// period may be odd), coordinates that two live vertices or two live cells
// share (a parametric overlap, §4.2.3), or fewer than `minCells` blocks.
std::optional<CoarseNet> coarsenNet(const ChebyshevNet& fine, int minCells = 16);

// Fine positions from the coarse level's: a fine vertex inside the blocks
// is interpolated from its coarse vertices (the even ones are theirs, edge
// midpoints and cell centres by the four-point rule in each direction, the
// two-point one at the blocks' edge and where the coarse wires turn by more
// than the four-point rule can follow), one beside them continues the wires it sits on,
// and one with neither moves as its already placed neighbours did (breadth
// first over the wires). `keep` (per fine vertex, may be empty) marks
// vertices that stay at `fineStart` (pins). The result is off a curved guide
// by less than the chords' sagitta, (2ℓ)²κ/8; the caller projects it.
//
// Positions, not displacements: where the start is far from a net (the
// standard sphere's lifted grid, 168% edge error), the start's own shape
// carried along kept its bad edges (a warm start with 14% edge error).
// `filled` (optional, per fine vertex) is set for the vertices placed by the
// fill rather than interpolated.
std::vector<Vec3> prolongPositions(const CoarseNet& coarse, const std::vector<Vec3>& fineStart,
                                   const std::vector<Vec3>& coarseResult, const std::vector<char>& keep = {},
                                   std::vector<char>* filled = nullptr);

}  // namespace wm
