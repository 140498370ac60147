#include "operations/document_actions.h"

#include <QFileInfo>

#include <cmath>

#include "design/example_guides.h"
#include "document/commands.h"
#include "io/mesh_io.h"

namespace wm {

void importGuide(Document& doc, const std::string& path, std::vector<std::string>* warnings, bool embed) {
  auto guide = std::make_shared<GuideSurface>(readGuideFile(path, warnings));
  GuideSource source;
  source.filePath = QFileInfo(QString::fromStdString(path)).absoluteFilePath().toStdString();
  source.embed = embed;
  doc.push(new SetGuideCommand(&doc, std::move(guide), source));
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
  const double raw = std::max(1e-3, state.guide->boundingBox().diagonal() / 20.0);
  const double scale = std::pow(10.0, std::floor(std::log10(raw)) - 1);
  state.settings.edgeLength = std::round(raw / scale) * scale;
  doc.reset(std::move(state));
  doc.setFilePath({});
}

}  // namespace wm
