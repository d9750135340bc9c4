// Tests of the command line: the shared parser (in process) and the `tvr` binary (exit codes,
// messages, outputs written only on success).
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tvr/cli_options.h"
#include "tvr/image_io.h"
#include "tvr/tf.h"

using namespace tvr;

namespace {

struct Run {
  int code;
  std::string out, err;
};

std::filesystem::path tmp_dir() {
  static const std::filesystem::path d = [] {
    auto p = std::filesystem::temp_directory_path() / ("tvr_test_cli_" + std::to_string(::getpid()));
    std::filesystem::create_directories(p);
    return p;
  }();
  return d;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// Runs the tvr binary (env: NAME=value words before it); a run longer than a minute is killed
// (exit code 124: a hang).
Run tvr_run(const std::string& args, const std::string& env = "") {
  const auto out = tmp_dir() / "stdout.txt", err = tmp_dir() / "stderr.txt";
  const std::string cmd = env + " timeout 60 '" + TVR_TVR_EXE + "' " + args + " > '" + out.string() + "' 2> '" + err.string() + "'";
  const int st = std::system(cmd.c_str());
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, slurp(out), slurp(err)};
}

CliOptions parse(const std::vector<std::string>& args) { return CliParser("tvr").parse(args); }

}  // namespace

TEST_CASE("cli: the parser fills the options", "[ref]") {
  const CliOptions o = parse({"render", "--phantom", "sphere:32", "--mode", "composite", "--tf", "ct-bone", "--lanes", "8",
                              "--viewport", "100x50", "--vpn", "1,-2,0.5", "--opacity-limit=0.5", "--no-leap",
                              "--template", "projections", "--out", "x.png", "--threads", "3"});
  CHECK(o.command == "render");
  CHECK(o.source == "sphere:32");
  CHECK(o.volume.phantom);
  CHECK(o.render.mode == Mode::Composite);
  CHECK(o.render.tf == tf_preset("ct-bone"));
  CHECK(o.render.tf_set);
  CHECK(o.render.lanes == 8);
  CHECK(o.view.viewport_w == 100);
  CHECK(o.view.viewport_h == 50);
  CHECK(o.view.vpn.y == -2);
  CHECK(o.render.opacity_limit == 0.5);
  CHECK_FALSE(o.render.leap);
  CHECK(o.render.template_method == TemplateMethod::Projections);
  CHECK(o.threads == 3);
  CHECK(o.render.opacity_correction);
  CHECK(o.render.normals == NormalMethod::PolygonSum);
  CHECK_FALSE(o.render.subvoxel);
  const CliOptions h = parse({"render", "--phantom", "box", "--hit", "subvoxel", "--shading", "phong", "--normals", "polygon", "--out", "x.png"});
  CHECK(h.render.subvoxel);
  CHECK(h.render.normals == NormalMethod::PolygonMean);
  CHECK_FALSE(h.render.white_material);
  CHECK(parse({"render", "--phantom", "box", "--shading", "phong", "--material", "white", "--out", "x.png"}).render.white_material);
  CHECK(parse({"render", "--phantom", "box", "--shading", "phong", "--normals", "polygon-sum", "--out", "x.png"}).render.normals ==
        NormalMethod::PolygonSum);
  CHECK(parse({"render", "--phantom", "box", "--shading", "phong", "--normals", "sobel", "--out", "x.png"}).render.normals ==
        NormalMethod::Sobel);
  CHECK_FALSE(parse({"render", "--phantom", "box", "--mode", "composite", "--no-opacity-correction", "--out", "x.png"})
                  .render.opacity_correction);
  const CliOptions s = parse({"slice", "vol.nrrd", "--preset", "coronal", "--position", "0.25", "--trilinear", "--out", "s.png"});
  CHECK(s.command == "slice");
  CHECK(s.source == "vol.nrrd");
  CHECK(*s.slice.preset == "coronal");
  CHECK(s.slice.position == 0.25);
  CHECK(s.slice.trilinear);
  const CliOptions a = parse({"render", "--phantom", "box", "--azimuth", "90", "--out", "a.png", "--shading", "phong", "--smooth", "3,30"});
  CHECK(a.view.vpn.x == Approx(1));
  CHECK(a.view.vpn.z == Approx(0).margin(1e-12));
  CHECK(a.render.smooth_k == 3);
  CHECK(a.render.smooth_thr == Approx(std::cos(30 * M_PI / 180)));
}

