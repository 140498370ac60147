#include "operations/net_operations.h"

#include <utility>

#include "core/error.h"
#include "document/commands.h"

namespace wm {

namespace {
void checkNet(const Document& doc, int net, const char* what) {
  if (net < 0 || net >= static_cast<int>(doc.nets().size()))
    throw WireMeshError(ErrorKind::Usage, std::string(what) + ": there is no net " + std::to_string(net) + " (the design has " +
                                              std::to_string(doc.nets().size()) + ")");
}
}  // namespace

int cutCellsInDocument(Document& doc, int net, const std::vector<std::array<int, 2>>& cells, const std::vector<int>& cellIds) {
  checkNet(doc, net, "cut");
  ChebyshevNet edited = doc.nets()[net].net;
  const int n = cutCellsById(edited, cellIds) + cutCells(edited, cells);
  if (n > 0) doc.push(new ReplaceNetCommand(&doc, net, std::move(edited), QStringLiteral("Cut %1 cell(s)").arg(n)));
  return n;
}

ReflectionResult reflectInDocument(Document& doc, int net, const std::vector<std::array<int, 2>>& targets,
                                   const ReflectionOptions& options) {
  checkNet(doc, net, "reflect");
  ChebyshevNet edited = doc.nets()[net].net;
  ReflectionResult r = reflectCells(edited, targets, options);
  if (r.made > 0)
    doc.push(new ReplaceNetCommand(&doc, net, std::move(edited),
                                   QStringLiteral("Reflect (%1, %2 cells)")
                                       .arg(options.variant == ReflectionVariant::Strict ? "strict" : "relaxed")
                                       .arg(r.made)));
  return r;
}

TranslationResult translateInDocument(Document& doc, int net, const BoundaryRun& run, int curve,
                                      const TranslationOptions& options) {
  checkNet(doc, net, "translate");
  if (curve < 0 || curve >= static_cast<int>(doc.curves().size()))
    throw WireMeshError(ErrorKind::Usage, "translate: there is no curve " + std::to_string(curve) + " (the design has " +
                                              std::to_string(doc.curves().size()) + ")");
  ChebyshevNet edited = doc.nets()[net].net;
  TranslationResult r = extendByTranslation(edited, run, doc.curves()[curve].curve, options);
  if (r.made > 0)
    doc.push(new ReplaceNetCommand(&doc, net, std::move(edited),
                                   QStringLiteral("Translate along '%1' (%2 cells)")
                                       .arg(QString::fromStdString(doc.curves()[curve].name))
                                       .arg(r.made)));
  return r;
}

void subdivideInDocument(Document& doc, int net) {
  checkNet(doc, net, "subdivide");
  doc.push(new ReplaceNetCommand(&doc, net, subdivideNet(doc.nets()[net].net),
                                 QStringLiteral("Subdivide (ℓ → %1)").arg(doc.nets()[net].net.edgeLength() / 2)));
}

}  // namespace wm
