// wiremesh-cli: what every subcommand shares: the argument parser, number formatting, the solver registry.
#include "cli_support.h"

#include "document/document.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <climits>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "core/error.h"
#include "io/json_reader.h"
#include "operations/operation.h"
#include "solvers/backend/solver_backend.h"

#include <unistd.h>

namespace wm::cli {

void usage(const std::string& msg) { throw WireMeshError(ErrorKind::Usage, msg); }

Args parse(const std::vector<std::string>& a, const std::string& cmd, const std::vector<std::string>& valued,
           const std::vector<std::string>& boolean) {
  Args out;
  for (size_t k = 0; k < a.size(); ++k) {
    const std::string& s = a[k];
    if (s.size() > 1 && s[0] == '-') {
      if (std::find(valued.begin(), valued.end(), s) != valued.end()) {
        if (k + 1 >= a.size()) usage(cmd + ": option " + s + " needs a value");
        out.options[s] = a[++k];
      } else if (std::find(boolean.begin(), boolean.end(), s) != boolean.end()) {
        out.flags.push_back(s);
      } else {
        usage(cmd + ": unknown option '" + s + "' (see wiremesh-cli " + cmd + " --help)");
      }
    } else {
      out.positional.push_back(s);
    }
  }
  return out;
}

bool wantsHelp(const std::vector<std::string>& a) {
  return std::find(a.begin(), a.end(), "--help") != a.end() || std::find(a.begin(), a.end(), "-h") != a.end();
}

std::string fmt(double x, int prec) {
  std::ostringstream s;
  s << std::setprecision(prec) << x;
  return s.str();
}

bool isProjectFile(const std::string& path) {
  return QFileInfo(QString::fromStdString(path)).suffix().toLower() == "wmd";
}

std::vector<double> numbers(const Args& args, const std::string& opt, size_t count, const std::string& cmd) {
  std::vector<double> v;
  std::istringstream in(args.get(opt));
  std::string tok;
  while (in >> tok) {
    try {
      size_t used = 0;
      v.push_back(std::stod(tok, &used));
      if (used != tok.size()) throw std::invalid_argument(tok);
    } catch (const std::exception&) {
      usage(cmd + ": " + opt + " expects numbers, got '" + tok + "'");
    }
  }
  if (count && v.size() != count) usage(cmd + ": " + opt + " expects " + std::to_string(count) + " numbers");
  return v;
}

// Whole numbers within ±10⁹ (a cast of anything larger to int is undefined).
std::vector<int> integers(const Args& args, const std::string& opt, size_t count, const std::string& cmd) {
  std::vector<int> out;
  for (double x : numbers(args, opt, count, cmd)) {
    if (!(std::abs(x) <= 1e9) || x != std::floor(x))
      usage(cmd + ": " + opt + " expects whole numbers (at most 10^9 in size), got " + fmt(x));
    out.push_back(static_cast<int>(x));
  }
  return out;
}

// The registry with its plugins; problems with plugins are reported once.
const SolverRegistry& solverRegistry(std::ostream& err) {
  static bool reported = false;
  const SolverRegistry& r = SolverRegistry::global();
  if (!reported)
    for (const std::string& p : r.pluginProblems()) err << "wiremesh-cli: warning: " << p << "\n";
  reported = true;
  return r;
}

// "key=value,key=value" into backend options.
void parseBackendOptions(const std::string& text, const std::string& cmd, SolverOptions* o) {
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0) usage(cmd + ": --set expects KEY=VALUE[,KEY=VALUE...], got '" + item + "'");
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !std::isfinite(v)) usage(cmd + ": --set " + key + ": '" + value + "' is not a number");
    o->backendOptions[key] = v;
  }
}

QJsonValue optionValue(const std::string& option, const std::string& text, int typeCode) {
  using T = OperationParameter::Type;
  const auto type = static_cast<T>(typeCode);
  if (type == T::String) return QString::fromStdString(text);
  if (type == T::Boolean) {
    if (text == "true" || text == "1" || text == "yes") return true;
    if (text == "false" || text == "0" || text == "no") return false;
    usage(option + ": expected true or false, got '" + text + "'");
  }
  // Numbers, arrays and objects: parse as a JSON document around the value.
  QJsonParseError err;
  const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString("[" + text + "]"), &err);
  if (err.error != QJsonParseError::NoError || doc.array().size() != 1)
    usage(option + ": expected " + operationParameterTypeName(type) + ", got '" + text + "'");
  return doc.array().at(0);
}

QJsonObject operationFields(const Args& args, const Operation& operation, const std::vector<OptionField>& options,
                            QJsonObject fields) {
  for (const OptionField& o : options) {
    if (!args.has(o.option)) continue;
    const OperationParameter* q = operation.parameter(o.field);
    if (!q) throw std::logic_error(o.option + " maps to '" + o.field + "', which " + operation.name + " does not declare");
    fields[QString::fromStdString(o.field)] =
        o.flagValue.isUndefined() ? optionValue(o.option, args.get(o.option), static_cast<int>(q->type)) : o.flagValue;
  }
  return fields;
}

void withOperationFields(const std::string& cmd, const Operation& operation, const std::vector<OptionField>& options,
                         Document& doc, const QJsonObject& fields, std::ostream& log,
                         const std::function<void(const OperationContext&)>& body) {
  const JsonReader r(QString::fromStdString(cmd));  // messages read "optimize: iterations: …"
  const QString where;
  const QDir base = QDir::current();
  try {
    validateOperationFields(operation, r, fields, where);
    body(OperationContext{doc, r, fields, where, base, log, nullptr});
  } catch (const WireMeshError& e) {
    // The reader named `cmd` speaks of what the user typed: a bad value is a
    // usage error (exit 2), and a field is named as its option
    // ("optimize: --iterations: …"). Errors from files name the file instead.
    const std::string msg = e.what(), head = cmd + ": ";
    if (msg.rfind(head, 0) != 0) throw;
    const std::string rest = msg.substr(head.size());
    for (const OptionField& o : options)
      if (rest.rfind(o.field, 0) == 0 && rest.size() > o.field.size() && std::strchr(":.[", rest[o.field.size()]))
        throw WireMeshError(ErrorKind::Usage, head + o.option + rest.substr(o.field.size()));
    throw WireMeshError(e.kind() == ErrorKind::Parse ? ErrorKind::Usage : e.kind(), msg);
  }
}

int netOption(const Args& args, const DocumentState& state, const std::string& cmd) {
  const int net = args.has("--net") ? integers(args, "--net", 1, cmd)[0] : 0;
  if (net < 0 || net >= static_cast<int>(state.nets.size()))
    usage(cmd + ": there is no net " + std::to_string(net) + " (the design has " + std::to_string(state.nets.size()) + ")");
  return net;
}

}  // namespace wm::cli