// Expected frames worked by hand from the rule in view.h (azimuth turns F towards R = U x F).
TEST_CASE("cli: --vup is the axis --azimuth/--elevation turn about", "[ref]") {
  auto near = [](const glm::dvec3& a, const glm::dvec3& b) { return glm::length(a - b) < 1e-12; };
  struct Case {
    std::vector<std::string> flags;
    glm::dvec3 vpn, vup;
  } cases[] = {
      {{"--azimuth", "90", "--vup", "0,0,1"}, {0, 1, 0}, {0, 0, 1}},    // z up: F = +x, R = +y
      {{"--azimuth", "0", "--vup", "0,0,1"}, {1, 0, 0}, {0, 0, 1}},
      {{"--azimuth", "180", "--vup", "0,0,2"}, {-1, 0, 0}, {0, 0, 1}},  // |up| does not matter
      {{"--elevation", "90", "--vup", "0,0,1"}, {0, 0, 1}, {-1, 0, 0}},
      {{"--azimuth", "90", "--vup", "0,-1,0"}, {-1, 0, 0}, {0, -1, 0}},  // -y up: F = +z, R = -x
      {{"--azimuth", "90", "--vup", "1,0,0"}, {0, 0, 1}, {1, 0, 0}},    // x up: F = +y, R = +z
      {{"--azimuth", "90"}, {1, 0, 0}, {0, 1, 0}},                       // the default +y, as before
      {{"--elevation", "30"}, {0, 0.5, std::sqrt(0.75)}, {0, std::sqrt(0.75), -0.5}},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args{"render", "--phantom", "box", "--out", "x.png"};
    args.insert(args.end(), c.flags.begin(), c.flags.end());
    const CliOptions o = parse(args);
    INFO(args[5] << " " << args[6] << " vpn " << o.view.vpn.x << "," << o.view.vpn.y << "," << o.view.vpn.z << " vup "
                 << o.view.vup.x << "," << o.view.vup.y << "," << o.view.vup.z);
    CHECK(near(o.view.vpn, c.vpn));
    CHECK(near(o.view.vup, c.vup));
  }
  // A tilted up axis: VPN stays perpendicular to it at elevation 0 and turns with azimuth.
  const CliOptions t = parse({"render", "--phantom", "box", "--out", "x.png", "--azimuth", "37", "--vup", "0.2,1,0.3"});
  CHECK(std::abs(glm::dot(t.view.vpn, glm::dvec3(0.2, 1, 0.3))) < 1e-12);
  CHECK(glm::length(t.view.vpn) == Approx(1));
}

TEST_CASE("cli: extra flags of another program", "[ref]") {
  CliParser p("tvr-sim");
  int latency = 0;
  bool trace = false;
  p.add_option("--mem-latency", "N", "memory latency in cycles", [&](const std::string& v) { latency = int(parse_int("--mem-latency", v, 0, 1000)); });
  p.add_switch("--trace", "write a waveform", [&] { trace = true; });
  p.parse(std::vector<std::string>{"render", "--phantom", "box", "--mem-latency", "12", "--trace", "--stats"});
  CHECK(latency == 12);
  CHECK(trace);
  CHECK_THAT(p.usage(), Catch::Contains("--mem-latency N"));
  CHECK_THROWS_WITH(p.parse(std::vector<std::string>{"render", "--phantom", "box", "--mem-latency", "x", "--stats"}),
                    Catch::Contains("--mem-latency: 'x' is not an integer"));
}

