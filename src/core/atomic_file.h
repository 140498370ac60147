#pragma once
// Writing a file so that it is either the old file or the whole new one,
// whatever happens: the disk fills, the write fails, the process is killed.
// Every file the workbench writes goes through here (projects, meshes,
// exports, reports, logs).
//
// The bytes go to an unnamed file in the target's directory (Linux
// O_TMPFILE: a kill leaves nothing behind), are flushed to disk, and only then
// get the target's name, by a rename that replaces the old file in one step.
// Where O_TMPFILE is not supported, a hidden temporary name is used instead
// and removed on every failure. Errors say what the system said ("No space
// left on device"), not "unknown error".

#include <string>
#include <string_view>

namespace wm {

// Throws WireMeshError(Io): "<path>: cannot be written (<reason>); the
// previous file is unchanged" (or "…; nothing was written" when there was none).
void writeFileAtomically(const std::string& path, std::string_view bytes);

}  // namespace wm
