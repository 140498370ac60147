#include "model/document_actions.h"

#include <QFileInfo>

#include "model/commands.h"
#include "model/example_guides.h"

namespace wm {

void importGuide(Document& doc, const std::string& path, std::vector<std::string>* warnings, bool embed) {
  auto guide = std::make_shared<GuideSurface>(GuideSurface::fromFile(path, warnings));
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
  // A sensible starting resolution: about 1/20 of the guide's size.
  state.settings.edgeLength = std::max(1e-3, state.guide->boundingBox().diagonal() / 20.0);
  doc.reset(std::move(state));
  doc.setFilePath({});
}

}  // namespace wm
