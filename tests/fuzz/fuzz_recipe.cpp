// Recipes: JSON, every operation's fields checked against its declaration
// (operations/operation.h), and the cheap operations that touch no file run
// on a small design, so fuzzed values reach the tools' own checks too.
#include <QByteArray>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstddef>
#include <cstdint>
#include <set>
#include <sstream>

#include "core/error.h"
#include "document/document.h"
#include "io/json_reader.h"
#include "operations/operation.h"
#include "operations/recipe.h"

namespace {
// A small design to run the operations on: the saddle with a 4-ring Cauchy net.
const wm::DocumentState& smallDesign() {
  static const wm::DocumentState state = [] {
    wm::Document doc;
    std::ostringstream log;
    wm::runRecipe(doc, QJsonDocument::fromJson(R"({"format": "wiremesh-recipe", "version": 1, "operations": [
        {"op": "example", "name": "saddle"},
        {"op": "curve", "name": "a", "plane": {"origin": [0, 0, 0], "normal": [1, -1, 0]}},
        {"op": "curve", "name": "b", "plane": {"origin": [0, 0, 0], "normal": [1, 1, 0]}},
        {"op": "integrate", "curves": ["a", "b"], "maxExtent": 4}]})").object(),
                  "seed.json", log);
    return doc.state();
  }();
  return state;
}
}  // namespace

// The small design is made once, before fuzzing: not against the first input's time limit.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)smallDesign();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const QJsonDocument json =
      QJsonDocument::fromJson(QByteArray::fromRawData(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size)));
  if (!json.isObject()) return 0;
  static const std::set<std::string> runnable = {"settings", "cut", "reflect", "paint"};
  const QJsonArray ops = json.object().value("operations").toArray();
  wm::Document doc;
  doc.reset(smallDesign());
  const wm::JsonReader r(QStringLiteral("fuzz.json"));
  const QDir base("/nonexistent-wiremesh-fuzz");
  std::ostringstream log;
  int ran = 0;
  for (qsizetype k = 0; k < ops.size() && k < 16; ++k) {
    const QJsonObject o = ops[k].toObject();
    const wm::Operation* op = wm::findOperation(o.value("op").toString().toStdString());
    if (!op) continue;
    try {
      wm::validateOperationFields(*op, r, o, QStringLiteral("operations[%1]").arg(k));
      if (runnable.count(op->name) && ran++ < 4) op->run(wm::OperationContext{doc, r, o, "op", base, log, nullptr});
    } catch (const wm::WireMeshError&) {
    }
  }
  return 0;
}
