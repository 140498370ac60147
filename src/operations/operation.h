#pragma once
// The operation registry: every design operation a user can perform, declared
// once — its name, what it does, its parameters with their types, ranges and
// defaults — with the function that runs it on a document (one undo step, or
// one per stroke). Recipes are a loop over it, `wiremesh-cli apply` runs any
// of them on a project, `wiremesh-cli operations` prints the declarations as
// help, and the workbench marks the control that runs each (a QAction or
// button whose "operation" property is the name), so a test can find every
// operation in all three. MeshLab's filters declare their parameters the
// same way.
//
// A new tool is one pure algorithm in design/ and one declaration here.

#include <QDir>
#include <QJsonObject>
#include <QString>
#include <functional>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

#include "document/document.h"
#include "io/json_reader.h"
#include "solvers/backend/optimize_net.h"

namespace wm {

struct OperationParameter {
  enum class Type {
    Integer,   // a whole number
    Number,    // a finite number
    Boolean,   // true or false
    String,    // text; `choices` lists the allowed values when it is a keyword
    Point,     // [x, y, z]
    Points,    // [[x, y, z], …]
    Cells,     // [[i, j], …]
    Integers,  // [n, …]
    Numbers,   // [x, …]
    Strings,   // ["a", …]
    Object,    // a nested object the operation reads itself (its fields in `help`)
  };
  std::string name;
  Type type = Type::Number;
  std::string help;  // one line: what it is, with its unit
  bool isRequired = false;
  std::string defaultText;  // how the default reads in help ("0", "the design's ℓ"); empty: none
  double minimum = -std::numeric_limits<double>::infinity();  // Integer and Number
  double maximum = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;  // String keywords

  // Declaration helpers: p("net", Type::Integer, "the net").byDefault("0").within(0, kNoBound).
  OperationParameter required() const {
    auto q = *this;
    q.isRequired = true;
    return q;
  }
  OperationParameter byDefault(std::string text) const {
    auto q = *this;
    q.defaultText = std::move(text);
    return q;
  }
  OperationParameter within(double lo, double hi) const {
    auto q = *this;
    q.minimum = lo;
    q.maximum = hi;
    return q;
  }
  OperationParameter oneOf(std::vector<std::string> keywords) const {
    auto q = *this;
    q.choices = std::move(keywords);
    return q;
  }
};
const char* operationParameterTypeName(OperationParameter::Type t);  // "integer", "[[i, j], …]", …

// What an operation runs with. `r` reads `op`'s fields with messages that name
// the file and `where`; `base` resolves relative paths; `saved` is set by an
// operation that saves the design.
struct OperationContext {
  Document& doc;
  const JsonReader& r;
  const QJsonObject& op;
  const QString& where;
  const QDir& base;
  std::ostream& log;
  QString* saved = nullptr;
  // Whose paths these are. A recipe may come from someone else: the paths it
  // writes must stay in its own folder, name a .wmd, and replace only
  // WireMesh projects unless the user allowed more (`run --force`). Paths a
  // user typed (`apply save --path`) are written as given.
  bool pathsFromRecipe = false;
  bool overwriteAnything = false;
};

// Where a recipe may write `relative` (its "save" path or "output"): inside
// `base`, the recipe's folder, a .wmd, and over an existing file only when
// that is a WireMesh project or `overwriteAnything`. Returns the absolute
// path; throws WireMeshError(Usage) naming the rule it breaks.
QString recipeWritePath(const QDir& base, const QString& relative, bool overwriteAnything);

struct Operation {
  std::string name;     // the recipe's "op", the CLI's `apply NAME`
  std::string summary;  // one line, with the paper's section
  std::vector<OperationParameter> parameters;
  std::function<void(const OperationContext&)> run;

  const OperationParameter* parameter(const std::string& name) const;
};

// Every operation, in the order of the design loop (§4): the guide, Phase I,
// Phase II, the optimizer, saving.
const std::vector<Operation>& operationRegistry();
// nullptr when there is none of that name.
const Operation* findOperation(const std::string& name);
// The registry's names joined by ", " (for "unknown operation" messages).
std::string operationNames();

// Checks `op` against the declaration before it runs: every field declared
// (a misspelt one is refused, naming the close match), required ones present,
// each of its type, numbers within range, keywords among the choices. Throws
// WireMeshError(Parse) through `r` naming the field.
void validateOperationFields(const Operation& operation, const JsonReader& r, const QJsonObject& op, const QString& where);

// Checks `call.op` against the declaration, then runs it: the one way in
// for recipes, `wiremesh-cli apply` and the CLI's own subcommands (curve,
// integrate, optimize), so all of them accept and refuse the same fields.
void runOperation(const Operation& operation, const OperationContext& call);

// The optimize operation's request from its (validated) fields over the
// design's settings. The `optimize` subcommand runs the request itself, to
// print progress and write its convergence log.
OptimizeRequest optimizeRequestOf(const OperationContext& call);

// The declarations as help text: one block per operation, its parameters
// with type, range, default and meaning.
std::string operationHelp(const Operation& operation);

}  // namespace wm
