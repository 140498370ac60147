#pragma once
// Document-level operations shared by the GUI's reactions, the CLI and
// recipes: each turns user intent into document commands (never touching the
// document state directly), so all three front ends behave identically.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "document/document.h"

namespace wm {

// How a mesh file's numbers become the guide's (issue: units and scale).
// The unit is the file's own declaration (core/length_unit.h: declaredUnit)
// unless `unit` says otherwise; then the coordinates are multiplied by
// `scale` and, with `convertTo`, converted to that unit (a scan in metres
// designed in millimetres: unit m, convertTo mm, factor 1000).
struct GuideImportOptions {
  std::optional<LengthUnit> unit;       // what the file's numbers are in (overrides the file)
  double scale = 1.0;                   // > 0: multiplies every coordinate
  std::optional<LengthUnit> convertTo;  // the guide's unit after the import
};

// The guide `read` from a file under `options`: its unit set, scaled. The
// factor applied is added to `source->scale`. Notes say what was assumed or
// changed ("… does not declare its unit; its numbers are taken as mm").
// Throws WireMeshError(Usage) for a scale that is not a positive number.
// `read` is the caller's own (not yet in a document): its unit is set in
// place, and only a scale makes a new guide.
std::shared_ptr<GuideSurface> applyImportOptions(std::shared_ptr<GuideSurface> read, const GuideImportOptions& options,
                                                 GuideSource* source, std::vector<std::string>* notes);

// The whole design multiplied by `factor` > 0 — guide, curves, nets and ℓ —
// with the guide's unit then `unit` (if given): a unit change
// that keeps the part's physical size (mm → m: factor 0.001), or a resize.
// Shear, γmax and W do not change. Pushes one ReplaceStateCommand.
// Throws WireMeshError(Usage) without a guide or for a bad factor.
void scaleDesign(Document& doc, double factor, std::optional<LengthUnit> unit = std::nullopt);
// The same as a value: the scaled state and the command's text, without a
// document, so the workbench can make it off the UI thread (rebuilding a
// large guide takes a while) and push it when done.
struct ScaledDesign {
  DocumentState state;
  QString text;
};
ScaledDesign scaledDesign(const DocumentState& state, double factor, std::optional<LengthUnit> unit = std::nullopt);
// The factor and unit for "convert the design to `unit`" (the guide's unit to it).
double conversionFactorTo(const Document& doc, LengthUnit unit);

// Reads a mesh file and pushes a SetGuideCommand. On error throws
// WireMeshError and leaves the document unchanged. Warnings from validation
// are appended to `warnings`. `embed`: store the geometry in the project
// (else path + hash).
// The new guide's ℓ: when the design's ℓ is implausible for it (above a
// quarter or below 1/2000 of its diagonal — a unit-size scan under the
// default ℓ = 10), the import sets ℓ to about diagonal / 60 in the same undo
// step and `note` says so.
void importGuide(Document& doc, const std::string& path, std::vector<std::string>* warnings = nullptr,
                 bool embed = false, std::string* note = nullptr, const GuideImportOptions& options = {});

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