TEST_CASE("cli: bad command lines are usage errors with clear messages", "[ref]") {
  const std::pair<std::vector<std::string>, std::string> cases[] = {
      {{"render", "--phantom", "box", "--frob", "--out", "x.png"}, "unknown flag '--frob'"},
      {{"render", "--phantom", "box", "--out"}, "--out: missing value"},
      {{"render", "--phantom", "box", "--threshold", "12a", "--out", "x.png"}, "--threshold: '12a' is not an integer"},
      {{"render", "--phantom", "box", "--threshold", "300", "--out", "x.png"}, "--threshold: 300 is out of range (0..255)"},
      {{"render", "--phantom", "box", "--lanes", "3", "--out", "x.png"}, "--lanes: 3 is not 1, 2, 4 or 8"},
      {{"render", "--phantom", "box", "--vpn", "1,0", "--out", "x.png"}, "--vpn: '1,0' has 2 numbers, expected 3"},
      {{"render", "--phantom", "box", "--vpn", "0,0,0", "--out", "x.png"}, "--vpn: '0,0,0' is the zero vector"},
      {{"render", "--phantom", "box", "--azimuth", "10", "--vpn", "1,0,0", "--out", "x.png"}, "--azimuth/--elevation and --vpn both"},
      {{"render", "--phantom", "box", "--shading", "phong", "--mode", "mip", "--out", "x.png"}, "--shading phong needs a surface"},
      {{"render", "--phantom", "box", "--smooth", "3,20", "--out", "x.png"}, "--smooth needs --shading phong"},
      {{"render", "--phantom", "box", "--mode", "xray", "--out", "x.png"}, "--mode: 'xray' is not one of"},
      {{"render", "--phantom", "box", "--viewport", "2000x10", "--out", "x.png"}, "--viewport: 2000 is out of range"},
      {{"render", "--phantom", "box", "--trilinear", "--out", "x.png"}, "--trilinear is a slice flag"},
      {{"slice", "--phantom", "box", "--mode", "mip", "--out", "x.png"}, "--mode is a render flag"},
      {{"render", "vol.raw", "--phantom", "box", "--out", "x.png"}, "both a volume file"},
      {{"render", "--phantom", "box", "--dims", "4x4x4", "--out", "x.png"}, "--dims applies to raw files"},
      {{"render", "--out", "x.png"}, "missing SOURCE"},
      {{"draw", "--phantom", "box", "--out", "x.png"}, "unknown command 'draw'"},
      {{"render", "--phantom", "box"}, "nothing to do"},
      {{"render", "--phantom", "box", "--out", "a.png", "--out", "b.png"}, "--out given twice"},
      {{"render", "--phantom", "box", "--mode", "composite", "--tf", "/nonexistent.tf", "--out", "x.png"}, "/nonexistent.tf"},
      {{"render", "--phantom", "box", "--tf", "gray", "--out", "x.png"}, "--tf applies to --mode composite only"},
      {{"render", "--phantom", "box", "--vpn", "1,1,0", "--vup", "-2,-2,0", "--out", "x.png"}, "VUP is zero or parallel to VPN"},
      {{"slice", "--phantom", "box", "--axes", "1,0,0,-3,0,0", "--out", "x.png"}, "the two directions are parallel"},
      {{"render", "--phantom", "box", "--mode", "composite", "--tf", "/dev/zero", "--out", "x.png"}, "is not a regular file"},
      {{"render", "--phantom", "box", "--no-opacity-correction", "--out", "x.png"},
       "--no-opacity-correction applies to --mode composite only"},
      {{"render", "--phantom", "box", "--mode", "mip", "--hit", "subvoxel", "--out", "x.png"}, "--hit applies to --mode firsthit only"},
      {{"render", "--phantom", "box", "--hit", "half", "--out", "x.png"}, "--hit: 'half' is not one of voxel, subvoxel"},
      {{"render", "--phantom", "box", "--material", "white", "--out", "x.png"}, "--material needs --shading phong"},
      {{"render", "--phantom", "box", "--mode", "composite", "--shading", "phong", "--material", "white", "--out", "x.png"},
       "--material applies to --mode firsthit only"},
      {{"render", "--phantom", "box", "--shading", "phong", "--normals", "cubic", "--out", "x.png"},
       "is not one of polygon-sum, polygon, gradient, sobel"},
  };
  for (const auto& [args, msg] : cases) {
    INFO(msg);
    CHECK_THROWS_AS(parse(args), UsageError);
    CHECK_THROWS_WITH(parse(args), Catch::Contains(msg));
  }
}

