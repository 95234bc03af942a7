#pragma once
// A minimal benchmark harness: named cases, repeated timing, JSON lines out.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "hexforge/kernel/ids.hpp"

namespace hexforge::bench {

struct Context {
  bool quick = false;  // small sizes, few runs: proves the benchmarks still run
};

struct Result {
  std::string name;
  std::size_t size = 0;  // hexes of the input
  std::string unit = "ms";
  std::vector<double> samples;
};

using Case = std::function<std::vector<Result>(const Context&)>;

// Registers a case at static-initialisation time.
struct Register {
  Register(std::string name, Case run);
};

struct RegisteredCase {
  std::string name;
  Case run;
};
std::vector<RegisteredCase>& registry();

// Runs fn `runs` times, returning milliseconds per run; `setup` runs untimed before each.
std::vector<double> timeRuns(int runs, const std::function<void()>& setup, const std::function<void()>& fn);

double currentRssMb();
double peakRssMb();

// Memory figures are taken in a fresh process: in a long one, pages earlier cases freed
// are reused and the growth reads too low (the old 0 B/hex). A memory probe builds its
// state and returns {bytes it made resident, elements} (RSS after − before, in the child).
struct MemoryProbeResult {
  double bytes = 0;
  double elements = 1;
};
using MemoryProbe = std::function<MemoryProbeResult(const Context&)>;
struct RegisterMemoryProbe {
  RegisterMemoryProbe(std::string name, MemoryProbe probe);
};
// Runs probe `name` in a child process (this executable with --memory-probe NAME) and
// returns bytes per element; throws when the child fails.
double bytesPerElementInFreshProcess(const std::string& name, const Context& ctx);
// The child's side: runs the probe and prints "bytes elements"; returns the exit code.
int runMemoryProbe(const std::string& name, const Context& ctx);

std::string toJsonLine(const Result& r);

// A file name in the temporary folder, unique to this process.
std::filesystem::path scratchPath(const std::string& name);
// A project file and its SQLite companions (-wal, -shm), where they exist.
void removeProjectFiles(const std::filesystem::path& project);
// The vertices of the block×block×block corner (the highest i, j, k) of makeGrid(n, n, n):
// the 100K-vertex selection of the drag benchmarks (block 47 in the 1M grid).
std::vector<kernel::VertexId> cornerBlockVertices(int n, int block);

}  // namespace hexforge::bench
