#include "spatial/guide_cache.h"

#include <mutex>

#include "core/error.h"

namespace wm {

std::shared_ptr<GuideContext> guideContext(const std::shared_ptr<GuideSurface>& guide) {
  if (!guide) throw WireMeshError(ErrorKind::Usage, "there is no guide surface: open or import one first");
  static std::mutex mutex;
  static std::shared_ptr<GuideContext> cached;
  std::lock_guard<std::mutex> lock(mutex);
  if (cached && cached->guide == guide) return cached;
  cached.reset();
  auto c = std::make_shared<GuideContext>();
  c->guide = guide;
  c->queries = std::make_unique<GuideQueries>(*c->guide);
  cached = c;
  return c;
}

}  // namespace wm
