// The Phase II tools at interactive sizes: how long one click or one edit
// takes on nets of 15k, 60k and 230k vertices (the optimizer's sizes) and one
// brush dab on a 40k- and a 160k-vertex guide. Each row is the median of
// several runs. Prints a Markdown table (docs/performance.md).
//
//   build/release/bin/bench_design_tools [--repeats R]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "analysis/design_analysis.h"
#include "design/example_guides.h"
#include "design/net_edits.h"
#include "design/net_selection.h"
#include "design/weight_brush.h"
#include "document/commands.h"
#include "document/document.h"
#include "operations/net_operations.h"
#include "operations/paint_weights.h"

#include "bench_timing.h"
#include "standard_problem.h"

using namespace wm;

namespace {

double medianMs(int repeats, const std::function<void()>& f) { return 1000 * bench::medianSeconds(repeats, f); }

// Times `f`, then prints its row; the note is computed after the runs (it
// reads what they produced).
void row(const char* what, int size, int repeats, const std::function<void()>& f, const std::function<std::string()>& note = {}) {
  const double ms = medianMs(repeats, f);
  std::printf("| %s | %d | %.3f | %s |\n", what, size, ms, note ? note().c_str() : "");
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 5;
  for (int k = 1; k < argc; ++k)
    if (!std::strcmp(argv[k], "--repeats") && k + 1 < argc) repeats = std::max(1, std::atoi(argv[++k]));
  std::printf("| operation | vertices | ms (median of %d) | note |\n|---|---|---|---|\n", repeats);
  for (int n : {121, 244, 479}) {
    // An exact rhombic net (80° corners) lifted into a gentle dome, so rays
    // and extensions see a curved sheet.
    ChebyshevNet net = makePlanarRhombicNet(n, n, 1.0, 80 * kPi / 180);
    const int nv = net.vertexCount();
    const Vec3 centre = 0.25 * (net.position(net.cell(net.cellCount() / 2).v[0]) + net.position(net.cell(net.cellCount() / 2).v[1]) +
                                net.position(net.cell(net.cellCount() / 2).v[2]) + net.position(net.cell(net.cellCount() / 2).v[3]));
    int picked = -1;
    row("pickCell (one click)", nv, repeats, [&] { picked = pickCell(net, centre + Vec3(0, 0, 10), Vec3(0, 0, -1)).value_or(-1); }, [&] { return std::string(picked >= 0 ? "hit" : "MISSED"); });
    const Vec3 corner = net.position(0) + Vec3(0.3, -0.02, 0);
    bool edge = false;
    row("pickBoundaryEdge (Shift+click)", nv,
        repeats, [&] { edge = pickBoundaryEdge(net, corner + Vec3(0, 0, 10), Vec3(0, 0, -1), 0.35).has_value(); }, [&] { return std::string(edge ? "hit" : "MISSED"); });
    std::vector<BoundaryRun> runs;
    row("boundaryRuns (the run list)", nv, repeats, [&] { runs = boundaryRuns(net); }, [&] { return std::string(std::to_string(runs.size()) + " runs"); });
    NetSelection pick;
    pick.cellIds = {net.cellCount() / 2};
    NetSelection region;
    row("grow a pick by 10 rings", nv, repeats, [&] { region = pick.grown(net, 10); }, [&] { return std::string(std::to_string(region.cellIds.size()) + " cells"); });
    std::vector<int> overlaps;
    row("overlappingCells (after every edit)", nv, repeats, [&] { overlaps = overlappingCells(net); }, [&] { return std::string(""); });
    // Edits through the document, as the GUI makes them (copy, edit, push).
    Document doc;
    doc.push(new AddNetCommand(&doc, NetLayer{"bench", net, true}));
    GuideCurve profile;
    const auto top = boundaryRunAt(net, WireDirection::AlongI, 0, n);
    const Vec3 start = net.position(net.vertexCount() - 1 - n);  // vertex (0, n)
    profile.points = {start, start + Vec3(0, 10, 5)};
    doc.push(new AddCurveCommand(&doc, CurveLayer{"profile", profile, true}));
    int made = 0;
    row("translate the top run 10 rows (+ undo)", nv, repeats, [&] {
          TranslationOptions o;
          o.maxRows = 10;
          made = translateInDocument(doc, 0, *top, 0, o).made;
          doc.undoStack()->undo();
        }, [&] { return std::string(std::to_string(made) + " cells"); });
    row("reflect the whole ring (+ undo)", nv, repeats, [&] {
          made = reflectInDocument(doc, 0, boundarySlots(doc.nets()[0].net), {}).made;
          doc.undoStack()->undo();
        }, [&] { return std::string(std::to_string(made) + " cells"); });
    row("cut a 20 × 20 block (+ undo)", nv, repeats, [&] {
          const NetSelection s = NetSelection::rectangle(n / 2, n / 2, n / 2 + 20, n / 2 + 20);
          made = cutCellsInDocument(doc, 0, s.cellList());
          doc.undoStack()->undo();
        }, [&] { return std::string(std::to_string(made) + " cells"); });
    row("subdivide (+ undo)", nv, std::max(1, repeats / 2), [&] {
          subdivideInDocument(doc, 0);
          doc.undoStack()->undo();
        }, [&] { return std::string(""); });
  }
  // The Analysis dock after an edit (the whole analysis) and after a new
  // Hazzidakis rectangle alone (the net-wide parts reused: design_analysis.h),
  // on the standard problem's lifted grids.
  for (int n : {122, 244, 480}) {
    DocumentState s;
    s.guide = std::make_shared<GuideSurface>(bench::unitSphereGuide());
    s.nets.push_back(NetLayer{"grid", bench::sphereGridNet(n), true});
    s.settings.edgeLength = s.nets[0].net.edgeLength();
    const ParamRect whole = *defaultCheckRectangle(s.nets[0].net);
    const ParamRect part{whole.i0, whole.j0, whole.i0 + whole.width() / 2, whole.j1};
    const int nv = s.nets[0].net.vertexCount();
    row("analyzeDesign (after an edit: everything)", nv, std::max(1, repeats / 2), [&] { analyzeDesign(s, 0, whole); });
    NetAnalysisCache cache;
    analyzeDesign(s, 0, whole, {}, &cache);
    bool flip = false;
    row("analyzeDesign, a new rectangle (net-wide parts reused)", nv, repeats, [&] {
      analyzeDesign(s, 0, (flip = !flip) ? part : whole, {}, &cache);
    }, [&] { return std::to_string(cache.reused) + " reused"; });
  }
  for (int res : {100, 200}) {
    Document doc;
    doc.push(new SetGuideCommand(&doc, std::make_shared<GuideSurface>(makeExampleGuide("sphere", res)), GuideSource{{}, "sphere", true}));
    const GuideSurface& g = *doc.guide();
    WeightBrush b;
    b.radius = 0.05 * g.boundingBox().diagonal();
    const Vec3 c = g.position(g.vertexCount() / 2);
    int changed = 0;
    row("brushDab (one dab, r = 5% of the diagonal)", g.vertexCount(),
        repeats, [&] { changed = static_cast<int>(brushDab(g, doc.weights(), c, b).size()); }, [&] { return std::string(std::to_string(changed) + " vertices"); });
    const int stroke = newStrokeId();
    row("paintDab into the document", g.vertexCount(), repeats, [&] { paintDab(doc, stroke, c, b); }, [&] { return std::string("merged into one step"); });
  }
  return 0;
}
