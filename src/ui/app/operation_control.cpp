#include "ui/app/operation_control.h"

#include <QAbstractButton>
#include <QAction>
#include <QVariant>
#include <QWidget>

#include <stdexcept>
#include <string>

#include "operations/operation.h"

namespace wm::ui {

void bindOperation(QObject* control, const char* name) {
  const Operation* op = findOperation(name);
  if (!op) throw std::logic_error(std::string("a workbench control names the undeclared operation '") + name + "'");
  control->setProperty("operation", QString::fromLatin1(name));
  const QString summary = QString::fromStdString(op->summary);
  if (auto* a = qobject_cast<QAction*>(control)) {
    a->setStatusTip(summary);
    if (a->toolTip() == a->text().remove('&')) a->setToolTip(summary);  // Qt's default tip is the text
  } else if (auto* w = qobject_cast<QWidget*>(control)) {
    w->setStatusTip(summary);
    if (w->toolTip().isEmpty()) w->setToolTip(summary);
  }
}

void setActsOn(QObject* control, ActsOn what) { control->setProperty("actsOn", static_cast<int>(what)); }

ActsOn actsOn(const QObject* control) {
  const QVariant v = control->property("actsOn");
  return v.isValid() ? static_cast<ActsOn>(v.toInt()) : ActsOn::Nothing;
}

}  // namespace wm::ui
