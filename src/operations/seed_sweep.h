#pragma once
// The seed explorer: where to start the net and in which direction decides
// how much of the part a net covers within γmax (§3.3, §4.1), and today's
// draping tools leave it to trial. A sweep integrates (and optionally
// optimizes) one net per sample — a seed point on the guide × a start
// orientation — and records what each covers, so the best start is found
// and any sample turned into a design.
//
// A plan (JSON, docs/fabrication.md) names the design, the tool, the seeds
// (a grid over the guide seen from one side, or explicit points) and the
// angles. Sample k is seed k / A, angle k % A (A angles): the numbering is
// the plan's, so a sweep can run as N independent shards (sample k belongs
// to shard k % N) and the merged rows equal the single run's, row for row.

#include <QString>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "document/document.h"
#include "operations/design_tools.h"

namespace wm {

struct SweepPlan {
  QString file;                       // where the plan was read from (messages)
  DocumentState design;               // the guide and the settings (ℓ, γmax) the samples start from
  IntegrationMethod method = IntegrationMethod::Cauchy;  // cauchy or zigzag
  std::vector<Vec3> seeds;            // points near the guide (each sample projects its own)
  std::vector<double> anglesDeg;      // start orientations
  double crossingDeg = 90;            // Cauchy: the angle between the two start curves
  Vec3 axis = Vec3::UnitZ();          // zig-zag: the loop's plane normal at angle 0 (tilted by the angle)
  int optimizeIterations = 0;         // > 0: each net is optimized that long (one thread per sample)
  std::optional<BoundingBox> target;  // the region to cover (guide area inside the box); none: the whole guide
  int sampleCount() const { return static_cast<int>(seeds.size() * anglesDeg.size()); }
};

// The design's guide, its source, weights and settings without its curves
// and nets: what every sample starts from (a project's own 55k-vertex net
// is not copied for each).
DocumentState sweepBase(const DocumentState& design);

// Reads a plan; relative paths are relative to it. Throws WireMeshError
// naming the file and the field (Parse, Usage) or the project's own errors.
SweepPlan readSweepPlan(const QString& path);

// Seeds on an nx × ny grid over the guide seen from `from` ("+z": from
// above): where rays along the view first meet the guide.
std::vector<Vec3> sweepGridSeeds(const std::shared_ptr<GuideSurface>& guide, int nx, int ny, const std::string& from);

struct SweepSample {
  int index = 0;                 // in the plan's numbering
  Vec3 seed = Vec3::Zero();      // on the guide
  double angleDeg = 0;
  std::string status = "ok";     // "ok", or why the sample made no net (one line)
  int liveCells = 0;
  double coveredArea = 0;        // guide area under the live cells whose corners are all within γmax (once: singleCoverShares)
  double targetFraction = 0;     // of the target region's area (cells centred in it), ≤ 1
  double peakShearDeg = 0, meanShearDeg = 0;  // over the live cells' corners
  double sheetWidth = 0, sheetHeight = 0;     // the flattened net's sheet (design unit)
};

// Per listed cell (indices into net.cells()), the share of its area that
// is ground it alone covers: ½ where another sheet of the same net lies over
// it, else 1. A net that wraps round a closed part comes back over its own
// start; counting that ground twice would rank a wrapping net above one that
// covers more of the part. "Another sheet": a listed cell whose centre is
// within ℓ of this one's but whose (i, j) is more than two cells away (one
// sheet's cells that near are its neighbours).
std::vector<double> singleCoverShares(const ChebyshevNet& net, const std::vector<int>& cells);

// The samples of `shard` (1-based) of `shards`, in index order, on `threads`
// workers (0: all cores). `progress` (samples done, of the shard's) may stop
// it by returning false (WireMeshError(Cancelled)).
std::vector<SweepSample> runSweep(const SweepPlan& plan, int shard = 1, int shards = 1, int threads = 0,
                                  const std::function<bool(int, int)>& progress = {});

// The design of one sample: the plan's design with the two start curves
// (one loop for the zig-zag) and the sample's net, as a document state
// (wiremesh-cli sweep pick, the explorer's "Use this seed").
DocumentState sampleDesign(const SweepPlan& plan, int index);

// Adds sample `index`'s start curves and net to `doc` (whose guide must be
// the plan's) as one undo step named after the sample; returns the net's
// index. The explorer's "Use this seed" and `wiremesh-cli sweep pick`.
int useSweepSample(Document& doc, const SweepPlan& plan, int index);
// Its second half: adds `sample` (sampleDesign(plan, index), made perhaps on
// another thread) to `doc`, after the same guide check.
int addSweepSample(Document& doc, const SweepPlan& plan, int index, DocumentState sample);

// Per seed, the largest share of the target any of its angles covered (a
// sample without a net counts 0): the map the dock and the figure draw.
std::vector<std::pair<Vec3, double>> seedShares(const std::vector<SweepSample>& samples);

// The sample with the largest covered area (ties: the lower index); -1 if
// no sample made a net.
int bestSample(const std::vector<SweepSample>& samples);

// CSV: a header line and one line per sample, numbers with 17 significant
// digits so rows compare exactly.
std::string sweepCsv(const std::vector<SweepSample>& samples);
// Reads sweepCsv's format (throws WireMeshError(Parse) naming `source` and the line).
std::vector<SweepSample> parseSweepCsv(const std::string& text, const std::string& source);
// Joins shards: every index once, sorted. Throws WireMeshError(Validation) on a
// repeated index (the same shard twice).
std::vector<SweepSample> mergeSweeps(const std::vector<std::vector<SweepSample>>& parts);

}  // namespace wm
