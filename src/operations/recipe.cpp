#include "operations/recipe.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include <ostream>

#include "core/error.h"
#include "document/project_file.h"
#include "io/json_reader.h"

namespace wm {

QString runRecipe(Document& doc, const QJsonObject& root, const QString& recipePath, std::ostream& log,
                  const RecipeOptions& options) {
  const JsonReader r(recipePath);
  if (root.value("format").toString() != kRecipeFormatName)
    r.fail({}, QStringLiteral("not a recipe (the 'format' field is not \"%1\")").arg(kRecipeFormatName));
  if (r.integer(root, {}, "version") > 1) throw WireMeshError(ErrorKind::Version, (recipePath + ": written for a newer WireMesh Workbench").toStdString());
  const QDir base = QFileInfo(recipePath).absoluteDir();
  const QJsonArray ops = r.array(root, {}, "operations");
  QString saved;
  for (qsizetype k = 0; k < ops.size(); ++k) {
    if (!ops[k].isObject()) r.fail(QStringLiteral("operations[%1]").arg(k), "expected an object");
    const QJsonObject o = ops[k].toObject();
    const QString op = r.string(o, QStringLiteral("operations[%1]").arg(k), "op");
    const QString where = QStringLiteral("operations[%1] (%2)").arg(k).arg(op);
    try {
      if (const Operation* declared = findOperation(op.toStdString())) {
        OperationContext call{doc, r, o, where, base, log, &saved};
        call.pathsFromRecipe = true;
        call.overwriteAnything = options.overwriteAnything;
        runOperation(*declared, call);
      } else {
        r.fail(where, "unknown operation '" + op + "' (known: " + QString::fromStdString(operationNames()) + ")");
      }
    } catch (const WireMeshError& e) {
      const std::string msg = e.what();
      // Errors from the JSON reader already carry the recipe and field; others get the operation.
      if (msg.rfind(recipePath.toStdString(), 0) == 0) throw;
      throw WireMeshError(e.kind(), (recipePath + ": " + where + ": ").toStdString() + msg);
    }
  }
  if (!options.output.isEmpty() || root.contains("output")) {
    // The user's -o is written as given; the recipe's own "output" by the recipe rules.
    saved = !options.output.isEmpty() ? QFileInfo(options.output).absoluteFilePath()
                                      : recipeWritePath(base, r.string(root, {}, "output"), options.overwriteAnything);
    saveDocument(doc, saved);
    log << "saved " << saved.toStdString() << "\n";
  }
  return saved;
}

QString runRecipeFile(Document& doc, const QString& path, std::ostream& log, const RecipeOptions& options) {
  QFile f(path);
  if (!f.exists()) throw WireMeshError(ErrorKind::Io, (path + ": no such file").toStdString());
  if (!f.open(QIODevice::ReadOnly)) throw WireMeshError(ErrorKind::Io, (path + ": cannot be read").toStdString());
  QJsonParseError err;
  const QJsonDocument json = QJsonDocument::fromJson(f.readAll(), &err);
  if (err.error != QJsonParseError::NoError || !json.isObject())
    throw WireMeshError(ErrorKind::Parse, (path + QStringLiteral(": not a valid JSON recipe (%1 at byte %2)")
                                                      .arg(err.error != QJsonParseError::NoError ? err.errorString() : "top level is not an object")
                                                      .arg(err.offset))
                                              .toStdString());
  return runRecipe(doc, json.object(), path, log, options);
}

}  // namespace wm
