// Project files (.wmd): JSON, then every field the project reader checks
// (document/project_file.h).
#include <QByteArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstddef>
#include <cstdint>

#include "core/error.h"
#include "document/project_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const QJsonDocument json =
      QJsonDocument::fromJson(QByteArray::fromRawData(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size)));
  if (!json.isObject()) return 0;
  try {
    // A folder that does not exist: referenced guides resolve to nothing.
    (void)wm::projectFromJson(json.object(), "fuzz.wmd", "/nonexistent-wiremesh-fuzz");
  } catch (const wm::WireMeshError&) {
  }
  return 0;
}
