#pragma once
// What the wiremesh-cli subcommands share: the argument parser, number
// formatting, the solver registry, and the subcommands themselves (one file
// per group: cmd_project, cmd_phase_one, cmd_optimize, cmd_analysis,
// cmd_operations).

#include <QJsonObject>
#include <QJsonValue>

#include <algorithm>
#include <functional>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace wm {
class SolverRegistry;
struct SolverOptions;
struct Operation;
struct OperationContext;
class Document;
struct DocumentState;
}  // namespace wm

namespace wm::cli {

// Throws WireMeshError(Usage): the CLI's exit code 2.
[[noreturn]] void usage(const std::string& msg);

// A tiny argument parser: positional arguments, "--flag" and "--key value".
struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;
  std::vector<std::string> flags;

  bool has(const std::string& f) const {
    return std::find(flags.begin(), flags.end(), f) != flags.end() || options.count(f);
  }
  std::string get(const std::string& key, const std::string& dflt = {}) const {
    auto it = options.find(key);
    return it == options.end() ? dflt : it->second;
  }
};
// `valued` options take the next argument; `boolean` ones stand alone; any
// other "-…" is refused naming `cmd`.
Args parse(const std::vector<std::string>& a, const std::string& cmd, const std::vector<std::string>& valued,
           const std::vector<std::string>& boolean);
bool wantsHelp(const std::vector<std::string>& a);
std::string fmt(double x, int prec = 6);
bool isProjectFile(const std::string& path);
// `count` numbers (or integers within ±10⁹) from one option's text.
std::vector<double> numbers(const Args& args, const std::string& opt, size_t count, const std::string& cmd);
std::vector<int> integers(const Args& args, const std::string& opt, size_t count, const std::string& cmd);
// --net K (default 0), checked against the design's nets: a usage error
// "CMD: there is no net K (the design has N)" otherwise.
int netOption(const Args& args, const DocumentState& state, const std::string& cmd);
// The registry with its plugins; problems with plugins are reported once.
const SolverRegistry& solverRegistry(std::ostream& err);
// "key=value,key=value" into backend options.
void parseBackendOptions(const std::string& text, const std::string& cmd, SolverOptions* o);

// ---- subcommands that front a registry operation (operations/operation.h)
// The operation's declaration checks their options, so `curve`, `integrate`
// and `optimize` accept and refuse what a recipe and `apply` do.

// One option of a front end: `--option VALUE` sets `field` (parsed as the
// declaration's type); a flag (given `flagValue`) sets `field` to it.
struct OptionField {
  std::string option;
  std::string field;
  QJsonValue flagValue = QJsonValue::Undefined;
};
// A command-line value as the JSON value of `type`'s declaration: numbers and
// true/false as such, text as it stands, arrays and objects as JSON.
QJsonValue optionValue(const std::string& option, const std::string& text, int type);
// The fields `args` give through `options`, added to `fields`.
QJsonObject operationFields(const Args& args, const Operation& operation, const std::vector<OptionField>& options,
                            QJsonObject fields = {});
// Runs `body` with an OperationContext over `fields` (reader named `cmd`,
// paths relative to the current directory) after checking them against the
// declaration; errors that name a field name the option instead.
void withOperationFields(const std::string& cmd, const Operation& operation, const std::vector<OptionField>& options,
                         Document& doc, const QJsonObject& fields, std::ostream& log,
                         const std::function<void(const OperationContext&)>& body);

int cmdInfo(const std::vector<std::string>& a, std::ostream& out);
int cmdNew(const std::vector<std::string>& a, std::ostream& out, std::ostream& err);
int cmdConvert(const std::vector<std::string>& a, std::ostream& out, std::ostream& err);
int cmdDemo(const std::vector<std::string>& a, std::ostream& out, std::ostream& err);
int cmdCurve(const std::vector<std::string>& a, std::ostream& out);
int cmdIntegrate(const std::vector<std::string>& a, std::ostream& out);
int cmdRun(const std::vector<std::string>& a, std::ostream& out);
int cmdBackends(const std::vector<std::string>& a, std::ostream& out, std::ostream& err);
int cmdOptimize(const std::vector<std::string>& a, std::ostream& out, std::ostream& err);
int cmdCompare(const std::vector<std::string>& a, std::ostream& out, std::ostream& err);
int cmdAnalyze(const std::vector<std::string>& a, std::ostream& out);
int cmdReport(const std::vector<std::string>& a, std::ostream& out);
int cmdExport(const std::vector<std::string>& a, std::ostream& out);
int cmdSheets(const std::vector<std::string>& a, std::ostream& out);
int cmdSweep(const std::vector<std::string>& a, std::ostream& out);

}  // namespace wm::cli
