#pragma once
// The guide's spatial structures (BVH and triangle hash, GuideQueries), built
// once per guide and kept alive with it: every Phase I tool, the brush, the
// optimizer and the analysis ask here instead of building their own.

#include <memory>

#include "core/guide_surface.h"
#include "spatial/guide_queries.h"

namespace wm {

struct GuideContext {
  std::shared_ptr<GuideSurface> guide;
  std::unique_ptr<GuideQueries> queries;
};

// The structures for `guide` (throws WireMeshError(Usage) when there is none).
// Cheap to call again: the context of the last guide asked for is kept until
// another guide is asked for (one guide's BVH and hash in memory; a weak cache
// rebuilt them for every recipe operation, curve and brush dab once the last
// holder let go).
std::shared_ptr<GuideContext> guideContext(const std::shared_ptr<GuideSurface>& guide);

}  // namespace wm
