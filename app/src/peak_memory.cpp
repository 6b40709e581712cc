#include "mrta/app/peak_memory.hpp"

#include <sys/resource.h>

#include <fstream>
#include <sstream>
#include <string>

namespace mrta::app {

std::optional<std::uint64_t> peak_rss_bytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmHWM:", 0) != 0) continue;
    std::istringstream in(line.substr(6));
    std::uint64_t kib = 0;
    std::string unit;
    if (in >> kib >> unit && unit == "kB") return kib * 1024;
  }
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return std::nullopt;
  // glibc declares ru_maxrss inside an anonymous union (with a kernel-ABI twin); the field is
  // the documented way to read it.
  const long max_rss = usage.ru_maxrss;  // NOLINT(cppcoreguidelines-pro-type-union-access)
  if (max_rss > 0) return static_cast<std::uint64_t>(max_rss) * 1024;  // KiB on Linux
  return std::nullopt;
}

}  // namespace mrta::app
