#pragma once
// §4.2.4 painted closeness weights: the brush that paints W onto the guide.
//
// "The designer paints weights onto the guide surface to indicate where a
// close fit should be prioritized." W lives on the guide's vertices and is
// interpolated linearly across faces (GuideSurface::weightAt); the
// optimizer's closeness term reads W(P(x_i)) when a run starts.
//
// A dab changes the vertices within `radius` of its centre with the smooth
// falloff f(d) = (1 − (d/r)²)², so a stroke of overlapping dabs leaves no
// seams. A stroke is a sequence of dabs with one stroke id: the document
// merges them into one undo step (operations/paint_weights.h).

#include <map>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/guide_weights.h"

namespace wm {

class GuideSurface;

enum class BrushMode {
  Add,       // W += strength · f
  Subtract,  // W −= strength · f (never below 0)
  Smooth,    // W ← W + strength · f · (mean of the one-ring's W − W)
};
const char* brushModeName(BrushMode m);  // "add", "subtract", "smooth"
bool brushModeFromName(const std::string& name, BrushMode* m);

struct WeightBrush {
  BrushMode mode = BrushMode::Add;
  double radius = 10;      // model units
  double strength = 0.5;   // W per dab at the centre (add, subtract); blend in [0, 1] (smooth)
  double maxWeight = 100;  // W stays within [0, maxWeight]
  // Throws WireMeshError(Usage) naming the first impossible value.
  void validate() const;
};

// The falloff at distance d from the centre: 1 at the centre, 0 from r on,
// with zero slope at both ends.
double brushFalloff(double d, double radius);

// The new weight of every vertex one dab at `centre` changes on `weights`,
// the guide's W (vertex → W); vertices the dab leaves as they are do not appear.
std::map<int, double> brushDab(const GuideSurface& guide, const GuideWeights& weights, const Vec3& centre,
                               const WeightBrush& brush);

// A stroke's dabs applied in memory, one after another, each to W as the
// dabs before it left it. From the second dab on, the guide's vertices are
// bucketed once into cells of the brush's radius, so a dab costs the vertices near it, not the whole
// guide: a recipe's stroke of 10⁴ dabs across a 10⁵-vertex scan stays in
// milliseconds (every dab scanning every vertex took seconds).
class BrushStroke {
 public:
  // Throws WireMeshError(Usage) for an impossible brush.
  BrushStroke(const GuideSurface& guide, const GuideWeights& start, const WeightBrush& brush);
  // One dab at `centre` (a point on the guide). Returns the vertices it changed.
  int dab(const Vec3& centre);
  // vertex → W after the dabs so far, for every vertex whose W differs from the start.
  std::map<int, double> changed() const;

 private:
  double weightNow(int v) const;
  void bucketVertices();  // from the second dab on
  template <class Visit>
  void forVerticesNear(const Vec3& centre, Visit&& visit) const;

  const GuideSurface& guide_;
  GuideWeights start_;
  WeightBrush brush_;
  std::map<int, double> now_;  // W where a dab changed it
  Vec3 origin_ = Vec3::Zero();
  double cell_ = 1;
  int dabs_ = 0;
  bool bucketed_ = false;
  std::vector<std::pair<unsigned long long, int>> buckets_;  // (cell key, vertex), sorted
};

// A fresh stroke id: the GUI takes one per mouse press, recipes one per stroke.
int newStrokeId();

}  // namespace wm
