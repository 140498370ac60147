#pragma once
// Self-intersections of a net (§4.2.4 Fig. 15: an optimized net may pass
// through itself where the guide folds). Live cells are split into two
// triangles; pairs of cells that share no vertex are tested for crossing.

#include <utility>
#include <vector>

#include "core/chebyshev_net.h"

namespace wm {

// Pairs (c1 < c2) of live cells whose surfaces cross, sorted.
std::vector<std::pair<int, int>> findSelfIntersections(const ChebyshevNet& net);
// The same for the net's cells at `positions` (one per net vertex), e.g. an
// optimizer's iterate.
std::vector<std::pair<int, int>> findSelfIntersections(const ChebyshevNet& net, const std::vector<Vec3>& positions);

// How many of `pairs` are not among `before` (both sorted): the crossings an
// optimization made.
int newSelfIntersections(const std::vector<std::pair<int, int>>& before, const std::vector<std::pair<int, int>>& pairs);
// Those of `pairs` themselves, sorted.
std::vector<std::pair<int, int>> newSelfIntersectionPairs(const std::vector<std::pair<int, int>>& before,
                                                          const std::vector<std::pair<int, int>>& pairs);

// Where a crossing pair lies: the midpoint of the two cells' centroids.
Vec3 crossingLocation(const ChebyshevNet& net, const std::pair<int, int>& pair);

// The cells taking part in any self-intersection, sorted.
std::vector<int> selfIntersectingCells(const std::vector<std::pair<int, int>>& pairs);

}  // namespace wm
