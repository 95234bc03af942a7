#pragma once
// A minimal benchmark harness: named cases, repeated timing, JSON lines out.

#include <functional>
#include <string>
#include <vector>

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

std::string toJsonLine(const Result& r);

}  // namespace hexforge::bench