TEST_CASE("cli: transfer function files", "[ref]") {
  const TransferFunction tf = parse_tf("# ramp\n0 0 0 0 0\n\n100 200 100 50 255  # end\n", "t.tf");
  CHECK(tf[0] == 0);
  CHECK(tf[50] == pack_rgba(100, 50, 25, 128));  // 127.5 rounds up
  CHECK(tf[100] == pack_rgba(200, 100, 50, 255));
  CHECK(tf[255] == tf[100]);
  CHECK_THROWS_WITH(parse_tf("0 0 0 0 0\n0 1 1 1 1\n", "t.tf"), Catch::Contains("t.tf:2") && Catch::Contains("does not increase"));
  CHECK_THROWS_WITH(parse_tf("0 0 0 0\n", "t.tf"), Catch::Contains("t.tf:1") && Catch::Contains("expected 5 numbers"));
  CHECK_THROWS_WITH(parse_tf("0 0 0 0 256\n", "t.tf"), Catch::Contains("outside 0..255"));
  CHECK_THROWS_WITH(parse_tf("0 x 0 0 0\n", "t.tf"), Catch::Contains("'x' is not an integer"));
  CHECK_THROWS_WITH(parse_tf("# nothing\n", "t.tf"), Catch::Contains("no control points"));
  // The example files are the presets.
  CHECK(load_tf(std::string(TVR_SOURCE_DIR) + "/ref/tf/ct-bone.tf") == tf_preset("ct-bone"));
  CHECK(load_tf(std::string(TVR_SOURCE_DIR) + "/ref/tf/mri.tf") == tf_preset("mri"));
}

