#include "operations/document_actions.h"

#include <QFileInfo>

#include <cmath>

#include "design/example_guides.h"
#include "document/commands.h"
#include "core/format.h"
#include "io/mesh_io.h"

#include <QUndoStack>

namespace wm {

namespace {
double twoDigits(double x) {
  const double scale = std::pow(10.0, std::floor(std::log10(x)) - 1);
  return std::round(x / scale) * scale;
}
}  // namespace

double suggestedEdgeLength(const GuideSurface& guide) {
  return twoDigits(std::max(1e-12, guide.boundingBox().diagonal() / 60.0));
}

std::string fitEdgeLengthToGuide(Document& doc) {
  const GuideSurface* g = doc.guide();
  if (!g) return {};
  const double diagonal = g->boundingBox().diagonal(), ell = doc.settings().edgeLength;
  if (ell <= diagonal / 4 && ell >= diagonal / 2000) return {};
  DesignSettings s = doc.settings();
  s.edgeLength = suggestedEdgeLength(*g);
  doc.push(new SetSettingsCommand(&doc, s));
  return "ℓ = " + numberText(ell) + " did not fit a guide of diagonal " + numberText(diagonal) + "; ℓ is now " +
         numberText(s.edgeLength) + " (about the diagonal / 60)";
}

void setImportedGuide(Document& doc, std::shared_ptr<GuideSurface> guide, const GuideSource& source, std::string* note) {
  // One undo step: the guide and, if it needs one, the ℓ that fits it.
  doc.undoStack()->beginMacro(
      QString("Import the guide “%1”").arg(QFileInfo(QString::fromStdString(source.filePath)).fileName()));
  try {
    doc.push(new SetGuideCommand(&doc, std::move(guide), source));
    const std::string fitted = fitEdgeLengthToGuide(doc);
    if (note) *note = fitted;
  } catch (...) {
    doc.undoStack()->endMacro();
    throw;
  }
  doc.undoStack()->endMacro();
}

void importGuide(Document& doc, const std::string& path, std::vector<std::string>* warnings, bool embed, std::string* note) {
  auto guide = std::make_shared<GuideSurface>(readGuideFile(path, warnings));
  GuideSource source;
  source.filePath = QFileInfo(QString::fromStdString(path)).absoluteFilePath().toStdString();
  source.embed = embed;
  setImportedGuide(doc, std::move(guide), source, note);
}

void useExampleGuide(Document& doc, const std::string& name, int resolution) {
  auto guide = std::make_shared<GuideSurface>(makeExampleGuide(name, resolution));
  GuideSource source;
  source.exampleName = name;
  source.embed = true;
  doc.push(new SetGuideCommand(&doc, std::move(guide), source));
}

void newDocumentWithExample(Document& doc, const std::string& name) {
  auto guide = std::make_shared<GuideSurface>(makeExampleGuide(name));  // may throw: doc untouched
  DocumentState state;
  state.guide = std::move(guide);
  state.guideSource.exampleName = name;
  state.guideSource.embed = true;
  // A sensible starting resolution: about 1/20 of the guide's size, rounded
  // to two significant digits so it reads well in the panels.
  state.settings.edgeLength = twoDigits(std::max(1e-3, state.guide->boundingBox().diagonal() / 20.0));
  doc.reset(std::move(state));
  doc.setFilePath({});
}

}  // namespace wm
