#pragma once
// A workbench control (a QAction or a button) that runs an operation of the
// registry (operations/operation.h) says so where it is made: its
// "operation" property names the declaration, and its status tip is the
// declaration's summary, so menus, docks, recipes and the CLI describe a tool
// in the same words. A test finds every declared operation among the
// controls; a control naming an operation that is not declared throws.

#include <QObject>

namespace wm::ui {

void bindOperation(QObject* control, const char* operation);

// What a control acts on: it is enabled only while the document has it
// (MainWindow::updateActionStates reads the property).
enum class ActsOn { Nothing, Net, Guide };
void setActsOn(QObject* control, ActsOn what);
ActsOn actsOn(const QObject* control);

}  // namespace wm::ui
