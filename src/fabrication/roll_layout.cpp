#include "fabrication/roll_layout.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "core/error.h"
#include "core/format.h"
#include "fabrication/flat_pattern.h"

namespace wm {

const char* wireOrientationName(WireOrientation w) { return w == WireOrientation::Bias ? "bias" : "straight"; }

double RollLayout::seamLength() const {
  double s = 0;
  for (const RollSeam& m : seams) s += m.length;
  return s;
}

namespace {

using Cell = std::array<int, 2>;

// The footprint of a set of cells in the roll's frame, unturned: straight
// (Δi, Δj)·ℓ; bias (range j − i, range i + j) over the cells' corners ·ℓ/√2.
std::array<double, 2> footprint(const std::vector<Cell>& cells, WireOrientation w, double ell) {
  if (w == WireOrientation::Straight) {
    int i0 = INT_MAX, i1 = INT_MIN, j0 = INT_MAX, j1 = INT_MIN;
    for (const Cell& c : cells) i0 = std::min(i0, c[0]), i1 = std::max(i1, c[0]), j0 = std::min(j0, c[1]), j1 = std::max(j1, c[1]);
    return {(i1 - i0 + 1) * ell, (j1 - j0 + 1) * ell};
  }
  int d0 = INT_MAX, d1 = INT_MIN, s0 = INT_MAX, s1 = INT_MIN;
  for (const Cell& c : cells) {
    d0 = std::min(d0, c[1] - c[0]), d1 = std::max(d1, c[1] - c[0]);
    s0 = std::min(s0, c[0] + c[1]), s1 = std::max(s1, c[0] + c[1]);
  }
  const double h = ell / std::sqrt(2.0);
  return {(d1 - d0 + 2) * h, (s1 - s0 + 2) * h};  // a cell's corners span 2 in j − i and in i + j
}

// Splits `cells` by the key of each cell's block, then each block into its
// 4-connected pieces.
std::vector<std::vector<Cell>> pieces(const std::vector<Cell>& cells, const std::function<std::array<int, 2>(const Cell&)>& block) {
  std::map<Cell, std::array<int, 2>> blockOf;
  for (const Cell& c : cells) blockOf[c] = block(c);
  std::set<Cell> seen;
  std::vector<std::vector<Cell>> out;
  for (const Cell& start : cells) {
    if (seen.count(start)) continue;
    std::vector<Cell> piece{start}, stack{start};
    seen.insert(start);
    const auto b = blockOf[start];
    while (!stack.empty()) {
      const Cell c = stack.back();
      stack.pop_back();
      for (const Cell& n : {Cell{c[0] + 1, c[1]}, Cell{c[0] - 1, c[1]}, Cell{c[0], c[1] + 1}, Cell{c[0], c[1] - 1}}) {
        auto it = blockOf.find(n);
        if (it == blockOf.end() || it->second != b || seen.count(n)) continue;
        seen.insert(n);
        piece.push_back(n);
        stack.push_back(n);
      }
    }
    out.push_back(std::move(piece));
  }
  return out;
}

int floorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// Shelves across the roll, first fit by decreasing length; each sheet turned
// to its shorter length along the roll when its longer side fits across.
double pack(std::vector<RollSheet>& sheets, const RollSpec& roll, double ell) {
  for (RollSheet& s : sheets) {
    const auto f = footprint(s.cells, roll.wires, ell);
    const bool turnedFits = f[1] <= roll.width * (1 + 1e-12);
    const bool straightFits = f[0] <= roll.width * (1 + 1e-12);
    s.turned = turnedFits && (!straightFits || f[1] > f[0]);
    s.across = s.turned ? f[1] : f[0];
    s.along = s.turned ? f[0] : f[1];
  }
  std::vector<int> order(sheets.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return sheets[a].along > sheets[b].along; });
  struct Shelf {
    double y, height, used;
  };
  std::vector<Shelf> shelves;
  double top = 0;
  for (int k : order) {
    RollSheet& s = sheets[k];
    Shelf* home = nullptr;
    for (Shelf& sh : shelves)
      if (sh.used + roll.gap + s.across <= roll.width * (1 + 1e-12) && s.along <= sh.height) {
        home = &sh;
        break;
      }
    if (!home) {
      shelves.push_back({shelves.empty() ? 0.0 : top + roll.gap, s.along, -roll.gap});
      home = &shelves.back();
      top = home->y + home->height;
    }
    s.x = home->used + roll.gap;
    s.y = home->y;
    home->used = s.x + s.across;
  }
  return top;
}

// The runs where two sheets meet and, on a cylinder, where the flattened
// net closes on itself (fabrication/flat_pattern.h: closingSides).
std::vector<RollSeam> seamsOf(const std::vector<RollSheet>& sheets, const ChebyshevNet& net) {
  const double ell = net.edgeLength();
  std::map<Cell, int> sheetOf;
  for (size_t k = 0; k < sheets.size(); ++k)
    for (const Cell& c : sheets[k].cells) sheetOf[c] = static_cast<int>(k);
  // Unit sides between cells of different sheets, keyed to merge into runs:
  // (a, b, direction, line, the closing partner's offset i, j) → positions
  // along the line.
  std::map<std::array<int, 6>, std::vector<int>> sides;
  for (const auto& [c, s] : sheetOf) {
    for (int d = 0; d < 2; ++d) {
      const Cell n = d == 0 ? Cell{c[0] + 1, c[1]} : Cell{c[0], c[1] + 1};
      auto it = sheetOf.find(n);
      if (it == sheetOf.end() || it->second == s) continue;
      const int a = std::min(s, it->second), b = std::max(s, it->second);
      // The side between (i, j) and (i + 1, j) lies on the line i + 1 along j.
      if (d == 0) sides[{a, b, 1, c[0] + 1, 0, 0}].push_back(c[1]);
      else sides[{a, b, 0, c[1] + 1, 0, 0}].push_back(c[0]);
    }
  }
  // A closing side starts at the grid point where the cell's missing
  // neighbour would be: the cell lies just before it, the neighbour's copy
  // a period on. Sheet A holds the side itself (the same sheet, when the net
  // is one).
  for (const ClosingSide& k : closingSides(net)) {
    const Cell cell = k.direction == 1 ? Cell{k.from[0] - 1, k.from[1]} : Cell{k.from[0], k.from[1] - 1};
    const Cell partner{k.from[0] + k.partner[0], k.from[1] + k.partner[1]};
    const int a = sheetOf.at(cell), b = sheetOf.at(partner);
    const int line = k.direction == 1 ? k.from[0] : k.from[1], at = k.direction == 1 ? k.from[1] : k.from[0];
    sides[{a, b, k.direction, line, k.partner[0], k.partner[1]}].push_back(at);
  }
  std::vector<RollSeam> out;
  for (auto& [key, at] : sides) {
    std::sort(at.begin(), at.end());
    for (size_t k = 0; k < at.size();) {
      size_t e = k + 1;
      while (e < at.size() && at[e] == at[e - 1] + 1) ++e;
      RollSeam m;
      m.sheetA = key[0], m.sheetB = key[1], m.direction = key[2], m.line = key[3];
      m.closesTo = {key[4], key[5]};
      m.from = at[k], m.to = at[e - 1] + 1;
      m.length = (m.to - m.from) * ell;
      out.push_back(m);
      k = e;
    }
  }
  return out;
}

}  // namespace

