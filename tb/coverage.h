// Line and toggle coverage of a Verilated context (make coverage). In a build with coverage
// (VM_COVERAGE) and TVR_COVERAGE_DIR set, each context's counts are added up in the process
// before its model goes away, and the process writes one file, TVR_COVERAGE_DIR/cov-<pid>.dat,
// at exit (a frame per context would otherwise leave one file per frame). Elsewhere a no-op.
#pragma once
#include <verilated.h>

#if VM_COVERAGE
#include <unistd.h>
#include <verilated_cov.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#endif

namespace tvr_tb {

#if VM_COVERAGE
namespace coverage_detail {
// Points of the verilator_coverage format: "C '<key>' <count>" per line.
struct Sum {
  std::mutex lock;
  std::map<std::string, unsigned long long> counts;
  std::string dir;
  ~Sum() {
    if (dir.empty() || counts.empty()) return;
    std::ofstream f(dir + "/cov-" + std::to_string(::getpid()) + ".dat");
    f << "# SystemC::Coverage-3\n";
    for (const auto& [key, n] : counts) f << "C '" << key << "' " << n << "\n";
  }
};
inline Sum& sum() {
  static Sum s;
  return s;
}
}  // namespace coverage_detail
#endif

// Call before the context's model is destroyed (Harness does); the context's points are
// dropped after they are counted, so a context that gets another model counts it afresh.
inline void collect_coverage(VerilatedContext& ctx) {
#if VM_COVERAGE
  const char* dir = std::getenv("TVR_COVERAGE_DIR");
  if (!dir || !*dir) return;
  auto& s = coverage_detail::sum();
  std::lock_guard<std::mutex> g(s.lock);
  s.dir = dir;
  const std::string tmp = s.dir + "/part-" + std::to_string(::getpid()) + ".dat";
  ctx.coveragep()->write(tmp.c_str());
  std::ifstream in(tmp);
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() < 4 || line[0] != 'C') continue;
    const size_t q = line.rfind('\'');
    if (q == std::string::npos || q < 3) continue;
    s.counts[line.substr(3, q - 3)] += std::strtoull(line.c_str() + q + 1, nullptr, 10);
  }
  std::remove(tmp.c_str());
  ctx.coveragep()->clear();  // the model's counters go with it: no dangling points
#else
  (void)ctx;
#endif
}

}  // namespace tvr_tb

namespace tvr_tb {

// For a bench with its own context: declare it after the model, so it runs before the model
// is destroyed.
class CoverageAtScopeEnd {
 public:
  explicit CoverageAtScopeEnd(VerilatedContext& ctx) : ctx_(ctx) {}
  ~CoverageAtScopeEnd() { collect_coverage(ctx_); }

 private:
  VerilatedContext& ctx_;
};

}  // namespace tvr_tb
