#pragma once
// Document-level operations shared by the GUI's reactions, the CLI and
// recipes: each turns user intent into document commands (never touching the
// document state directly), so all three front ends behave identically.

#include <memory>
#include <string>
#include <vector>

#include "document/document.h"

namespace wm {

// Reads a mesh file and pushes a SetGuideCommand. On error throws
// WireMeshError and leaves the document unchanged. Warnings from validation
// are appended to `warnings`. `embed`: store the geometry in the project
// (else path + hash).
// The new guide's ℓ: when the design's ℓ is implausible for it (above a
// quarter or below 1/2000 of its diagonal — a unit-size scan under the
// default ℓ = 10), the import sets ℓ to about diagonal / 60 in the same undo
// step and `note` says so.
void importGuide(Document& doc, const std::string& path, std::vector<std::string>* warnings = nullptr,
                 bool embed = false, std::string* note = nullptr);

// Pushes a SetGuideCommand with a guide already read (the workbench reads in
// the background), with the same ℓ fitting and one undo step as importGuide.
void setImportedGuide(Document& doc, std::shared_ptr<GuideSurface> guide, const GuideSource& source, std::string* note = nullptr);

// ℓ for a guide of this size: about diagonal / 60, two significant digits.
double suggestedEdgeLength(const GuideSurface& guide);

// Pushes a SetSettingsCommand with suggestedEdgeLength when the design's ℓ is
// implausible for its guide; returns what it did ("" when nothing).
std::string fitEdgeLengthToGuide(Document& doc);

// Pushes a SetGuideCommand with a built-in example (example_guides.h).
void useExampleGuide(Document& doc, const std::string& name, int resolution = 0);

// Starts a fresh design with an example guide: reset + useExampleGuide, then
// marks the document clean (File › New, `wiremesh-cli new --example`).
void newDocumentWithExample(Document& doc, const std::string& name);

}  // namespace wm
