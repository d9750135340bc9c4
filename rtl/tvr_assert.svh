// tvr_assert.svh: the core's assertion macros, one set for simulation and for proof (in the
//   manner of lowRISC's prim_assert). rtl.f lists this file first, so every module sees the
//   macros without an `include. Each macro takes a label and uses the module's clk_i and
//   rst_ni; nothing is checked while rst_ni is low.
//     FORMAL     (Yosys read_verilog -formal, formal/*.sby): assert, assume and cover
//     SYNTHESIS  (Yosys, Vivado): nothing at all, so synthesis is unchanged
//     otherwise  (Verilator --assert): asserts and assumes are checked and stop the simulation
//                with the label; covers are left to the proofs
//   TVR_ASSERT(name, cond)                     cond holds in every cycle
//   TVR_ASSUME(name, cond)                     the same of an input (a proof assumes it)
//   TVR_ASSERT_NEXT(name, pre, post)           pre in one cycle: post in the next
//   TVR_ASSUME_NEXT(name, pre, post)
//   TVR_ASSERT_HOLD(name, valid, ready, data)  a stalled beat stays: valid && !ready, then valid
//   TVR_ASSUME_HOLD(name, valid, ready, data)  again in the next cycle with the same data
//   TVR_COVER(name, cond)                      a proof shows a trace that reaches cond
// In a proof every TVR_ASSERT_NEXT / _HOLD also covers its precondition (name_reached), so
// the cover run shows that none of them holds only because its trigger cannot happen.
`ifndef TVR_ASSERT_SVH
`define TVR_ASSERT_SVH

// TVR_CHECKS: defined where properties are checked (a proof, or a simulation), so the helper
// logic of a module's properties (counters, trackers) goes inside `ifdef TVR_CHECKS.
`ifdef FORMAL
`define TVR_CHECKS
`elsif SYNTHESIS
`else
`define TVR_CHECKS
`endif

`ifdef FORMAL

// The labels name blocks, not the assertions: Yosys keeps block names apart per generate
// iteration, but not assertion labels.
`define TVR_ASSERT(name, cond) \
  always @(posedge clk_i) begin : name if (rst_ni) assert (cond); end
`define TVR_ASSUME(name, cond) \
  always @(posedge clk_i) begin : name if (rst_ni) assume (cond); end
`define TVR_ASSERT_NEXT(name, pre, post) \
  always @(posedge clk_i) begin : name if (rst_ni && $past(rst_ni) && $past(pre)) assert (post); end \
  always @(posedge clk_i) begin : name``_reached if (rst_ni && $past(rst_ni)) cover ($past(pre)); end
`define TVR_ASSUME_NEXT(name, pre, post) \
  always @(posedge clk_i) begin : name if (rst_ni && $past(rst_ni) && $past(pre)) assume (post); end
`define TVR_ASSERT_HOLD(name, valid, ready, data) \
  `TVR_ASSERT_NEXT(name, (valid) && !(ready), (valid) && (data) == $past(data))
`define TVR_ASSUME_HOLD(name, valid, ready, data) \
  `TVR_ASSUME_NEXT(name, (valid) && !(ready), (valid) && (data) == $past(data))
`define TVR_COVER(name, cond) \
  always @(posedge clk_i) begin : name if (rst_ni) cover (cond); end

`elsif SYNTHESIS

`define TVR_ASSERT(name, cond)
`define TVR_ASSUME(name, cond)
`define TVR_ASSERT_NEXT(name, pre, post)
`define TVR_ASSUME_NEXT(name, pre, post)
`define TVR_ASSERT_HOLD(name, valid, ready, data)
`define TVR_ASSUME_HOLD(name, valid, ready, data)
`define TVR_COVER(name, cond)

`else  // simulation

// Only the asynchronous use of rst_ni (no SYNCASYNCNET); name_pre_q remembers pre.
`define TVR_ASSERT(name, cond) \
  always_ff @(posedge clk_i or negedge rst_ni) \
    if (rst_ni) name: assert (cond) else $error("%m: assertion %s failed", `"name`");
`define TVR_ASSUME(name, cond) `TVR_ASSERT(name, cond)
`define TVR_ASSERT_NEXT(name, pre, post) \
  logic name``_pre_q; \
  always_ff @(posedge clk_i or negedge rst_ni) \
    if (!rst_ni) name``_pre_q <= 1'b0; \
    else begin \
      name``_pre_q <= (pre); \
      if (name``_pre_q) name: assert (post) else $error("%m: assertion %s failed", `"name`"); \
    end
`define TVR_ASSUME_NEXT(name, pre, post) `TVR_ASSERT_NEXT(name, pre, post)
`define TVR_ASSERT_HOLD(name, valid, ready, data) \
  `TVR_ASSERT_NEXT(name, (valid) && !(ready), (valid) && (data) == $past(data))
`define TVR_ASSUME_HOLD(name, valid, ready, data) `TVR_ASSERT_HOLD(name, valid, ready, data)
`define TVR_COVER(name, cond)

`endif

`endif  // TVR_ASSERT_SVH
