#pragma once
#include <iosfwd>
#include <string>
#include <vector>

namespace wm::cli {

// Runs one CLI invocation (arguments without the program name). Returns the
// exit code; throws WireMeshError for failures the caller reports.
int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace wm::cli
