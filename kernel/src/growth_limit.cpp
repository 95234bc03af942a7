#include "hexforge/kernel/growth_limit.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>

namespace hexforge::kernel {

namespace {

std::string grouped(std::size_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

}  // namespace

std::size_t freeMemoryBytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::size_t kb = 0;
  while (meminfo >> key >> kb) {
    if (key == "MemAvailable:") return kb * 1024;
    meminfo.ignore(256, '\n');
  }
  const long pages = ::sysconf(_SC_AVPHYS_PAGES), size = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && size > 0 ? std::size_t(pages) * std::size_t(size) : 0;
}

std::string growthBeyond(const WorkEstimate& e, const GrowthLimit& limit, const std::string& id, std::size_t freeBytes) {
  const std::size_t bytes = e.bytes();
  const bool tooMany = e.newHexes > limit.maxNewHexes;
  const bool tooBig = freeBytes > 0 && double(bytes) > limit.maxShareOfFreeMemory * double(freeBytes);
  if (!tooMany && !tooBig) return {};
  char gb[32], freeGb[32];
  std::snprintf(gb, sizeof gb, "%.1f GB", double(bytes) / 1e9);
  std::snprintf(freeGb, sizeof freeGb, "%.1f GB", double(freeBytes) / 1e9);
  return id + " would create about " + grouped(e.newHexes) + " hexes (" + grouped(e.liveHexesAfter) + " in all, about " +
         gb + " more memory; " + freeGb + " free)";
}

}  // namespace hexforge::kernel
