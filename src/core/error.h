#pragma once
// Errors raised by the model, solvers and analysis layers.
//
// Every error carries a kind (so the CLI can map it to a distinct exit code)
// and a message that names the file or parameter and the problem, ready to be
// shown to the user as is.

#include <stdexcept>
#include <string>

namespace wm {

enum class ErrorKind {
  Usage = 2,       // impossible parameter, unknown option or operation
  Io = 3,          // file missing, unreadable or unwritable
  Parse = 4,       // file readable but not a valid mesh/project/recipe
  Validation = 5,  // parsed, but the content is unusable (NaN, no faces, ...)
  Version = 6,     // written by a newer version of the format
  Mismatch = 7,    // referenced guide changed (hash mismatch)
  Numerical = 8,   // a computation diverged or produced NaN/Inf
  Cancelled = 9,   // the user cancelled a long-running operation
  Infeasible = 10, // the optimizer ended outside its constraint tolerances
};

class WireMeshError : public std::runtime_error {
 public:
  WireMeshError(ErrorKind kind, const std::string& message)
      : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const { return kind_; }

 private:
  ErrorKind kind_;
};

// Shorthand for the common "<file>: <problem>" message form.
[[noreturn]] inline void throwFileError(ErrorKind kind, const std::string& file,
                                        const std::string& problem) {
  throw WireMeshError(kind, file + ": " + problem);
}

}  // namespace wm
