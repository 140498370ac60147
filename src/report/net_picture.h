#pragma once
// A picture of the net on its guide for reports, rasterized in software:
// no OpenGL and no display, so `wiremesh-cli report` makes it on a headless
// machine too (an offscreen VTK window needs an X server in Debian's build).
// Orthographic, from an isometric direction turned to the design's principal
// axes; the guide's triangles Lambert-shaded in grey, the net's cells shaded
// by their mean |γ| against γmax (the workbench's colours),
// depth-buffered, with the net drawn over the guide it lies on.

#include <QImage>
#include <QSize>

#include "core/chebyshev_net.h"
#include "core/guide_surface.h"

namespace wm::ui {

// `guide` may be null. Throws nothing; an empty net gives the guide alone.
QImage renderNetPicture(const GuideSurface* guide, const ChebyshevNet& net, double shearLimit, QSize size);

}  // namespace wm::ui
