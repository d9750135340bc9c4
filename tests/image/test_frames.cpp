// Whole frames through the RTL (tvr_top, tb/sim.h) against the reference, pixel for pixel:
// every mode, shading, views along every axis both ways, oblique views and a roll, slices,
// P = 1, 4 and 8, memory latency/stalls/bandwidth and stream back-pressure; leaping and wider
// bundles give identical images in fewer cycles. Small phantoms; the real volumes are [slow].
#include <cstdio>
#include <fstream>

#include "frame_check.h"

namespace {
const std::vector<std::string> kSmall = {"--phantom", "shepp-logan:24", "--viewport", "40x32", "--lanes", "4"};

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}
std::vector<std::string> render(const std::vector<std::string>& more) {
  return with(with({"render"}, kSmall), more);
}
}  // namespace

TEST_CASE("frame: every mode, oblique view", "[image]") {
  for (const char* mode : {"firsthit", "average", "mip", "minip", "composite"}) {
    SECTION(mode) { run_frame(render({"--mode", mode, "--azimuth", "30", "--elevation", "20"})); }
  }
}

TEST_CASE("frame: shading on and off", "[image]") {
  SECTION("firsthit phong") { run_frame(render({"--mode", "firsthit", "--shading", "phong", "--azimuth", "20"})); }
  SECTION("firsthit none") { run_frame(render({"--mode", "firsthit", "--shading", "none", "--azimuth", "20"})); }
  SECTION("composite phong") { run_frame(render({"--mode", "composite", "--shading", "phong", "--elevation", "25"})); }
  SECTION("gradient normals") {
    run_frame(render({"--mode", "firsthit", "--shading", "phong", "--normals", "gradient", "--azimuth", "35"}));
  }
  SECTION("smoothing 3") { run_frame(render({"--mode", "firsthit", "--shading", "phong", "--smooth", "3,30"})); }
  SECTION("smoothing 5") {
    run_frame(render({"--mode", "firsthit", "--shading", "phong", "--smooth", "5,40", "--azimuth", "-15"}));
  }
}

TEST_CASE("frame: polygon-mean and sobel normals at P = 1, 4 and 8, one image", "[image]") {
  for (const char* normals : {"polygon", "sobel"}) {
    SECTION(normals) {
      auto args = render({"--mode", "firsthit", "--shading", "phong", "--normals", normals, "--smooth", "3,30",
                          "--azimuth", "35", "--elevation", "-20"});
      const FrameRun p4 = run_frame(args);
      args[6] = "1";  // --lanes 1
      const FrameRun p1 = run_frame(args);
      args[6] = "8";
      const FrameRun p8 = run_frame(args);
      CHECK(tvr_tb::count_differences(p1.rtl.image, p4.rtl.image) == 0);
      CHECK(tvr_tb::count_differences(p8.rtl.image, p4.rtl.image) == 0);
    }
  }
  SECTION("composite, polygon mean") {
    run_frame(render({"--mode", "composite", "--shading", "phong", "--normals", "polygon", "--elevation", "25"}));
  }
}

TEST_CASE("frame: views along each axis, both directions", "[image]") {
  const std::vector<std::pair<const char*, const char*>> views = {
      {"1,0,0", "0,1,0"}, {"-1,0,0", "0,1,0"}, {"0,1,0", "0,0,1"},
      {"0,-1,0", "0,0,1"}, {"0,0,1", "0,1,0"}, {"0,0,-1", "0,1,0"}};
  for (const auto& [vpn, vup] : views) {
    SECTION(std::string("vpn ") + vpn) {
      run_frame(render({"--mode", "firsthit", "--vpn", vpn, "--vup", vup}));
      run_frame(render({"--mode", "mip", "--vpn", vpn, "--vup", vup}));
    }
  }
}

TEST_CASE("frame: oblique 30, 45, 60 degrees and a VUP roll", "[image]") {
  for (const char* a : {"30", "45", "60"}) {
    SECTION(std::string("azimuth = elevation = ") + a) {
      run_frame(render({"--mode", "firsthit", "--shading", "phong", "--azimuth", a, "--elevation", a}));
      run_frame(render({"--mode", "composite", "--azimuth", a, "--elevation", std::string("-") + a}));
    }
  }
  SECTION("roll") { run_frame(render({"--mode", "mip", "--vpn", "0.3,0.2,1", "--vup", "1,1,0"})); }
}

TEST_CASE("frame: slices nearest and trilinear", "[image]") {
  const std::vector<std::string> s = {"slice", "--phantom", "shepp-logan:24", "--viewport", "32x32", "--lanes", "4"};
  SECTION("axial nearest") { run_frame(with(s, {"--preset", "axial"})); }
  SECTION("sagittal trilinear") { run_frame(with(s, {"--preset", "sagittal", "--trilinear"})); }
  SECTION("coronal trilinear") { run_frame(with(s, {"--preset", "coronal", "--position", "0.3", "--trilinear"})); }
  SECTION("oblique trilinear") { run_frame(with(s, {"--axes", "1,0.5,0,0,0.4,1", "--trilinear"})); }
}

