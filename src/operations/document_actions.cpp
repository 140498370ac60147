#include "operations/document_actions.h"

#include <QFileInfo>

#include <cmath>

#include "design/example_guides.h"
#include "document/commands.h"
#include "core/error.h"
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

std::shared_ptr<GuideSurface> applyImportOptions(std::shared_ptr<GuideSurface> read, const GuideImportOptions& options,
                                                 GuideSource* source, std::vector<std::string>* notes) {
  const std::string name = read->sourceName();
  if (!(options.scale > 0) || !std::isfinite(options.scale))
    throw WireMeshError(ErrorKind::Usage, name + ": the scale must be a positive number, not " + numberText(options.scale));
  auto note = [&](const std::string& n) {
    if (notes) notes->push_back(name + ": " + n);
  };
  if (options.unit) {
    if (read->unitDeclared() && read->lengthUnit() != *options.unit)
      note(std::string("the file says its unit is ") + unitSymbol(read->lengthUnit()) + "; taken as " +
           unitSymbol(*options.unit) + " as asked");
    read->setUnit(*options.unit);
  } else if (!read->unitDeclared()) {
    note(std::string("the file does not declare its unit; its numbers are taken as ") + unitSymbol(read->lengthUnit()) +
         " (say which with --unit, or Guide unit in the workbench)");
  }
  double factor = options.scale;
  LengthUnit unit = read->lengthUnit();
  if (options.convertTo) {
    factor *= unitConversion(unit, *options.convertTo);
    unit = *options.convertTo;
  }
  if (factor != 1.0) {
    read = std::make_shared<GuideSurface>(scaledGuide(*read, factor));
    note("scaled by " + numberText(factor) + " (unit " + unitSymbol(unit) + ")");
  }
  read->setUnit(unit);
  if (source) source->scale *= factor;
  return read;
}

void importGuide(Document& doc, const std::string& path, std::vector<std::string>* warnings, bool embed, std::string* note,
                 const GuideImportOptions& options) {
  GuideSource source;
  source.filePath = QFileInfo(QString::fromStdString(path)).absoluteFilePath().toStdString();
  source.embed = embed;
  auto guide = applyImportOptions(std::make_shared<GuideSurface>(readGuideFile(path, warnings)), options, &source, warnings);
  setImportedGuide(doc, std::move(guide), source, note);
}

double conversionFactorTo(const Document& doc, LengthUnit unit) {
  if (!doc.guide()) throw WireMeshError(ErrorKind::Usage, "the design has no guide, so it has no unit to convert");
  return unitConversion(doc.guide()->lengthUnit(), unit);
}

ScaledDesign scaledDesign(const DocumentState& state, double factor, std::optional<LengthUnit> unit) {
  if (!state.guide) throw WireMeshError(ErrorKind::Usage, "scale: the design has no guide");
  if (!(factor > 0) || !std::isfinite(factor))
    throw WireMeshError(ErrorKind::Usage, "scale: the factor must be a positive number, not " + numberText(factor));
  DocumentState s = state;
  const std::string from = s.guide->unit();
  auto guide = std::make_shared<GuideSurface>(factor == 1.0 ? *s.guide : scaledGuide(*s.guide, factor));
  if (unit) guide->setUnit(*unit);
  s.guide = std::move(guide);
  s.guideSource.scale *= factor;
  for (CurveLayer& c : s.curves)
    for (Vec3& p : c.curve.points) p *= factor;
  for (NetLayer& n : s.nets) {
    n.net.setEdgeLength(n.net.edgeLength() * factor);
    for (int v = 0; v < n.net.vertexCount(); ++v) n.net.setPosition(v, n.net.position(v) * factor);
  }
  s.settings.edgeLength *= factor;
  const std::string to = s.guide->unit();
  QString text = unit && from != to ? QString("Convert the design from %1 to %2").arg(QString::fromStdString(from), QString::fromStdString(to))
                                    : QString("Scale the design by %1").arg(QString::fromStdString(numberText(factor)));
  return {std::move(s), std::move(text)};
}

void scaleDesign(Document& doc, double factor, std::optional<LengthUnit> unit) {
  ScaledDesign scaled = scaledDesign(doc.state(), factor, unit);
  doc.push(new ReplaceStateCommand(&doc, std::move(scaled.state), scaled.text));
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
