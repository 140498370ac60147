#include "model/net_edits.h"

#include <algorithm>
#include <map>
#include <set>

#include "model/commands.h"
#include "model/error.h"

namespace wm {

int cutCells(ChebyshevNet& net, const std::vector<std::array<int, 2>>& cells) {
  std::set<std::array<int, 2>> wanted;
  for (const auto& ij : cells) wanted.insert(net.canonicalParams(ij[0], ij[1]));
  int cut = 0;
  for (int c = 0; c < net.cellCount(); ++c) {
    const NetCell& cell = net.cell(c);
    if (cell.live && wanted.count(net.canonicalParams(cell.i, cell.j))) {
      net.setCellLive(c, false);
      ++cut;
    }
  }
  return cut;
}

std::vector<int> overlappingCells(const ChebyshevNet& net) {
  std::map<std::array<int, 2>, std::vector<int>> at;
  for (int c = 0; c < net.cellCount(); ++c)
    if (net.cell(c).live) at[net.canonicalParams(net.cell(c).i, net.cell(c).j)].push_back(c);
  std::vector<int> out;
  for (const auto& [ij, cs] : at)
    if (cs.size() > 1) out.insert(out.end(), cs.begin(), cs.end());
  std::sort(out.begin(), out.end());
  return out;
}

ChebyshevNet subdivideNet(const ChebyshevNet& net) {
  const ChebyshevNet::Period p = net.period();
  ChebyshevNet out(net.edgeLength() / 2, net.topology(), {2 * p[0], 2 * p[1]});
  // Even vertices first, at doubled coordinates, in the same order, so vertex
  // v of the input is vertex v of the output.
  for (const NetVertex& v : net.vertices()) out.addVertex(v.position, 2 * v.i, 2 * v.j);
  std::map<std::pair<int, int>, int> midpoint;  // (a, b), a < b → new vertex
  auto mid = [&](int a, int b) {
    const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
    if (auto it = midpoint.find(key); it != midpoint.end()) return it->second;
    const NetVertex &va = net.vertex(a), &vb = net.vertex(b);
    const int id = out.addVertex(0.5 * (va.position + vb.position), va.i + vb.i, va.j + vb.j);
    midpoint.emplace(key, id);
    return id;
  };
  for (const NetCell& c : net.cells()) {
    const auto& v = c.v;  // v0 (i,j), v1 (i+1,j), v2 (i+1,j+1), v3 (i,j+1)
    const int m01 = mid(v[0], v[1]), m12 = mid(v[1], v[2]), m23 = mid(v[3], v[2]), m03 = mid(v[0], v[3]);
    Vec3 centre = Vec3::Zero();
    for (int k : v) centre += 0.25 * net.position(k);
    const int ctr = out.addVertex(centre, 2 * c.i + 1, 2 * c.j + 1);
    const int I = 2 * c.i, J = 2 * c.j;
    out.addCell({v[0], m01, ctr, m03}, I, J, c.live);
    out.addCell({m01, v[1], m12, ctr}, I + 1, J, c.live);
    out.addCell({ctr, m12, v[2], m23}, I + 1, J + 1, c.live);
    out.addCell({m03, ctr, m23, v[3]}, I, J + 1, c.live);
  }
  return out;
}

namespace {
void checkNet(const Document& doc, int net, const char* what) {
  if (net < 0 || net >= static_cast<int>(doc.nets().size()))
    throw WireMeshError(ErrorKind::Usage, std::string(what) + ": there is no net " + std::to_string(net) + " (the design has " +
                                              std::to_string(doc.nets().size()) + ")");
}
}  // namespace

int cutCellsInDocument(Document& doc, int net, const std::vector<std::array<int, 2>>& cells) {
  checkNet(doc, net, "cut");
  ChebyshevNet edited = doc.nets()[net].net;
  const int n = cutCells(edited, cells);
  if (n > 0) doc.push(new ReplaceNetCommand(&doc, net, std::move(edited), QStringLiteral("Cut %1 cell(s)").arg(n)));
  return n;
}

void subdivideInDocument(Document& doc, int net) {
  checkNet(doc, net, "subdivide");
  doc.push(new ReplaceNetCommand(&doc, net, subdivideNet(doc.nets()[net].net),
                                 QStringLiteral("Subdivide (ℓ → %1)").arg(doc.nets()[net].net.edgeLength() / 2)));
}

}  // namespace wm
