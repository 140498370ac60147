// A solver plugin built for another interface version (test only): the
// registry must report it and never call into it.

#include <QObject>
#include <QtPlugin>

class WrongInterfacePlugin : public QObject {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID "org.wiremesh.SolverBackend/0" FILE "wrong_interface_plugin.json")
};

#include "wrong_interface_plugin.moc"