TEST_CASE("frame: P = 1, 4 and 8 give one image, wider bundles in fewer cycles", "[image]") {
  for (const char* mode : {"firsthit", "average", "mip", "minip", "composite"}) {
    SECTION(mode) {
      const auto args = with({"render", "--phantom", "shepp-logan:24", "--viewport", "32x32", "--mode", mode,
                              "--azimuth", "25", "--elevation", "15"},
                             {});
      const FrameRun p4 = run_frame(with(args, {"--lanes", "4"}));
      const FrameRun p1 = run_frame(with(args, {"--lanes", "1"}));
      const FrameRun p8 = run_frame(with(args, {"--lanes", "8"}));
      CHECK(tvr_tb::count_differences(p1.rtl.image, p4.rtl.image) == 0);
      CHECK(tvr_tb::count_differences(p8.rtl.image, p4.rtl.image) == 0);
      CHECK(p4.rtl.counters.cycles < p1.rtl.counters.cycles);
      CHECK(p8.rtl.counters.cycles < p1.rtl.counters.cycles);
    }
  }
}

TEST_CASE("frame: P = 8, every mode with shading, slices", "[image]") {
  auto p8 = [](std::vector<std::string> args) {
    args[6] = "8";  // --lanes 8
    return args;
  };
  for (const char* mode : {"firsthit", "average", "mip", "minip", "composite"}) {
    SECTION(mode) { run_frame(p8(render({"--mode", mode, "--azimuth", "-35", "--elevation", "20"}))); }
  }
  SECTION("firsthit phong, smoothing 3") {
    run_frame(p8(render({"--mode", "firsthit", "--shading", "phong", "--smooth", "3,30", "--azimuth", "50"})));
  }
  SECTION("gradient normals") {
    run_frame(p8(render({"--mode", "firsthit", "--shading", "phong", "--normals", "gradient", "--elevation", "-30"})));
  }
  SECTION("slice trilinear") {
    run_frame({"slice", "--phantom", "shepp-logan:24", "--viewport", "24x24", "--lanes", "8", "--axes",
               "1,0.5,0,0,0.4,1", "--trilinear"});
  }
}

TEST_CASE("frame: leaping gives the same image in fewer cycles", "[image]") {
  for (const char* mode : {"firsthit", "average", "mip", "minip", "composite"}) {
    SECTION(mode) {
      // A box in empty space: most bricks are empty for every mode.
      const std::vector<std::string> args = {"render", "--phantom", "box:48", "--viewport", "32x32", "--lanes", "4",
                                             "--mode", mode, "--azimuth", "10", "--elevation", "5"};
      const FrameRun leap = run_frame(args);
      const FrameRun walk = run_frame(with(args, {"--no-leap"}));
      CHECK(tvr_tb::count_differences(leap.rtl.image, walk.rtl.image) == 0);
      CHECK(leap.rtl.counters.leaps > 0);
      CHECK(leap.rtl.counters.samples < walk.rtl.counters.samples);
      CHECK(walk.rtl.counters.leaps == 0);
      CHECK(leap.rtl.counters.cycles < walk.rtl.counters.cycles);
    }
  }
}

TEST_CASE("frame: long random memory latency, stalls, bandwidth and back-pressure", "[image]") {
  tvr_tb::SimOptions slow;
  slow.mem.latency = 30;
  slow.mem.jitter = 20;
  slow.mem.stall = 0.3;
  slow.mem.seed = 11;
  slow.out_stall = 0.4;
  SECTION("firsthit gradient, P = 4") {
    run_frame(render({"--mode", "firsthit", "--shading", "phong", "--normals", "gradient", "--azimuth", "30"}), slow);
  }
  SECTION("firsthit sobel, P = 4 and P = 1; polygon mean, P = 8") {
    auto args = render({"--mode", "firsthit", "--shading", "phong", "--normals", "sobel", "--azimuth", "-50"});
    run_frame(args, slow);
    args[6] = "1";  // --lanes 1
    run_frame(args, slow);
    args = render({"--mode", "firsthit", "--shading", "phong", "--normals", "polygon", "--azimuth", "70"});
    args[6] = "8";
    run_frame(args, slow);
  }
  SECTION("composite, P = 1") {
    auto args = render({"--mode", "composite", "--azimuth", "-40", "--elevation", "10"});
    args[6] = "1";  // --lanes 1
    run_frame(args, slow);
  }
  SECTION("slice trilinear") {
    run_frame({"slice", "--phantom", "shepp-logan:24", "--viewport", "24x24", "--lanes", "4", "--preset", "axial",
               "--trilinear"},
              slow);
  }
  SECTION("composite and mip, P = 8") {
    auto args = render({"--mode", "composite", "--azimuth", "120", "--elevation", "-10"});
    args[6] = "8";  // --lanes 8
    run_frame(args, slow);
    args = render({"--mode", "mip", "--vpn", "0.2,1,0.4", "--vup", "0,0,1"});
    args[6] = "8";
    run_frame(args, slow);
  }
  SECTION("bandwidth 1 request per cycle") {
    tvr_tb::SimOptions bw;
    bw.mem.bandwidth = 1.0;
    const FrameRun limited = run_frame(render({"--mode", "mip", "--no-leap"}), bw);
    const FrameRun free = run_frame(render({"--mode", "mip", "--no-leap"}));
    CHECK(limited.rtl.counters.cycles > free.rtl.counters.cycles);
    CHECK(limited.rtl.counters.stall_req > 0);
  }
}

