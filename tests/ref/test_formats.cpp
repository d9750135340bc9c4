// Tests of the NIfTI and DICOM readers and of orientation on load (ref/src/io/volume_nifti.cpp,
// volume_dicom.cpp, orientation.cpp) on files written by other programs: nibabel, GDCM's
// gdcmimg and gdcmconv, DCMTK's dcmodify (tests/formats/make_fixtures.py), with expected
// volumes from numpy and nibabel's orientation code; NRRD and MetaImage orientation on headers
// written here with an expected volume from the index formula.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tvr/error.h"
#include "tvr/volume.h"

namespace fs = std::filesystem;
using tvr::VolumeOptions;

namespace {

fs::path temp_dir(const std::string& tag) {
  static std::atomic<int> counter{0};
  auto p = fs::temp_directory_path() / ("tvr-test-formats-" + tag + "-" + std::to_string(::getpid()) + "-" +
                                        std::to_string(counter++));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::vector<uint8_t> slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

// Runs make_fixtures.py into `dir` and returns the manifest's lines.
std::vector<std::string> make_fixtures(const fs::path& dir, const std::string& extra_args) {
  const std::string cmd = std::string(TVR_PYTHON3) + " '" + TVR_SOURCE_DIR + "/tests/formats/make_fixtures.py' '" +
                          dir.string() + "' " + extra_args + " > '" + dir.string() + ".log' 2>&1";
  const int st = std::system(cmd.c_str());
  const std::vector<uint8_t> log_bytes = slurp(dir.string() + ".log");
  const std::string log(log_bytes.begin(), log_bytes.end());
  INFO(cmd << "\n" << log);
  REQUIRE((WIFEXITED(st) && WEXITSTATUS(st) == 0));
  std::ifstream m(dir / "manifest.txt");
  std::vector<std::string> lines;
  for (std::string line; std::getline(m, line);)
    if (!line.empty()) lines.push_back(line);
  REQUIRE(!lines.empty());
  return lines;
}

VolumeOptions with_window(const std::string& w) {
  VolumeOptions o;
  if (w != "-") {
    const size_t comma = w.find(',');
    o.window_level = std::array<double, 2>{std::stod(w.substr(0, comma)), std::stod(w.substr(comma + 1))};
  }
  return o;
}

// Every case of a manifest: the volume equals the expected one voxel for voxel, with its
// dims and spacing, or the load fails naming what the manifest says.
void check_manifest(const std::vector<std::string>& lines) {
  int ok = 0, fail = 0;
  for (const auto& line : lines) {
    std::istringstream is(line);
    std::string kind, source, window;
    is >> kind >> source >> window;
    INFO(line);
    if (kind == "ok") {
      std::array<int, 3> dims{};
      std::array<double, 3> spacing{};
      std::string expected;
      is >> dims[0] >> dims[1] >> dims[2] >> spacing[0] >> spacing[1] >> spacing[2] >> expected;
      tvr::Volume v;
      REQUIRE_NOTHROW(v = tvr::load_volume(source, with_window(window)));
      CHECK(v.dims == dims);
      for (int a = 0; a < 3; ++a) CHECK(v.spacing[a] == Approx(spacing[a]).epsilon(1e-5));
      const std::vector<uint8_t> want = slurp(expected);
      REQUIRE(want.size() == v.data.size());
      size_t bad = 0, first = 0;
      for (size_t i = 0; i < want.size(); ++i)
        if (want[i] != v.data[i] && bad++ == 0) first = i;
      INFO("first differing voxel " << first << " of " << want.size() << ": " << int(v.data[first]) << " want "
                                    << int(want[first]));
      CHECK(bad == 0);
      ++ok;
    } else {
      std::string message;
      std::getline(is, message);
      message = message.substr(message.find_first_not_of(' '));
      CHECK_THROWS_AS(tvr::load_volume(source, with_window(window)), tvr::Error);
      CHECK_THROWS_WITH(tvr::load_volume(source, with_window(window)), Catch::Contains(message));
      ++fail;
    }
  }
  CHECK(ok > 0);
  CHECK(fail >= 0);
}

void write_text(const fs::path& p, const std::string& s) {
  std::ofstream f(p, std::ios::binary);
  f << s;
}

// The asymmetric test volume: value of file voxel (i, j, k).
uint8_t asym(int i, int j, int k) { return uint8_t((i * 7 + j * 13 + k * 29) % 250 + 1); }

}  // namespace

TEST_CASE("formats: NIfTI files by nibabel and DICOM series by gdcmimg/dcmodify, with their errors", "[ref]") {
  const fs::path dir = temp_dir("small");
  const auto lines = make_fixtures(dir / "fx", "");
  CHECK(lines.size() >= 15);
  check_manifest(lines);
  fs::remove_all(dir);
}

TEST_CASE("formats: the engine CT as a 110-file DICOM series and the MRI head as NIfTI", "[ref][slow]") {
  const std::string engine = std::string(TVR_DATA_DIR) + "/engine.256x256x110";
  const std::string brain = std::string(TVR_DATA_DIR) + "/brain.256x256x109";
  INFO("fetch the volumes with scripts/fetch-data.sh");
  REQUIRE(fs::exists(engine));
  REQUIRE(fs::exists(brain));
  const fs::path dir = temp_dir("real");
  const auto lines = make_fixtures(dir / "fx", "'" + engine + "' '" + brain + "'");
  check_manifest(lines);
  // The engine series in HU: the CT preset windows apply to its real values (-1024..-514 HU).
  const auto hu = tvr::load_volume((dir / "fx" / "dicom_engine").string(), [] {
    VolumeOptions o;
    o.preset = "ct-lung";  // 1500,-600: -1024 HU -> floor((-1024+1350)*255/1500+0.5) = 55
    return o;
  }());
  CHECK(*std::min_element(hu.data.begin(), hu.data.end()) == 55);
  CHECK(hu.dims == std::array<int, 3>{256, 256, 110});
  fs::remove_all(dir);
}

TEST_CASE("formats: orientation maps onto RAS+ by the nearest axes", "[ref]") {
  using Dirs = std::array<std::array<double, 3>, 3>;
  // Identity, a permutation with flips, 20 degrees oblique.
  tvr::AxisMap m = tvr::ras_axis_map(Dirs{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, "f");
  CHECK(m.file_axis == std::array<int, 3>{0, 1, 2});
  CHECK(m.flip == std::array<bool, 3>{false, false, false});
  m = tvr::ras_axis_map(Dirs{{{0, -2, 0}, {0, 0, 3}, {-1, 0, 0}}}, "f");  // i -> P, j -> S, k -> L
  CHECK(m.file_axis == std::array<int, 3>{2, 0, 1});
  CHECK(m.flip == std::array<bool, 3>{true, true, false});
  CHECK(tvr::describe(m) == "RAS+ = file (-k, -i, +j), oblique 0.0 deg");
  const double c = std::cos(20 * M_PI / 180), s = std::sin(20 * M_PI / 180);
  m = tvr::ras_axis_map(Dirs{{{c, s, 0}, {-s, c, 0}, {0, 0, 1}}}, "f");
  CHECK(m.file_axis == std::array<int, 3>{0, 1, 2});
  CHECK(m.obliquity_deg == Approx(20));
  CHECK_THROWS_WITH(tvr::ras_axis_map(Dirs{{{1, 0, 0}, {0, 0, 0}, {0, 0, 1}}}, "f"), Catch::Contains("f: the direction of index axis j is zero"));
  CHECK_THROWS_WITH(tvr::ras_axis_map(Dirs{{{1, 0, 0}, {0, 1, 0}, {1, 1, 0}}}, "f"), Catch::Contains("coplanar"));
}

TEST_CASE("formats: NRRD space directions and MetaImage TransformMatrix orient the volume", "[ref]") {
  const fs::path dir = temp_dir("orient");
  const int ni = 6, nj = 5, nk = 4;
  std::string raw;
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) raw.push_back(char(asym(i, j, k)));
  write_text(dir / "a.raw", raw);

  // In LPS: i -> posterior 2 mm (RAS -y), j -> left 1 mm (RAS -x), k -> superior 3 mm (+z).
  // So RAS+ x = file -j, y = file -i, z = file +k: voxel (x, y, z) = file (ni-1-y, nj-1-x, z).
  auto check_lps = [&](const tvr::Volume& v) {
    REQUIRE(v.dims == std::array<int, 3>{nj, ni, nk});
    CHECK(v.spacing == std::array<double, 3>{1, 2, 3});
    REQUIRE(v.axis_map);
    for (int z = 0; z < nk; ++z)
      for (int y = 0; y < ni; ++y)
        for (int x = 0; x < nj; ++x) {
          INFO(x << "," << y << "," << z);
          REQUIRE(v.at(x, y, z) == asym(ni - 1 - y, nj - 1 - x, z));
        }
  };
  write_text(dir / "a.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 6 5 4\nspace: left-posterior-superior\n"
                             "space directions: (0,2,0) (1,0,0) (0,0,3)\nencoding: raw\ndata file: a.raw\n");
  check_lps(tvr::load_volume((dir / "a.nhdr").string(), {}));
  write_text(dir / "a.mhd", "ObjectType = Image\nNDims = 3\nDimSize = 6 5 4\nElementType = MET_UCHAR\n"
                            "ElementSpacing = 2 1 3\nTransformMatrix = 0 1 0 1 0 0 0 0 1\nAnatomicalOrientation = PLS\n"
                            "ElementDataFile = a.raw\n");
  check_lps(tvr::load_volume((dir / "a.mhd").string(), {}));

  // The same directions in RAS space: i -> anterior, j -> right; RAS+ x = +j, y = +i.
  write_text(dir / "r.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 6 5 4\nspace: RAS\n"
                             "space directions: (0,2,0) (1,0,0) (0,0,3)\nencoding: raw\ndata file: a.raw\n");
  const tvr::Volume r = tvr::load_volume((dir / "r.nhdr").string(), {});
  REQUIRE(r.dims == std::array<int, 3>{nj, ni, nk});
  CHECK(r.at(1, 2, 3) == asym(2, 1, 3));
  CHECK(r.at(4, 0, 1) == asym(0, 4, 1));

  // No anatomical space: the directions give the spacing only, the axes stay the file's.
  write_text(dir / "n.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 6 5 4\n"
                             "space directions: (0,2,0) (1,0,0) (0,0,3)\nencoding: raw\ndata file: a.raw\n");
  const tvr::Volume n = tvr::load_volume((dir / "n.nhdr").string(), {});
  CHECK(n.dims == std::array<int, 3>{ni, nj, nk});
  CHECK(n.spacing == std::array<double, 3>{2, 1, 3});
  CHECK_FALSE(n.axis_map);
  CHECK(n.at(1, 2, 3) == asym(1, 2, 3));

  // A degenerate orientation is an error naming the file.
  write_text(dir / "bad.mhd", "ObjectType = Image\nNDims = 3\nDimSize = 6 5 4\nElementType = MET_UCHAR\n"
                              "TransformMatrix = 1 0 0 1 0 0 0 0 1\nElementDataFile = a.raw\n");
  CHECK_THROWS_WITH(tvr::load_volume((dir / "bad.mhd").string(), {}), Catch::Contains("bad.mhd: the three index axes"));
  write_text(dir / "bad.mha", "ObjectType = Image\nNDims = 3\nDimSize = 6 5 4\nTransformMatrix = 1 0 0\n"
                              "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n");
  CHECK_THROWS_WITH(tvr::load_volume((dir / "bad.mha").string(), {}), Catch::Contains("expected 9 numbers"));
  fs::remove_all(dir);
}
