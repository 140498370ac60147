#include "cmd_operations.h"

#include "cli_support.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cmath>
#include <ostream>

#include "core/error.h"
#include "document/document.h"
#include "document/project_file.h"
#include "io/json_reader.h"
#include "operations/operation.h"

namespace wm::cli {

int cmdOperations(const std::vector<std::string>& a, std::ostream& out) {
  if (a.size() > 1 || (a.size() == 1 && (a[0] == "--help" || a[0] == "-h"))) {
    out << "usage: wiremesh-cli operations [NAME]\n"
           "Prints every design operation with its fields (the recipe's \"op\" objects and\n"
           "`wiremesh-cli apply`'s options), or the one named.\n";
    return a.size() > 1 ? static_cast<int>(ErrorKind::Usage) : 0;
  }
  if (a.size() == 1) {
    const Operation* o = findOperation(a[0]);
    if (!o) usage("operations: there is no operation '" + a[0] + "' (known: " + operationNames() + ")");
    out << operationHelp(*o);
    return 0;
  }
  out << "Design operations (recipes: {\"op\": NAME, FIELD: VALUE, …}; the CLI: wiremesh-cli apply NAME --FIELD VALUE …)\n\n";
  for (const Operation& o : operationRegistry()) out << operationHelp(o) << "\n";
  return 0;
}

int cmdApply(const std::vector<std::string>& a, std::ostream& out) {
  const bool help = std::find(a.begin(), a.end(), "--help") != a.end() || std::find(a.begin(), a.end(), "-h") != a.end();
  // `apply NAME --help`: that operation's fields, from its declaration.
  if (help && !a.empty() && a[0] != "--help" && a[0] != "-h") {
    const Operation* o = findOperation(a[0]);
    if (!o) usage("apply: there is no operation '" + a[0] + "' (known: " + operationNames() + ")");
    out << "usage: wiremesh-cli apply " << o->name << " [--on PROJECT.wmd] [--FIELD VALUE]... -o OUT.wmd\n\n"
        << operationHelp(*o);
    return 0;
  }
  if (a.empty() || help) {
    out << "usage: wiremesh-cli apply OPERATION [--on PROJECT.wmd] [--FIELD VALUE]... -o OUT.wmd\n"
           "Runs one design operation — the same one a recipe's {\"op\": OPERATION, …} runs, through the same\n"
           "document commands as the workbench — on PROJECT (or a new design), and saves the result to OUT.\n"
           "Fields are the operation's (wiremesh-cli apply OPERATION --help lists them): numbers as numbers,\n"
           "true/false, text as it stands, arrays and objects as JSON, e.g.\n"
           "  wiremesh-cli apply cut --on design.wmd --net 0 --rect \"[0, 0, 4, 4]\" -o cut.wmd\n"
           "  wiremesh-cli apply curve --on design.wmd --name u --plane '{\"origin\": [0, 0, 0], \"normal\": [0, 1, 0]}' -o "
           "u.wmd\n"
           "Relative paths in fields are relative to the current directory.\n";
    return a.empty() ? static_cast<int>(ErrorKind::Usage) : 0;
  }
  const Operation* operation = findOperation(a[0]);
  if (!operation) usage("apply: there is no operation '" + a[0] + "' (known: " + operationNames() + ")");
  QJsonObject fields{{"op", QString::fromStdString(operation->name)}};
  std::string project, output;
  for (size_t k = 1; k < a.size(); ++k) {
    const std::string& s = a[k];
    if (s.rfind("--", 0) != 0 && s != "-o") usage("apply: unexpected argument '" + s + "' (fields are --FIELD VALUE)");
    if (k + 1 >= a.size()) usage("apply: option " + s + " needs a value");
    const std::string value = a[++k];
    if (s == "-o" || s == "--output") {
      output = value;
    } else if (s == "--on") {
      project = value;
    } else {
      const std::string name = s.substr(2);
      const OperationParameter* q = operation->parameter(name);
      if (!q) {
        std::string known;
        for (const OperationParameter& d : operation->parameters) known += (known.empty() ? "--" : ", --") + d.name;
        usage("apply " + operation->name + ": no field " + s + " (its fields: " + (known.empty() ? "none" : known) + ")");
      }
      fields[QString::fromStdString(name)] = optionValue(s, value, static_cast<int>(q->type));
    }
  }
  if (output.empty()) usage("apply: needs -o OUT.wmd (where the design is saved)");
  Document doc;
  if (!project.empty()) openProject(doc, QString::fromStdString(project));
  const JsonReader r(QStringLiteral("apply"));  // messages read "apply: cut.net: …"
  const QString where = QString::fromStdString(operation->name);
  const QDir base = QDir::current();
  QString saved;
  runOperation(*operation, OperationContext{doc, r, fields, where, base, out, &saved});
  saveDocument(doc, QString::fromStdString(output));
  out << "wrote " << output << "\n";
  return 0;
}

}  // namespace wm::cli