RollLayout planRollLayout(const ChebyshevNet& net, const RollSpec& roll) {
  std::set<Cell> unique;
  for (const NetCell& c : net.cells())
    if (c.live) unique.insert({c.i, c.j});
  if (unique.empty()) throw WireMeshError(ErrorKind::Usage, "roll layout: the net has no live cells");
  const double ell = net.edgeLength();
  const double cellWidth = roll.wires == WireOrientation::Straight ? ell : std::sqrt(2.0) * ell;
  if (!(roll.width > 0) || !std::isfinite(roll.width))
    throw WireMeshError(ErrorKind::Usage, "roll layout: the roll width must be a positive number, not " + numberText(roll.width));
  if (roll.width < cellWidth * (1 - 1e-12))
    throw WireMeshError(ErrorKind::Usage, "roll layout: a roll " + numberText(roll.width) + " wide is narrower than one cell (" +
                                              numberText(cellWidth) + " with the wires " + wireOrientationName(roll.wires) + ")");
  if (!(roll.gap >= 0) || !std::isfinite(roll.gap))
    throw WireMeshError(ErrorKind::Usage, "roll layout: the gap between sheets must be ≥ 0, not " + numberText(roll.gap));
  const std::vector<Cell> cells(unique.begin(), unique.end());
  RollLayout best;
  best.roll = roll;
  best.netArea = static_cast<double>(cells.size()) * ell * ell;
  const auto whole = footprint(cells, roll.wires, ell);
  const bool fits = std::min(whole[0], whole[1]) <= roll.width * (1 + 1e-12);
  auto consider = [&](std::vector<std::vector<Cell>> parts) {
    RollLayout l;
    l.roll = roll;
    l.netArea = best.netArea;
    l.fitsWhole = fits;
    for (auto& p : parts) {
      RollSheet s;
      s.box = {INT_MAX, INT_MAX, INT_MIN, INT_MIN};
      for (const Cell& c : p) {
        s.box[0] = std::min(s.box[0], c[0]), s.box[1] = std::min(s.box[1], c[1]);
        s.box[2] = std::max(s.box[2], c[0] + 1), s.box[3] = std::max(s.box[3], c[1] + 1);
      }
      s.cells = std::move(p);
      l.sheets.push_back(std::move(s));
    }
    l.lengthUsed = pack(l.sheets, roll, ell);
    l.materialArea = l.lengthUsed * roll.width;
    l.waste = l.materialArea - l.netArea;
    if (best.sheets.empty() || l.lengthUsed < best.lengthUsed * (1 - 1e-12) ||
        (std::abs(l.lengthUsed - best.lengthUsed) <= 1e-12 * best.lengthUsed && l.sheets.size() < best.sheets.size()))
      best = std::move(l);
  };
  if (fits) consider({cells});
  if (fits && !roll.splitToSave) {
    // one sheet: no seams but a cylinder's closing one
  } else if (roll.wires == WireOrientation::Straight) {
    // Strips of k cells cut along i-lines (or j-lines), offsets tried.
    const int k = static_cast<int>(std::floor(roll.width / ell * (1 + 1e-12)));
    for (int d = 0; d < 2; ++d)
      for (int t = 0; t < std::min(k, 16); ++t) {
        const int offset = t * k / std::min(k, 16);
        consider(pieces(cells, [&](const Cell& c) { return std::array<int, 2>{floorDiv(c[d] - offset, k), 0}; }));
      }
  } else {
    // Square blocks of s cells: a block's j − i spans 2s, √2·s·ℓ across.
    const int s = std::max(1, static_cast<int>(std::floor(roll.width / cellWidth * (1 + 1e-12))));
    for (int t = 0; t < std::min(s, 8); ++t) {
      const int offset = t * s / std::min(s, 8);
      consider(pieces(cells, [&](const Cell& c) { return std::array<int, 2>{floorDiv(c[0] - offset, s), floorDiv(c[1] - offset, s)}; }));
    }
  }
  best.seams = seamsOf(best.sheets, net);
  return best;
}

}  // namespace wm
