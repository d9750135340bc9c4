// Harness: the small Verilator wrapper every tvr bench uses: one VerilatedContext and model,
// half-cycle evaluation, reset, and an optional FST trace limited to a window of cycles.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include <verilated.h>
#include <verilated_fst_c.h>

namespace tvr_tb {

template <class Model>
class Harness {
 public:
  Harness() : ctx_(new VerilatedContext), top_(new Model(ctx_.get(), "top")) {}
  ~Harness() {
    if (trace_) trace_->close();
    top_->final();
  }
  Model& top() { return *top_; }
  uint64_t cycle() const { return cycle_; }

  // Trace cycles [start, start + cycles) to an FST file (cycles 0: to the end).
  void open_trace(const std::string& path, uint64_t start, uint64_t cycles) {
    ctx_->traceEverOn(true);
    trace_.reset(new VerilatedFstC);
    top_->trace(trace_.get(), 99);
    trace_->open(path.c_str());
    trace_start_ = start;
    trace_end_ = cycles ? start + cycles : ~uint64_t(0);
  }

  // Low phase: inputs of this cycle settle.
  void eval_low() {
    top_->clk_i = 0;
    top_->eval();
  }
  // Rising edge, then the next cycle begins.
  void edge() {
    dump(2 * cycle_);
    top_->clk_i = 1;
    top_->eval();
    dump(2 * cycle_ + 1);
    ++cycle_;
  }
  void reset(int cycles = 4) {
    top_->rst_ni = 0;
    for (int i = 0; i < cycles; ++i) {
      eval_low();
      edge();
    }
    top_->rst_ni = 1;
    eval_low();
  }

 private:
  void dump(uint64_t t) {
    if (trace_ && cycle_ >= trace_start_ && cycle_ < trace_end_) trace_->dump(t);
  }
  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<Model> top_;
  std::unique_ptr<VerilatedFstC> trace_;
  uint64_t cycle_ = 0, trace_start_ = 0, trace_end_ = 0;
};

}  // namespace tvr_tb
