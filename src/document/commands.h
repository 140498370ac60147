#pragma once
// The document commands: the only way a design changes (Qt's undo framework).
//
// Each command swaps or moves state between itself and the Document, so undo
// and redo are exact and cheap. Tools of later phases (integration, reflection,
// cutting, optimization) express their result as a ReplaceNetCommand or an
// AddNetCommand, usually inside a macro (QUndoStack::beginMacro).

#include <QUndoCommand>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "document/document.h"

namespace wm {

// Command ids for QUndoCommand::mergeWith.
enum CommandId { kPaintWeightsCommandId = 1001 };

class SetGuideCommand : public QUndoCommand {
 public:
  SetGuideCommand(Document* doc, std::shared_ptr<GuideSurface> guide, GuideSource source);
  // A new guide starts unpainted; undo brings back the old one's weights.
  void redo() override { doc_->swapGuide(guide_, source_, weights_); }
  void undo() override { doc_->swapGuide(guide_, source_, weights_); }

 private:
  Document* doc_;
  std::shared_ptr<GuideSurface> guide_;
  GuideSource source_;
  GuideWeights weights_;
};

class AddNetCommand : public QUndoCommand {
 public:
  // index < 0 appends.
  AddNetCommand(Document* doc, NetLayer layer, int index = -1);
  void redo() override;
  void undo() override;
  int index() const { return index_; }

 private:
  Document* doc_;
  NetLayer layer_;
  int index_;
};

class RemoveNetCommand : public QUndoCommand {
 public:
  RemoveNetCommand(Document* doc, int index);
  void redo() override { layer_ = doc_->takeNet(index_); }
  void undo() override { doc_->insertNet(index_, std::move(layer_)); }

 private:
  Document* doc_;
  int index_;
  NetLayer layer_;
};

// Replaces the geometry/topology of one net (the result of any net tool),
// and its optimizer record: an optimization's result brings the vertices its
// crossing guard held (NetLayer::guardHeld), any other tool none.
class ReplaceNetCommand : public QUndoCommand {
 public:
  ReplaceNetCommand(Document* doc, int index, ChebyshevNet net, const QString& text, std::vector<int> guardHeld = {});
  void redo() override { doc_->swapNet(index_, net_, guardHeld_); }
  void undo() override { doc_->swapNet(index_, net_, guardHeld_); }

 private:
  Document* doc_;
  int index_;
  ChebyshevNet net_;
  std::vector<int> guardHeld_;
};

// Replaces the whole design by another (a recipe run in the workbench, §4's
// loop replayed as one undo step).
class ReplaceStateCommand : public QUndoCommand {
 public:
  ReplaceStateCommand(Document* doc, DocumentState state, const QString& text);
  void redo() override { doc_->swapState(state_); }
  void undo() override { doc_->swapState(state_); }

 private:
  Document* doc_;
  DocumentState state_;
};

class AddCurveCommand : public QUndoCommand {
 public:
  AddCurveCommand(Document* doc, CurveLayer layer, int index = -1);
  void redo() override;
  void undo() override;

 private:
  Document* doc_;
  CurveLayer layer_;
  int index_;
};

class RemoveCurveCommand : public QUndoCommand {
 public:
  RemoveCurveCommand(Document* doc, int index);
  void redo() override { layer_ = doc_->takeCurve(index_); }
  void undo() override { doc_->insertCurve(index_, std::move(layer_)); }

 private:
  Document* doc_;
  int index_;
  CurveLayer layer_;
};

// §4.2.4 weight painting. All dabs of one brush stroke (same strokeId) merge
// into one undo step; undo restores every touched vertex's weight before the
// stroke began.
class PaintWeightsCommand : public QUndoCommand {
 public:
  PaintWeightsCommand(Document* doc, int strokeId, const std::map<int, double>& newWeights);
  void redo() override;
  void undo() override;
  int id() const override { return kPaintWeightsCommandId; }
  bool mergeWith(const QUndoCommand* other) override;
  int strokeId() const { return strokeId_; }

 private:
  Document* doc_;
  int strokeId_;
  std::map<int, std::pair<double, double>> change_;  // vertex → (old, new)
};

class SetSettingsCommand : public QUndoCommand {
 public:
  SetSettingsCommand(Document* doc, DesignSettings settings);  // validates
  void redo() override { doc_->swapSettings(settings_); }
  void undo() override { doc_->swapSettings(settings_); }

 private:
  Document* doc_;
  DesignSettings settings_;
};

class RenameLayerCommand : public QUndoCommand {
 public:
  RenameLayerCommand(Document* doc, LayerKind kind, int index, std::string name);
  void redo() override { doc_->renameLayer(kind_, index_, name_); }
  void undo() override { doc_->renameLayer(kind_, index_, name_); }

 private:
  Document* doc_;
  LayerKind kind_;
  int index_;
  std::string name_;
};

}  // namespace wm
