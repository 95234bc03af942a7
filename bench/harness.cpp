#include "harness.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <sys/resource.h>
#include <unistd.h>

#include "hexforge/kernel/grid.hpp"

namespace hexforge::bench {

std::vector<RegisteredCase>& registry() {
  static std::vector<RegisteredCase> cases;
  return cases;
}

Register::Register(std::string name, Case run) { registry().push_back({std::move(name), std::move(run)}); }

std::vector<double> timeRuns(int runs, const std::function<void()>& setup, const std::function<void()>& fn) {
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    if (setup) setup();
    const auto t0 = std::chrono::steady_clock::now();
    fn();
    const auto t1 = std::chrono::steady_clock::now();
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  return ms;
}

double currentRssMb() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return double(resident) * double(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

double peakRssMb() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;
}

namespace {
std::vector<std::pair<std::string, MemoryProbe>>& probes() {
  static std::vector<std::pair<std::string, MemoryProbe>> all;
  return all;
}
}  // namespace

RegisterMemoryProbe::RegisterMemoryProbe(std::string name, MemoryProbe probe) {
  probes().emplace_back(std::move(name), std::move(probe));
}

int runMemoryProbe(const std::string& name, const Context& ctx) {
  for (const auto& [n, probe] : probes())
    if (n == name) {
      const MemoryProbeResult r = probe(ctx);
      std::printf("%.17g %.17g\n", r.bytes, r.elements);
      return 0;
    }
  std::fprintf(stderr, "hexforge-bench: no memory probe '%s'\n", name.c_str());
  return 2;
}

double bytesPerElementInFreshProcess(const std::string& name, const Context& ctx) {
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) throw std::runtime_error("cannot find this executable");
  self[n] = 0;
  const std::string command = "'" + std::string(self) + "' --memory-probe '" + name + "'" + (ctx.quick ? " --quick" : "");
  FILE* child = ::popen(command.c_str(), "r");
  if (!child) throw std::runtime_error("cannot start " + command);
  double bytes = 0, elements = 0;
  const int got = std::fscanf(child, "%lf %lf", &bytes, &elements);
  const int status = ::pclose(child);
  if (got != 2 || status != 0 || !(elements > 0)) throw std::runtime_error("memory probe " + name + " failed");
  return bytes / elements;
}

std::string toJsonLine(const Result& r) {
  std::vector<double> s = r.samples;
  std::sort(s.begin(), s.end());
  const double median = s.empty() ? 0 : (s.size() % 2 ? s[s.size() / 2] : 0.5 * (s[s.size() / 2 - 1] + s[s.size() / 2]));
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "{\"name\": \"%s\", \"size\": %zu, \"unit\": \"%s\", \"median\": %.6g, \"min\": %.6g, \"max\": %.6g, "
                "\"runs\": %zu, \"peak_rss_mb\": %.1f}",
                r.name.c_str(), r.size, r.unit.c_str(), median, s.empty() ? 0 : s.front(), s.empty() ? 0 : s.back(),
                s.size(), peakRssMb());
  return buf;
}

std::filesystem::path scratchPath(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("hexforge-bench-" + std::to_string(::getpid()) + "-" + name);
}

void removeProjectFiles(const std::filesystem::path& project) {
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(project.string() + suffix);
}

std::vector<kernel::VertexId> cornerBlockVertices(int n, int block) {
  std::vector<kernel::VertexId> out;
  for (int k = n - block + 1; k <= n; ++k)
    for (int j = n - block + 1; j <= n; ++j)
      for (int i = n - block + 1; i <= n; ++i) out.push_back(kernel::gridVertexId(n, n, i, j, k));
  return out;
}

}  // namespace hexforge::bench
