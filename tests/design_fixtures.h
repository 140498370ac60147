#pragma once
// Designs the analysis and report tests start from, as a user builds them.

#include <memory>

#include "design/curve_tools.h"
#include "design/example_guides.h"
#include "design/integration.h"
#include "document/document.h"
#include "spatial/guide_queries.h"

namespace wm::test {

// The example cap with one Cauchy net on two meridians (what the user builds
// first): a Phase I net, not yet optimized.
inline DocumentState capCauchyDesign(double ell = 8) {
  DocumentState s;
  s.guide = std::make_shared<GuideSurface>(makeExampleGuide("cap"));
  const GuideQueries q(*s.guide);
  IntegrationOptions o;
  o.edgeLength = ell;
  const Vec3 top(0, 0, kExampleSphereRadius);
  ChebyshevNet net = integrateCauchy(q, planeSectionNear(*s.guide, Vec3::Zero(), Vec3(0, 1, 0), top),
                                     planeSectionNear(*s.guide, Vec3::Zero(), Vec3(1, 0, 0), top), o)
                         .net;
  s.nets.push_back(NetLayer{"net 1", net, true});
  return s;
}

}  // namespace wm::test
