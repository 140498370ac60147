#pragma once
// Phase II net edits as document operations (§4.2): each runs the pure edit
// of design/net_edits.h on a copy of the net and pushes one ReplaceNetCommand,
// so every cut, reflection, translation and subdivision is one undo step.

#include <array>
#include <vector>

#include "design/net_edits.h"
#include "document/document.h"

namespace wm {

// Document operations (one undo step each). Throw WireMeshError(Usage) for a
// net that does not exist.
int cutCellsInDocument(Document& doc, int net, const std::vector<std::array<int, 2>>& cells, const std::vector<int>& cellIds = {});
void subdivideInDocument(Document& doc, int net);
ReflectionResult reflectInDocument(Document& doc, int net, const std::vector<std::array<int, 2>>& targets,
                                   const ReflectionOptions& options);
// Also throws Usage when `curve` does not exist or `run` is not a boundary run of the net.
TranslationResult translateInDocument(Document& doc, int net, const BoundaryRun& run, int curve,
                                      const TranslationOptions& options);

}  // namespace wm
