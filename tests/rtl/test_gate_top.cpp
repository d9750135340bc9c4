// test_gate_top: the Yosys gate netlist of tvr_top alone (P = 1, no UART; scripts/gate_check.sh
// --netlist --top tvr_top, built by units_gate_top.cmake) against the RTL of the same build,
// frame by frame through the testbench's frame runner (tb/sim_run.h): small phantoms in MIP
// and first hit without and with leaping, and a slice. Each run prints STATUS and the counters
// of both models, so a stalled stage shows; TVR_GATE_TRACE=DIR writes DIR/NAME-{rtl,net}.fst.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>

#include "Vgate_top_net.h"
#include "Vgate_top_rtl.h"
#include "compare.h"
#include "sim_run.h"
#include "tvr/cli_options.h"
#include "tvr/renderer.h"

namespace {

constexpr int kMemAddrW = TVR_GATE_TOP_MEM_ADDR_W;

void print_run(const char* model, const tvr_tb::SimResult& r) {
  const auto& c = r.counters;
  std::printf("  %s: status %08x cycles %llu samples %llu leaps %llu bundles %llu pixels %llu stall req/rsp/out "
              "%llu/%llu/%llu%s%s\n",
              model, unsigned(r.status), (unsigned long long)c.cycles, (unsigned long long)c.samples,
              (unsigned long long)c.leaps, (unsigned long long)c.bundles, (unsigned long long)c.pixels,
              (unsigned long long)c.stall_req, (unsigned long long)c.stall_rsp, (unsigned long long)c.stall_out,
              r.failure.empty() ? "" : ", failure: ", r.failure.c_str());
}

// One frame on both models and the reference; the netlist must give the RTL's pixels and
// counters, the RTL the reference's pixels.
void gate_frame(const std::string& name, std::vector<std::string> args) {
  for (const char* a : {"--lanes", "1", "--out", "unused.png"}) args.push_back(a);
  const tvr::CliOptions o = tvr::CliParser("tvr-sim").parse(args);
  const tvr::Volume vol = tvr::load_source(o);
  const tvr::FrameConfig cfg = tvr::make_config(o, vol);
  tvr_tb::SimOptions opt;
  opt.cycle_limit = 200000;
  const char* trace_dir = std::getenv("TVR_GATE_TRACE");
  if (trace_dir) opt.trace_path = std::string(trace_dir) + "/" + name + "-rtl.fst";
  const auto rtl = tvr_tb::SimRun<Vgate_top_rtl, 1, kMemAddrW>(cfg, vol, opt).run();
  if (trace_dir) opt.trace_path = std::string(trace_dir) + "/" + name + "-net.fst";
  const auto net = tvr_tb::SimRun<Vgate_top_net, 1, kMemAddrW>(cfg, vol, opt).run();
  const tvr::FrameResult ref = tvr::render_frame(cfg, vol, 1);
  std::printf("gate_top %s (%ux%u):\n", name.c_str(), cfg.out_w, cfg.out_h);
  print_run("rtl", rtl);
  print_run("net", net);
  std::fflush(stdout);
  INFO("frame " << name);
  REQUIRE(rtl.failure == "");
  REQUIRE(rtl.error_code == 0);
  CHECK(!tvr_tb::first_difference(rtl.image, ref.image));
  CHECK(net.failure == "");
  CHECK(net.status == rtl.status);
  CHECK(net.counters.samples == rtl.counters.samples);
  CHECK(net.counters.bundles == rtl.counters.bundles);
  CHECK(net.counters.pixels == rtl.counters.pixels);
  if (const auto d = tvr_tb::first_difference(net.image, rtl.image)) {
    INFO("first difference at (" << d->x << ", " << d->y << "): net " << std::hex << d->rtl_rgba << ", rtl " << d->ref_rgba);
    CHECK(tvr_tb::count_differences(net.image, rtl.image) == 0);
  }
}

const std::vector<std::string> kSphere = {"render", "--phantom", "sphere:12", "--viewport", "16x16"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& more) {
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

}  // namespace

TEST_CASE("gate top: MIP without leaping equals the RTL", "[rtl]") {
  gate_frame("mip-noleap", with(kSphere, {"--mode", "mip", "--no-leap"}));
}

TEST_CASE("gate top: first hit without leaping equals the RTL", "[rtl]") {
  gate_frame("firsthit-noleap", with(kSphere, {"--mode", "firsthit", "--no-leap", "--azimuth", "20"}));
}

TEST_CASE("gate top: leaping MIP and first hit equal the RTL", "[rtl]") {
  gate_frame("mip-leap", with(kSphere, {"--mode", "mip"}));
  gate_frame("firsthit-leap", with(kSphere, {"--mode", "firsthit", "--shading", "phong", "--elevation", "15"}));
}

TEST_CASE("gate top: a slice equals the RTL", "[rtl]") {
  gate_frame("slice", {"slice", "--phantom", "sphere:12", "--viewport", "16x16", "--preset", "axial"});
}