TEST_CASE("cli: the tvr binary's exit codes, messages and outputs", "[ref]") {
  const std::string out = (tmp_dir() / "frame.png").string();
  std::filesystem::remove(out);

  Run r = tvr_run("render --phantom sphere:24 --viewport 40x30 --azimuth 20 --elevation 10 --out '" + out + "' --stats --psnr");
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("samples") && Catch::Contains("bricks leaped") && Catch::Contains("voxels visited") &&
                        Catch::Contains("psnr"));
  r = tvr_run("render --phantom sphere:24 --viewport 40x30 --out '" + out + "' --stats");
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("time") && !Catch::Contains("psnr"));
  r = tvr_run("render --phantom sphere:24 --out '" + out + "' --psnr");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("--psnr is a --stats line"));
  r = tvr_run("render --phantom sphere:24 --engine slow --out '" + out + "'");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("--engine 'slow' is not fast or model"));
  r = tvr_run("render --phantom sphere:24 --frames 3 --out '" + out + "'");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("names one file for 3 frames"));
  r = tvr_run("render --phantom sphere:24 --frames 3 --out '" + (tmp_dir() / "f-%03d-%d.png").string() + "'");
  CHECK(r.code == 2);

  // A turntable: frame n is the single render at azimuth 20 + 30 n, with the model engine too.
  const std::string pattern = (tmp_dir() / "turn-%03d.png").string(), single = (tmp_dir() / "single.png").string();
  r = tvr_run("render --phantom sphere:24 --viewport 40x30 --azimuth 20 --elevation 10 --frames 3 --azimuth-step 30 --out '" +
              pattern + "' --stats");
  CHECK(r.code == 0);
  size_t time_lines = 0;
  for (size_t p = r.out.find("\ntime "); p != std::string::npos; p = r.out.find("\ntime ", p + 1)) ++time_lines;
  CHECK(time_lines == 3);
  r = tvr_run("render --phantom sphere:24 --viewport 40x30 --azimuth 80 --elevation 10 --engine model --out '" + single + "'");
  CHECK(r.code == 0);
  REQUIRE(std::filesystem::exists((tmp_dir() / "turn-002.png").string()));
  CHECK(read_image((tmp_dir() / "turn-002.png").string()).rgba == read_image(single).rgba);
  REQUIRE(std::filesystem::exists(out));
  const Image img = read_image(out);
  CHECK(img.w == 40);
  CHECK(img.h == 30);

  r = tvr_run("render --phantom sphere:24 --frob");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("unknown flag '--frob'"));

  r = tvr_run("render --phantom sphere:24 --threshold");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("--threshold: missing value"));

  r = tvr_run("render --phantom sphere:24 --shading phong --mode minip --out x.png");
  CHECK(r.code == 2);

  // Render errors: exit 1, no output.
  const std::string missing = (tmp_dir() / "no_such_volume.nrrd").string();
  const std::string out2 = (tmp_dir() / "never.png").string();
  r = tvr_run("render '" + missing + "' --out '" + out2 + "'");
  CHECK(r.code == 1);
  CHECK_THAT(r.err, Catch::Contains("no_such_volume.nrrd"));
  CHECK_FALSE(std::filesystem::exists(out2));
  r = tvr_run("render --phantom nosuch --out '" + out2 + "'");
  CHECK(r.code == 1);
  CHECK_FALSE(std::filesystem::exists(out2));

  // A degenerate view or slice plane is a bad command line: exit 2.
  r = tvr_run("render --phantom sphere:8 --vpn 0,0,1 --vup 0,0,5 --out '" + out2 + "'");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("VUP is zero or parallel to VPN"));
  r = tvr_run("slice --phantom sphere:8 --axes 0,1,0,0,2,0 --out '" + out2 + "'");
  CHECK(r.code == 2);

  // --tf reads only a bounded regular file: /dev/zero, a FIFO (nobody writes it: an open
  // without O_NONBLOCK would block forever) and a 2 MiB file are usage errors at once.
  const std::string fifo = (tmp_dir() / "tf.fifo").string();
  std::filesystem::remove(fifo);
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const std::string big = (tmp_dir() / "big.tf").string();
  {
    std::ofstream f(big);
    for (int i = 0; i < (2 << 20) / 16; ++i) f << "# padding line.\n";
  }
  for (const std::string& tf : {std::string("/dev/zero"), fifo, big}) {
    INFO(tf);
    r = tvr_run("render --phantom sphere:8 --mode composite --tf '" + tf + "' --out '" + out2 + "'");
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("--tf: transfer function " + tf));
  }
  std::filesystem::remove(fifo);
  std::filesystem::remove(big);

  r = tvr_run("--help");
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("--opacity-limit"));
}

TEST_CASE("cli: an image I/O plugin that cannot be loaded is a clear error", "[ref]") {
  const std::string tif = (tmp_dir() / "no_plugin.tif").string(), png = (tmp_dir() / "no_plugin.png").string();
  const std::string not_elf = (tmp_dir() / "not_a_plugin.so").string();
  std::ofstream(not_elf) << "not a shared library\n";
  for (const std::string& plugin : {(tmp_dir() / "no_such_plugin.so").string(), not_elf}) {
    INFO(plugin);
    std::filesystem::remove(tif);
    std::filesystem::remove(png);
    const std::string env = "TVR_IMAGE_IO_PLUGIN='" + plugin + "'";
    Run r = tvr_run("render --phantom sphere:16 --viewport 20x20 --out '" + tif + "'", env);
    CHECK(r.code == 1);
    CHECK_THAT(r.err, Catch::Contains("cannot load the OpenImageIO plugin") && Catch::Contains(plugin));
    CHECK_FALSE(std::filesystem::exists(tif));
    // PNG files are written without the plugin, and --help needs no image I/O at all.
    r = tvr_run("render --phantom sphere:16 --viewport 20x20 --out '" + png + "'", env);
    CHECK(r.code == 0);
    CHECK(std::filesystem::exists(png));
    r = tvr_run("--help", env);
    CHECK(r.code == 0);
  }
  // The PNG written without the plugin reads back (through it) as the same render as a TIFF.
  REQUIRE(tvr_run("render --phantom sphere:16 --viewport 20x20 --out '" + tif + "'").code == 0);
  CHECK(read_image(png).rgba == read_image(tif).rgba);
  std::filesystem::remove(not_elf);
}
