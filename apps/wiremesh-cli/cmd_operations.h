#pragma once
// The operation registry from the command line: `operations` prints every
// declaration, `apply` runs any operation on a project (operations/operation.h).
#include <iosfwd>
#include <string>
#include <vector>

namespace wm::cli {

int cmdOperations(const std::vector<std::string>& args, std::ostream& out);
int cmdApply(const std::vector<std::string>& args, std::ostream& out);

}  // namespace wm::cli
