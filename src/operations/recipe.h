#pragma once
// Design recipes: a JSON list of operations replayed through the operation
// registry (operations/operation.h), the same document operations the GUI
// uses (`wiremesh-cli run recipe.json`; `wiremesh-cli operations` prints
// every operation's fields).
//
//   { "format": "wiremesh-recipe", "version": 1, "output": "design.wmd",
//     "operations": [
//       { "op": "example", "name": "cap" }                      | { "op": "open-guide", "path": "part.stl" }
//       { "op": "open", "path": "design.wmd" }                  (go on from a saved project)
//       { "op": "settings", "edgeLength": 10, "shearLimitDeg": 45, "respectShearLimit": true }
//       { "op": "curve", "name": "u", "plane": { "origin": [x,y,z], "normal": [x,y,z], "near": [x,y,z] } }
//       { "op": "curve", "name": "g", "geodesic": { "start": [..], "direction": [..], "length": L } }
//       { "op": "curve", "name": "p", "polyline": { "points": [[..],[..]], "closed": false }, "anglesDeg": [..] }
//       { "op": "integrate", "method": "cauchy", "curves": ["u", "v"], "name": "net", "maxExtent": 200 }
//       { "op": "integrate", "method": "zigzag", "curve": "loop", "angleDeg": 70 }
//       { "op": "cut", "net": 0, "cells": [[i, j], …] | "rect": [i0, j0, i1, j1], "cellIndices": [c, …] }
//       { "op": "reflect", "net": 0, "boundary": true | "cells": [[i, j], …], "variant": "relaxed", "relax": 0.1 }
//       { "op": "translate", "net": 0, "curve": "profile", "side": "+j" | "edge": [[i, j], [i + 1, j]], "rows": 4 }
//       { "op": "subdivide", "net": 0 }
//       { "op": "paint", "points": [[x,y,z], …], "radius": r, "strength": s, "mode": "add" | "subtract" | "smooth" }
//       { "op": "optimize", "net": 0, "iterations": 2000, "acceptInfeasible": false }
//       { "op": "save", "path": "out.wmd" } ] }
//
// Paths are relative to the recipe file. Every error names the recipe, the
// operation's index and kind, and the field.

#include <QDir>
#include <QJsonObject>
#include <QString>

#include <functional>
#include <iosfwd>
#include <map>
#include <string>

#include "document/document.h"
#include "io/json_reader.h"
#include "operations/operation.h"

namespace wm {

inline constexpr const char* kRecipeFormatName = "wiremesh-recipe";

// What the user said around a recipe (`wiremesh-cli run`).
struct RecipeOptions {
  QString output;                  // -o: where the design is saved, as given (else the recipe's "output")
  bool overwriteAnything = false;  // --force: the recipe may replace files that are not WireMesh projects
};

// Runs every operation; writes one line per operation to `log`. Returns the
// path the design was last saved to (empty if no save and no output).
// A recipe writes only projects (.wmd) inside its own folder, and replaces
// only WireMesh projects there (operations/operation.h, recipeWritePath).
QString runRecipe(Document& doc, const QJsonObject& recipe, const QString& recipePath, std::ostream& log,
                  const RecipeOptions& options = {});
QString runRecipeFile(Document& doc, const QString& recipePath, std::ostream& log, const RecipeOptions& options = {});

}  // namespace wm
