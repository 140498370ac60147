#pragma once
// Document-level operations shared by the GUI's reactions, the CLI and
// recipes: each turns user intent into document commands (never touching the
// document state directly), so all three front ends behave identically.

#include <string>
#include <vector>

#include "document/document.h"

namespace wm {

// Reads a mesh file and pushes a SetGuideCommand. On error throws
// WireMeshError and leaves the document unchanged. Warnings from validation
// are appended to `warnings`. `embed`: store the geometry in the project
// (else path + hash).
void importGuide(Document& doc, const std::string& path, std::vector<std::string>* warnings = nullptr,
                 bool embed = false);

// Pushes a SetGuideCommand with a built-in example (example_guides.h).
void useExampleGuide(Document& doc, const std::string& name, int resolution = 0);

// Starts a fresh design with an example guide: reset + useExampleGuide, then
// marks the document clean (File › New, `wiremesh-cli new --example`).
void newDocumentWithExample(Document& doc, const std::string& name);

}  // namespace wm
