#pragma once
// Resident memory of this process (Linux /proc/self/status), for measuring
// one solver run's own share: reset the kernel's high-water mark, note VmRSS,
// run, read VmHWM. Elsewhere both read 0 and callers fall back to sampling.

#include <fstream>
#include <string>

namespace wm {

// A /proc/self/status field in MiB ("VmRSS", "VmHWM"); 0 when unavailable.
inline double residentMiB(const char* field) {
  std::ifstream f("/proc/self/status");
  std::string line;
  const std::string key = std::string(field) + ":";
  while (std::getline(f, line))
    if (line.rfind(key, 0) == 0) return std::stod(line.substr(key.size())) / 1024.0;  // kB
  return 0;
}

// Resets VmHWM to the current RSS; false where the kernel does not allow it.
inline bool resetPeakResident() {
  std::ofstream f("/proc/self/clear_refs");
  f << "5";
  return static_cast<bool>(f);
}

}  // namespace wm
