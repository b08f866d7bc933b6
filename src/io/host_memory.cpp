// Linux's figures: /proc/meminfo and getrusage (ru_maxrss in KiB).
#include "io/host_memory.h"

#include <sys/resource.h>

#include <fstream>
#include <string>

namespace ryan {

std::size_t availableMemoryBytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::size_t kib = 0;
  std::string unit;
  while (in >> key >> kib >> unit) {
    if (key == "MemAvailable:") return kib * 1024;
  }
  return 0;
}

std::size_t peakRssBytes() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return std::size_t(ru.ru_maxrss) * 1024;
}

}  // namespace ryan
