#pragma once
// A picture of the net on its guide for reports, rasterized in software:
// no OpenGL and no display, so `wiremesh-cli report` makes it on a headless
// machine too (an offscreen VTK window needs an X server in Debian's build).
// Orthographic, from an isometric direction turned to the design's principal
// axes; the guide's triangles Lambert-shaded in grey, the net's cells shaded
// by their mean |γ| against γmax (the workbench's colours),
// depth-buffered, with the net drawn over the guide it lies on.

#include <QColor>
#include <QImage>
#include <QSize>

#include <utility>
#include <vector>

#include "core/chebyshev_net.h"
#include "core/guide_surface.h"
#include "operations/seed_sweep.h"

namespace wm::ui {

// `guide` may be null. Throws nothing; an empty net gives the guide alone.
// `dots` are markers on the surface (the seed explorer's map), hidden where
// the surface in front covers them.
QImage renderNetPicture(const GuideSurface* guide, const ChebyshevNet& net, double shearLimit, QSize size,
                        const std::vector<std::pair<Vec3, QColor>>& dots = {});

// The seed map's colour for a share 0…1 of the target (the 3D view's too).
QColor seedShareColour(double share);

// The seed explorer's map as a report figure: the guide with each seed as a
// dot coloured by the largest share of the target any of its start angles
// covers (blue none → yellow all), a colour bar and a caption naming the
// best sample.
QImage renderSeedMap(const GuideSurface& guide, const std::vector<SweepSample>& samples, QSize size);

}  // namespace wm::ui