// External memory answers hundreds of cycles late: the ray caster's queues (RayOutstanding
// reads per bank in flight) and the arbiter's id FIFOs must hold that many, in order, with
// jitter and stalls on top, and no pixel may change.
TEST_CASE("frame: memory latency 200 with jitter, stalls and back-pressure, P = 1, 4 and 8", "[image]") {
  tvr_tb::SimOptions far;
  far.mem.latency = 200;
  far.mem.jitter = 16;
  far.mem.stall = 0.2;
  far.mem.seed = 5;
  far.out_stall = 0.3;
  for (const char* mode : {"firsthit", "average", "mip", "minip", "composite"}) {
    SECTION(std::string("P = 4 ") + mode) {
      run_frame(render({"--mode", mode, "--azimuth", "30", "--elevation", "20"}), far);
    }
  }
  SECTION("P = 1 composite, P = 8 mip and minip") {
    auto args = render({"--mode", "composite", "--azimuth", "-40", "--elevation", "10"});
    args[6] = "1";  // --lanes 1
    run_frame(args, far);
    for (const char* mode : {"mip", "minip"}) {
      args = render({"--mode", mode, "--azimuth", "60", "--elevation", "-15"});
      args[6] = "8";
      run_frame(args, far);
    }
  }
  SECTION("P = 4 firsthit phong, gradient normals (the shading client at latency 200)") {
    run_frame(render({"--mode", "firsthit", "--shading", "phong", "--normals", "gradient", "--azimuth", "30"}), far);
  }
  SECTION("the ray caster hides latency 200: MIP without leaping within 10 % of latency 0") {
    tvr_tb::SimOptions lat200;
    lat200.mem.latency = 200;
    const std::vector<std::string> args = {"render", "--phantom", "shepp-logan:24", "--viewport", "64x64", "--lanes",
                                           "4", "--mode", "mip", "--no-leap", "--azimuth", "30", "--elevation", "20"};
    const FrameRun near = run_frame(args);
    const FrameRun late = run_frame(args, lat200);
    CHECK(tvr_tb::count_differences(near.rtl.image, late.rtl.image) == 0);
    CHECK(double(late.rtl.counters.cycles) <= 1.1 * double(near.rtl.counters.cycles));
  }
}

namespace {
std::string data_file(const char* name) {
  const std::string path = std::string(TVR_DATA_DIR) + "/" + name;
  if (!std::ifstream(path)) FAIL(path << " is missing: run scripts/fetch-data.sh (make data)");
  return path;
}
}  // namespace

TEST_CASE("frame: engine CT, firsthit with Phong, 128x128", "[image][slow]") {
  run_frame({"render", data_file("engine.256x256x110"), "--azimuth", "30", "--elevation", "20", "--mode", "firsthit",
             "--threshold", "60", "--shading", "phong", "--viewport", "128x128", "--lanes", "4"});
}

TEST_CASE("frame: engine CT and MRI brain, polygon-mean and sobel normals, P = 1, 4 and 8", "[image][slow]") {
  const std::string engine = data_file("engine.256x256x110"), brain = data_file("brain.256x256x109");
  const std::vector<std::string> phong = {"--mode", "firsthit", "--shading", "phong", "--smooth", "3,30"};
  run_frame(with({"render", engine, "--azimuth", "40", "--elevation", "25", "--threshold", "80", "--viewport", "128x128",
                  "--lanes", "4", "--normals", "sobel"},
                 phong));
  run_frame(with({"render", engine, "--azimuth", "-30", "--elevation", "10", "--threshold", "80", "--viewport", "96x96",
                  "--lanes", "8", "--normals", "polygon"},
                 phong));
  run_frame(with({"render", brain, "--vup", "0,0,1", "--azimuth", "90", "--threshold", "40", "--viewport", "96x96",
                  "--lanes", "1", "--normals", "sobel"},
                 phong));
  run_frame(with({"render", brain, "--vup", "0,0,1", "--azimuth", "200", "--threshold", "40", "--viewport", "128x128",
                  "--lanes", "4", "--normals", "polygon"},
                 phong));
}

TEST_CASE("frame: MRI brain, composite and MIP, 128x128", "[image][slow]") {
  const std::string brain = data_file("brain.256x256x109");
  run_frame({"render", brain, "--azimuth", "-60", "--mode", "composite", "--tf", "mri", "--viewport", "128x128",
             "--lanes", "4"});
  run_frame({"render", brain, "--vpn", "0,1,0", "--vup", "0,0,1", "--mode", "mip", "--viewport", "128x128", "--lanes",
             "4"});
}
