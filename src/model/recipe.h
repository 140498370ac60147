#pragma once
// Design recipes: a JSON list of operations replayed through the same
// document operations the GUI uses (`wiremesh-cli run recipe.json`).
//
//   { "format": "wiremesh-recipe", "version": 1, "output": "design.wmd",
//     "operations": [
//       { "op": "example", "name": "cap" }                      | { "op": "open-guide", "path": "part.stl" }
//       { "op": "settings", "edgeLength": 10, "shearLimitDeg": 45, "respectShearLimit": true }
//       { "op": "curve", "name": "u", "plane": { "origin": [x,y,z], "normal": [x,y,z], "near": [x,y,z] } }
//       { "op": "curve", "name": "g", "geodesic": { "start": [..], "direction": [..], "length": L } }
//       { "op": "curve", "name": "p", "polyline": { "points": [[..],[..]], "closed": false }, "anglesDeg": [..] }
//       { "op": "integrate", "method": "cauchy", "curves": ["u", "v"], "name": "net", "maxExtent": 200 }
//       { "op": "integrate", "method": "zigzag", "curve": "loop", "angleDeg": 70 }
//       { "op": "save", "path": "out.wmd" } ] }
//
// Paths are relative to the recipe file. Every error names the recipe, the
// operation's index and kind, and the field.

#include <QJsonObject>
#include <QString>

#include <iosfwd>

#include "model/document.h"

namespace wm {

inline constexpr const char* kRecipeFormatName = "wiremesh-recipe";

// Runs every operation; writes one line per operation to `log`. Returns the
// path the design was last saved to (empty if no save and no "output").
QString runRecipe(Document& doc, const QJsonObject& recipe, const QString& recipePath, std::ostream& log);
QString runRecipeFile(Document& doc, const QString& recipePath, std::ostream& log,
                      const QString& outputOverride = {});

}  // namespace wm
