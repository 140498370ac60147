#pragma once
// JsonReader: typed access to JSON with messages that name the file and the
// path of the offending field ("project.wmd: nets[0].cells[12]: expected an
// integer"). Shared by project files and recipes.

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>

#include <cmath>
#include <vector>

#include "core/error.h"

namespace wm {

// A cursor into the JSON that knows its path ("nets[2].cells") for messages.
class JsonReader {
 public:
  explicit JsonReader(QString file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const QString& where, const QString& problem) const {
    throw WireMeshError(ErrorKind::Parse, (file_ + ": " + (where.isEmpty() ? QString() : where + ": ") + problem).toStdString());
  }

  QJsonValue require(const QJsonObject& o, const QString& where, const char* key) const {
    if (!o.contains(key)) fail(where, QStringLiteral("missing field '%1'").arg(key));
    return o.value(key);
  }
  QJsonObject object(const QJsonObject& o, const QString& where, const char* key) const {
    QJsonValue v = require(o, where, key);
    if (!v.isObject()) fail(join(where, key), "expected an object");
    return v.toObject();
  }
  QJsonArray array(const QJsonObject& o, const QString& where, const char* key, bool optional = false) const {
    if (optional && !o.contains(key)) return {};
    QJsonValue v = require(o, where, key);
    if (!v.isArray()) fail(join(where, key), "expected an array");
    return v.toArray();
  }
  double number(const QJsonObject& o, const QString& where, const char* key) const {
    QJsonValue v = require(o, where, key);
    if (!v.isDouble()) fail(join(where, key), "expected a number");
    return v.toDouble();
  }
  double numberOr(const QJsonObject& o, const QString& where, const char* key, double dflt) const {
    return o.contains(key) ? number(o, where, key) : dflt;
  }
  int integer(const QJsonObject& o, const QString& where, const char* key) const {
    const double d = number(o, where, key);
    if (d != std::floor(d) || std::abs(d) > 2e9) fail(join(where, key), "expected an integer");
    return static_cast<int>(d);
  }
  bool boolean(const QJsonObject& o, const QString& where, const char* key, bool dflt) const {
    if (!o.contains(key)) return dflt;
    QJsonValue v = o.value(key);
    if (!v.isBool()) fail(join(where, key), "expected true or false");
    return v.toBool();
  }
  QString string(const QJsonObject& o, const QString& where, const char* key, const QString& dflt = {}) const {
    if (!o.contains(key)) return dflt;
    QJsonValue v = o.value(key);
    if (!v.isString()) fail(join(where, key), "expected a string");
    return v.toString();
  }
  std::vector<double> doubles(const QJsonArray& a, const QString& where, size_t multipleOf = 1) const {
    if (a.size() % multipleOf != 0)
      fail(where, QStringLiteral("expected a multiple of %1 numbers, got %2").arg(multipleOf).arg(a.size()));
    std::vector<double> out;
    out.reserve(a.size());
    for (qsizetype k = 0; k < a.size(); ++k) {
      if (!a[k].isDouble()) fail(QStringLiteral("%1[%2]").arg(where).arg(k), "expected a number");
      const double d = a[k].toDouble();
      if (!std::isfinite(d)) fail(QStringLiteral("%1[%2]").arg(where).arg(k), "not a finite number");
      out.push_back(d);
    }
    return out;
  }
  std::vector<int> ints(const QJsonArray& a, const QString& where, size_t multipleOf = 1) const {
    std::vector<double> d = doubles(a, where, multipleOf);
    std::vector<int> out;
    out.reserve(d.size());
    for (size_t k = 0; k < d.size(); ++k) {
      if (d[k] != std::floor(d[k]) || std::abs(d[k]) > 2e9)
        fail(QStringLiteral("%1[%2]").arg(where).arg(k), "expected an integer");
      out.push_back(static_cast<int>(d[k]));
    }
    return out;
  }
  static QString join(const QString& where, const char* key) {
    return where.isEmpty() ? QString(key) : where + "." + key;
  }
  const QString& file() const { return file_; }

 private:
  QString file_;
};

}  // namespace wm
