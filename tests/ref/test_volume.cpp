// Tests of load_volume() (ref/src/io/volume_*.cpp): every reader on small files written here
// gives the same voxels, window/level, spacing, every error message, and the real volumes
// fetched by scripts/fetch-data.sh.
#include <zlib.h>

#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#include "tvr/error.h"
#include "tvr/volume.h"

namespace fs = std::filesystem;
using tvr::SampleType;
using tvr::VolumeOptions;

namespace {

// A fresh directory under the system temp dir, removed at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    static std::atomic<int> counter{0};
    path = fs::temp_directory_path() / ("tvr-test-volume-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

using Bytes = std::vector<uint8_t>;

void write_file(const std::string& path, const Bytes& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}
void write_file(const std::string& path, const std::string& text, const Bytes& bytes = {}) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

// zlib stream (gzip = false) or gzip stream (gzip = true) of `in`.
Bytes deflate_bytes(const Bytes& in, bool gzip) {
  z_stream zs{};
  REQUIRE(deflateInit2(&zs, 6, Z_DEFLATED, gzip ? 15 + 16 : 15, 8, Z_DEFAULT_STRATEGY) == Z_OK);
  Bytes out(deflateBound(&zs, uLong(in.size())) + 32);
  zs.next_in = const_cast<Bytes::value_type*>(in.data());
  zs.avail_in = uInt(in.size());
  zs.next_out = out.data();
  zs.avail_out = uInt(out.size());
  REQUIRE(deflate(&zs, Z_FINISH) == Z_STREAM_END);
  out.resize(zs.total_out);
  deflateEnd(&zs);
  return out;
}

// 5x4x3 voxels, x fastest, all different.
constexpr int kNx = 5, kNy = 4, kNz = 3, kN = kNx * kNy * kNz;
Bytes test_voxels() {
  Bytes v(kN);
  for (int i = 0; i < kN; ++i) v[i] = uint8_t((i * 37 + 11) % 256);
  return v;
}
// The same count of 16-bit samples, as little- or big-endian bytes.
std::vector<int32_t> test_samples16(bool is_signed) {
  std::vector<int32_t> s(kN);
  for (int i = 0; i < kN; ++i) s[i] = is_signed ? i * 97 - 2000 : i * 311 + 5;
  return s;
}
Bytes to_bytes16(const std::vector<int32_t>& s, bool big) {
  Bytes b;
  for (int32_t v : s) {
    uint16_t u = uint16_t(v);
    if (big) {
      b.push_back(uint8_t(u >> 8));
      b.push_back(uint8_t(u));
    } else {
      b.push_back(uint8_t(u));
      b.push_back(uint8_t(u >> 8));
    }
  }
  return b;
}

// A .den file as VolPack's write_den() makes it, in either byte order.
Bytes den_file(int nx, int ny, int nz, const Bytes& data, bool big, int32_t map_length = -1) {
  std::vector<int16_t> words = {1};
  for (int rep = 0; rep < 3; ++rep) {  // orig, extr, map: min[3], max[3], len[3]
    for (int i = 0; i < 3; ++i) words.push_back(0);
    for (int v : {nx - 1, ny - 1, nz - 1}) words.push_back(int16_t(v));
    for (int v : {nx, ny, nz}) words.push_back(int16_t(v));
  }
  words.push_back(0);  // map_warps
  Bytes b;
  for (int16_t w : words) {
    uint16_t u = uint16_t(w);
    if (big) { b.push_back(uint8_t(u >> 8)); b.push_back(uint8_t(u)); }
    else { b.push_back(uint8_t(u)); b.push_back(uint8_t(u >> 8)); }
  }
  uint32_t len = map_length < 0 ? uint32_t(nx * ny * nz) : uint32_t(map_length);
  for (int i = 0; i < 4; ++i) b.push_back(uint8_t(big ? len >> (24 - 8 * i) : len >> (8 * i)));
  b.insert(b.end(), data.begin(), data.end());
  return b;
}

std::string nrrd_header(const std::string& type, const std::string& encoding, const std::string& extra = "") {
  return "NRRD0004\n# a test volume\ntype: " + type + "\ndimension: 3\nsizes: 5 4 3\nencoding: " + encoding + "\n" + extra;
}

std::string error_of(const std::string& path, const VolumeOptions& o = {}) {
  try {
    tvr::load_volume(path, o);
  } catch (const tvr::Error& e) {
    return e.what();
  }
  return "(no error)";
}

VolumeOptions raw_options(int nx, int ny, int nz, SampleType t = SampleType::UInt8) {
  VolumeOptions o;
  o.dims = std::array<int, 3>{nx, ny, nz};
  o.type = t;
  return o;
}

const std::string kDataDir = TVR_DATA_DIR;

tvr::Volume load_real(const std::string& name) {
  const std::string path = kDataDir + "/" + name;
  if (!fs::exists(path)) FAIL(path << " is missing: run scripts/fetch-data.sh to fetch the real volumes");
  return tvr::load_volume(path, {});
}

double mean_box(const tvr::Volume& v, int x0, int x1, int y0, int y1, int z0, int z1) {
  double sum = 0;
  long n = 0;
  for (int z = z0; z < z1; ++z)
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x, ++n) sum += v.at(x, y, z);
  return sum / double(n);
}

}  // namespace

TEST_CASE("volume: raw uint8 by --dims and by NAME.XxYxZ naming", "[ref]") {
  TempDir d;
  const Bytes v = test_voxels();
  write_file(d.file("vol.bin"), v);
  write_file(d.file("vol.5x4x3"), v);
  tvr::Volume a = tvr::load_volume(d.file("vol.bin"), raw_options(5, 4, 3));
  tvr::Volume b = tvr::load_volume(d.file("vol.5x4x3"), {});
  CHECK(a.dims == std::array<int, 3>{5, 4, 3});
  CHECK(b.dims == std::array<int, 3>{5, 4, 3});
  CHECK(a.data == v);
  CHECK(b.data == v);
  CHECK(a.at(4, 3, 2) == v[4 + 5 * (3 + 4 * 2)]);
  CHECK(b.spacing == std::array<double, 3>{1, 1, 1});
  CHECK(b.name == d.file("vol.5x4x3"));
}

TEST_CASE("volume: raw 16-bit in both byte orders, by window/level", "[ref]") {
  TempDir d;
  for (bool is_signed : {false, true}) {
    for (bool big : {false, true}) {
      const auto s = test_samples16(is_signed);
      write_file(d.file("v16.raw"), to_bytes16(s, big));
      VolumeOptions o = raw_options(5, 4, 3, is_signed ? SampleType::Int16 : SampleType::UInt16);
      o.big_endian = big;
      o.window_level = std::array<double, 2>{4000, is_signed ? 0.0 : 9000.0};
      tvr::Volume vol = tvr::load_volume(d.file("v16.raw"), o);
      REQUIRE(vol.size() == size_t(kN));
      for (int i = 0; i < kN; ++i) CHECK(vol.data[i] == tvr::window_level_map(s[i], 4000, is_signed ? 0 : 9000));
      // Not all clamped: the window lands inside the data.
      CHECK(std::count_if(vol.data.begin(), vol.data.end(), [](uint8_t x) { return x > 0 && x < 255; }) > 5);
    }
  }
}

TEST_CASE("volume: window/level formula, presets and the automatic window", "[ref]") {
  // out = clamp(floor((v - (L - W/2)) * 255 / W + 1/2), 0, 255)
  CHECK(tvr::window_level_map(500, 2000, 500) == 128);  // 127.5 rounds up
  CHECK(tvr::window_level_map(-500, 2000, 500) == 0);
  CHECK(tvr::window_level_map(1500, 2000, 500) == 255);
  CHECK(tvr::window_level_map(-501, 2000, 500) == 0);
  CHECK(tvr::window_level_map(3000, 2000, 500) == 255);
  CHECK(tvr::window_level_map(0, 2000, 500) == 64);  // 500*255/2000 = 63.75
  CHECK(tvr::window_level_map(-600, 1500, -600) == 128);
  CHECK(tvr::window_level_map(10, 0, 10) == 255);  // W <= 0: a step at L
  CHECK(tvr::window_level_map(9, 0, 10) == 0);

  TempDir d;
  const auto s = test_samples16(true);  // -2000 .. 3723
  write_file(d.file("v.raw"), to_bytes16(s, false));
  struct Preset { const char* name; double w, l; };
  for (Preset p : {Preset{"ct-bone", 2000, 500}, Preset{"ct-soft", 400, 40}, Preset{"ct-lung", 1500, -600}}) {
    VolumeOptions o = raw_options(5, 4, 3, SampleType::Int16);
    o.preset = p.name;
    tvr::Volume vol = tvr::load_volume(d.file("v.raw"), o);
    for (int i = 0; i < kN; ++i) CHECK(vol.data[i] == tvr::window_level_map(s[i], p.w, p.l));
  }
  // Automatic (no window, or mr): lo = s[(n-1)/100], hi = s[(n-1)*99/100] of the sorted samples.
  std::vector<int32_t> sorted = s;
  std::sort(sorted.begin(), sorted.end());
  const double lo = sorted[(kN - 1) / 100], hi = sorted[(kN - 1) * 99 / 100];
  auto a = tvr::auto_window_level(s);
  CHECK(a[0] == hi - lo);
  CHECK(a[1] == (lo + hi) / 2);
  for (bool mr : {false, true}) {
    VolumeOptions o = raw_options(5, 4, 3, SampleType::Int16);
    if (mr) o.preset = "mr";
    tvr::Volume vol = tvr::load_volume(d.file("v.raw"), o);
    for (int i = 0; i < kN; ++i) CHECK(vol.data[i] == tvr::window_level_map(s[i], hi - lo, (lo + hi) / 2));
    CHECK(*std::min_element(vol.data.begin(), vol.data.end()) == 0);
    CHECK(*std::max_element(vol.data.begin(), vol.data.end()) == 255);
  }
  // Percentiles ignore outliers: 1000 samples 0..999 plus one huge value.
  std::vector<int32_t> many(1000);
  std::iota(many.begin(), many.end(), 0);
  many.push_back(60000);
  auto b = tvr::auto_window_level(many);
  CHECK(b[0] == 990 - 10);  // lo = s[10], hi = s[990]
  CHECK(b[1] == 500);
  // A constant volume still gets a window > 0.
  CHECK(tvr::auto_window_level(std::vector<int32_t>(50, 7))[0] == 1);
  // 8-bit data is kept as it is without a window, mapped with one.
  write_file(d.file("v8.5x4x3"), test_voxels());
  CHECK(tvr::load_volume(d.file("v8.5x4x3"), {}).data == test_voxels());
  VolumeOptions w8;
  w8.window_level = std::array<double, 2>{128, 64};
  tvr::Volume v8 = tvr::load_volume(d.file("v8.5x4x3"), w8);
  for (int i = 0; i < kN; ++i) CHECK(v8.data[i] == tvr::window_level_map(test_voxels()[i], 128, 64));
}

TEST_CASE("volume: nrrd attached and detached, raw and gzip, give identical voxels", "[ref]") {
  TempDir d;
  const Bytes v = test_voxels();
  write_file(d.file("a_raw.nrrd"), nrrd_header("uchar", "raw", "spacings: 1 2 3\n") + "\n", v);
  write_file(d.file("a_gz.nrrd"), nrrd_header("unsigned char", "gzip", "spacings: 1 2 3\n") + "\n", deflate_bytes(v, true));
  write_file(d.file("d_raw.bin"), v);
  write_file(d.file("d_raw.nhdr"), nrrd_header("uint8", "raw", "space directions: (1,0,0) (0,2,0) (0,0,3)\ndata file: d_raw.bin\n"));
  write_file(d.file("d_gz.raw.gz"), deflate_bytes(v, true));
  write_file(d.file("d_gz.nhdr"), nrrd_header("uint8_t", "gz", "spacings: 1 2 3\ndatafile: d_gz.raw.gz\n"));
  Bytes skipped = {9, 9, 9, 9};
  skipped.insert(skipped.end(), v.begin(), v.end());
  write_file(d.file("d_gzskip.gz"), deflate_bytes(skipped, true));
  write_file(d.file("d_gzskip.nhdr"), nrrd_header("uchar", "gzip", "spacings: 1 2 3\nbyte skip: 4\ndata file: d_gzskip.gz\n"));
  for (const char* name : {"a_raw.nrrd", "a_gz.nrrd", "d_raw.nhdr", "d_gz.nhdr", "d_gzskip.nhdr"}) {
    INFO(name);
    tvr::Volume vol = tvr::load_volume(d.file(name), {});
    CHECK(vol.dims == std::array<int, 3>{5, 4, 3});
    CHECK(vol.data == v);
    CHECK(vol.spacing[0] == Approx(1));
    CHECK(vol.spacing[1] == Approx(2));
    CHECK(vol.spacing[2] == Approx(3));
  }
  // --spacing overrides the header.
  VolumeOptions o;
  o.spacing = std::array<double, 3>{0.5, 0.5, 0.7};
  CHECK(tvr::load_volume(d.file("a_raw.nrrd"), o).spacing == std::array<double, 3>{0.5, 0.5, 0.7});
  // 16-bit types in both byte orders, line and byte skip, key/value pairs, CRLF line ends.
  const auto s = test_samples16(true);
  write_file(d.file("s16.nrrd"), "NRRD0005\r\ntype: short\r\ndimension: 3\r\nsizes: 5 4 3\r\nendian: big\r\nencoding: raw\r\n"
                                 "key:=value\r\n\r\n", to_bytes16(s, true));
  write_file(d.file("s16_skip.bin"), std::string("junk line\nmore\n") + "XYZ", to_bytes16(s, false));
  write_file(d.file("s16_skip.nhdr"), "NRRD0004\ntype: int16\ndimension: 3\nsizes: 5 4 3\nendian: little\nencoding: raw\n"
                                      "line skip: 2\nbyte skip: 3\ndata file: s16_skip.bin\n");
  write_file(d.file("s16_end.bin"), std::string(17, '\xAB'), to_bytes16(s, false));  // data at the end
  write_file(d.file("s16_end.nhdr"), "NRRD0004\ntype: signed short\ndimension: 3\nsizes: 5 4 3\nencoding: raw\n"
                                     "byte skip: -1\ndata file: s16_end.bin\n");
  VolumeOptions wl;
  wl.window_level = std::array<double, 2>{3000, 500};
  for (const char* name : {"s16.nrrd", "s16_skip.nhdr", "s16_end.nhdr"}) {
    INFO(name);
    tvr::Volume vol = tvr::load_volume(d.file(name), wl);
    REQUIRE(vol.size() == size_t(kN));
    for (int i = 0; i < kN; ++i) CHECK(vol.data[i] == tvr::window_level_map(s[i], 3000, 500));
  }
  const auto u = test_samples16(false);
  write_file(d.file("u16.nrrd"), nrrd_header("ushort", "gzip", "endian: little\n") + "\n",
             deflate_bytes(to_bytes16(u, false), true));
  tvr::Volume vu = tvr::load_volume(d.file("u16.nrrd"), wl);
  for (int i = 0; i < kN; ++i) CHECK(vu.data[i] == tvr::window_level_map(u[i], 3000, 500));
}

TEST_CASE("volume: metaimage mhd and mha, raw and compressed, give identical voxels", "[ref]") {
  TempDir d;
  const Bytes v = test_voxels();
  const std::string head = "ObjectType = Image\nNDims = 3\nDimSize = 5 4 3\nElementSpacing = 0.5 0.5 2\nElementType = MET_UCHAR\n";
  write_file(d.file("local.mha"), head + "ElementDataFile = LOCAL\n", v);
  write_file(d.file("local_z.mha"), head + "CompressedData = True\nCompressedDataSize = " +
                                        std::to_string(deflate_bytes(v, false).size()) + "\nElementDataFile = LOCAL\n",
             deflate_bytes(v, false));
  write_file(d.file("det.raw"), v);
  write_file(d.file("det.mhd"), head + "ElementDataFile = det.raw\n");
  write_file(d.file("det_z.zraw"), deflate_bytes(v, false));
  write_file(d.file("det_z.mhd"), head + "CompressedData = True\nElementDataFile = det_z.zraw\n");
  for (const char* name : {"local.mha", "local_z.mha", "det.mhd", "det_z.mhd"}) {
    INFO(name);
    tvr::Volume vol = tvr::load_volume(d.file(name), {});
    CHECK(vol.dims == std::array<int, 3>{5, 4, 3});
    CHECK(vol.data == v);
    CHECK(vol.spacing == std::array<double, 3>{0.5, 0.5, 2});
  }
  // MET_SHORT big-endian and MET_USHORT, with a header to skip in the data file.
  const auto s = test_samples16(true);
  write_file(d.file("s.mha"), "NDims = 3\nDimSize = 5 4 3\nElementType = MET_SHORT\nBinaryDataByteOrderMSB = True\n"
                              "ElementDataFile = LOCAL\n", to_bytes16(s, true));
  const auto u = test_samples16(false);
  write_file(d.file("u.raw"), std::string(10, '\0'), to_bytes16(u, false));
  write_file(d.file("u.mhd"), "NDims = 3\nDimSize = 5 4 3\nElementType = MET_USHORT\nHeaderSize = 10\nElementDataFile = u.raw\n");
  VolumeOptions wl;
  wl.window_level = std::array<double, 2>{5000, 4000};
  tvr::Volume vs = tvr::load_volume(d.file("s.mha"), wl), vu = tvr::load_volume(d.file("u.mhd"), wl);
  for (int i = 0; i < kN; ++i) {
    CHECK(vs.data[i] == tvr::window_level_map(s[i], 5000, 4000));
    CHECK(vu.data[i] == tvr::window_level_map(u[i], 5000, 4000));
  }
}

TEST_CASE("volume: VolPack .den in both byte orders", "[ref]") {
  TempDir d;
  const Bytes v = test_voxels();
  write_file(d.file("le.den"), den_file(5, 4, 3, v, false));
  write_file(d.file("be.den"), den_file(5, 4, 3, v, true));
  for (const char* name : {"le.den", "be.den"}) {
    INFO(name);
    tvr::Volume vol = tvr::load_volume(d.file(name), {});
    CHECK(vol.dims == std::array<int, 3>{5, 4, 3});
    CHECK(vol.data == v);
  }
}

TEST_CASE("volume: every bad input is a tvr::Error naming the file and the problem", "[ref]") {
  TempDir d;
  const Bytes v = test_voxels();
  using Catch::Matchers::Contains;

  SECTION("missing file") {
    CHECK_THAT(error_of(d.file("nope.nrrd")), Contains(d.file("nope.nrrd")) && Contains("no such file"));
    CHECK_THAT(error_of(d.file("nope.bin"), raw_options(5, 4, 3)), Contains("no such file"));
  }
  SECTION("unknown extension without --dims") {
    write_file(d.file("vol.bin"), v);
    CHECK_THAT(error_of(d.file("vol.bin")), Contains(d.file("vol.bin")) && Contains("unknown format '.bin'") && Contains("--dims"));
  }
  SECTION("malformed header lines") {
    write_file(d.file("m.nrrd"), "NRRD0004\ntype: uchar\nthis is not a field\n\n", v);
    CHECK_THAT(error_of(d.file("m.nrrd")), Contains(d.file("m.nrrd") + ": line 3: malformed header line 'this is not a field'"));
    write_file(d.file("m.mha"), "NDims = 3\nDimSize 5 4 3\nElementDataFile = LOCAL\n", v);
    CHECK_THAT(error_of(d.file("m.mha")), Contains(d.file("m.mha") + ": line 2: malformed header line"));
    write_file(d.file("bad.nrrd"), "P5\n5 4\n255\n", v);
    CHECK_THAT(error_of(d.file("bad.nrrd")), Contains("not a NRRD file"));
    write_file(d.file("num.nrrd"), "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 5 four 3\nencoding: raw\n\n", v);
    CHECK_THAT(error_of(d.file("num.nrrd")), Contains("line 4: sizes: bad integer 'four'"));
    write_file(d.file("nosize.nrrd"), "NRRD0004\ntype: uchar\ndimension: 3\nencoding: raw\n\n", v);
    CHECK_THAT(error_of(d.file("nosize.nrrd")), Contains("missing field 'sizes'"));
    write_file(d.file("nofile.mhd"), "NDims = 3\nDimSize = 5 4 3\nElementType = MET_UCHAR\n");
    CHECK_THAT(error_of(d.file("nofile.mhd")), Contains("missing field 'ElementDataFile'"));
  }
  SECTION("unknown type or encoding") {
    write_file(d.file("t.nrrd"), nrrd_header("float", "raw") + "\n", v);
    CHECK_THAT(error_of(d.file("t.nrrd")), Contains(d.file("t.nrrd")) && Contains("unknown type 'float'"));
    write_file(d.file("e.nrrd"), nrrd_header("uchar", "bzip2") + "\n", v);
    CHECK_THAT(error_of(d.file("e.nrrd")), Contains("unknown encoding 'bzip2'"));
    write_file(d.file("t.mha"), "NDims = 3\nDimSize = 5 4 3\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n", v);
    CHECK_THAT(error_of(d.file("t.mha")), Contains("unknown element type 'MET_FLOAT'"));
    VolumeOptions o = raw_options(5, 4, 3, SampleType::Int16);
    o.preset = "ct-brain";
    write_file(d.file("v.raw"), Bytes(2 * kN, 0));
    CHECK_THAT(error_of(d.file("v.raw"), o), Contains("unknown window/level preset 'ct-brain'"));
  }
  SECTION("truncated data says how many bytes were expected and found") {
    Bytes short_v(v.begin(), v.end() - 7);
    write_file(d.file("short.nrrd"), nrrd_header("uchar", "raw") + "\n", short_v);
    CHECK_THAT(error_of(d.file("short.nrrd")), Contains("truncated data: expected 60 bytes, got 53 bytes"));
    write_file(d.file("short.bin"), short_v);
    CHECK_THAT(error_of(d.file("short.bin"), raw_options(5, 4, 3)), Contains(d.file("short.bin") + ": truncated data: expected 60 bytes, got 53 bytes"));
    write_file(d.file("short16.raw"), Bytes(2 * kN - 1, 0));
    CHECK_THAT(error_of(d.file("short16.raw"), raw_options(5, 4, 3, SampleType::UInt16)), Contains("expected 120 bytes, got 119 bytes"));
    write_file(d.file("short.mha"), "NDims = 3\nDimSize = 5 4 3\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n", short_v);
    CHECK_THAT(error_of(d.file("short.mha")), Contains("truncated data: expected 60 bytes, got 53 bytes"));
    write_file(d.file("short.den"), den_file(5, 4, 3, short_v, false));
    CHECK_THAT(error_of(d.file("short.den")), Contains("truncated data: expected 60 bytes, got 53 bytes"));
    write_file(d.file("shortz.nrrd"), nrrd_header("uchar", "gzip") + "\n", deflate_bytes(short_v, true));
    CHECK_THAT(error_of(d.file("shortz.nrrd")), Contains("expected 60 bytes after decompression, got 53 bytes"));
    Bytes cut = deflate_bytes(v, true);
    cut.resize(cut.size() / 2);
    write_file(d.file("cut.nrrd"), nrrd_header("uchar", "gzip") + "\n", cut);
    CHECK_THAT(error_of(d.file("cut.nrrd")), Contains("truncated gzip/zlib stream"));
    write_file(d.file("hdr.den"), Bytes(40, 0));
    CHECK_THAT(error_of(d.file("hdr.den")), Contains("truncated header"));
  }
  SECTION("data larger than dims") {
    Bytes big_v = v;
    big_v.push_back(1);
    write_file(d.file("big.nrrd"), nrrd_header("uchar", "raw") + "\n", big_v);
    CHECK_THAT(error_of(d.file("big.nrrd")), Contains("data larger than dims: expected 60 bytes, got 61 bytes"));
    write_file(d.file("big.5x4x3"), big_v);
    CHECK_THAT(error_of(d.file("big.5x4x3")), Contains("data larger than dims: expected 60 bytes, got 61 bytes"));
    write_file(d.file("bigz.mha"), "NDims = 3\nDimSize = 5 4 3\nElementType = MET_UCHAR\nCompressedData = True\nElementDataFile = LOCAL\n",
               deflate_bytes(big_v, false));
    CHECK_THAT(error_of(d.file("bigz.mha")), Contains("data larger than dims: expected 60 bytes after decompression, the stream holds more"));
    write_file(d.file("big.den"), den_file(5, 4, 3, big_v, false));
    CHECK_THAT(error_of(d.file("big.den")), Contains("data larger than dims"));
  }
  SECTION("a compressed payload is inflated no further than the header promised") {
    // 64 MiB of zeros (64 KiB compressed) behind a 5x4x3 header: refused after 61 bytes.
    const Bytes bomb = deflate_bytes(Bytes(64u << 20, 0), true);
    write_file(d.file("bomb.nrrd"), nrrd_header("uchar", "gzip") + "\n", bomb);
    CHECK_THAT(error_of(d.file("bomb.nrrd")), Contains("expected 60 bytes after decompression, the stream holds more"));
    write_file(d.file("bomb.mha"), "NDims = 3\nDimSize = 5 4 3\nElementType = MET_UCHAR\nCompressedData = True\nElementDataFile = LOCAL\n",
               deflate_bytes(Bytes(64u << 20, 0), false));
    CHECK_THAT(error_of(d.file("bomb.mha")), Contains("the stream holds more"));
  }
  SECTION("a FIFO or a device is not a volume: refused before it is opened or read") {
    REQUIRE(::mkfifo(d.file("fifo.5x4x3").c_str(), 0600) == 0);
    CHECK_THAT(error_of(d.file("fifo.5x4x3")), Contains("is not a regular file"));
    CHECK_THAT(error_of("/dev/zero", raw_options(5, 4, 3)), Contains("/dev/zero: is not a regular file"));
    write_file(d.file("fifo.nhdr"), nrrd_header("uchar", "raw", "data file: fifo.5x4x3\n"));
    CHECK_THAT(error_of(d.file("fifo.nhdr")), Contains("data file") && Contains("is not a regular file"));
  }
  SECTION("dims zero or above 256 per axis, checked before allocating") {
    write_file(d.file("zero.nrrd"), "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 5 0 3\nencoding: raw\n\n", v);
    CHECK_THAT(error_of(d.file("zero.nrrd")), Contains("axis y is 0, must be at least 1"));
    // A header asking for 2^60 voxels must not allocate them.
    write_file(d.file("huge.nrrd"), "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1073741824 1073741824 1\nencoding: raw\n\n", v);
    CHECK_THAT(error_of(d.file("huge.nrrd")), Contains("the core addresses at most 256 voxels per axis"));
    write_file(d.file("w.mha"), "NDims = 3\nDimSize = 257 4 3\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n", v);
    CHECK_THAT(error_of(d.file("w.mha")), Contains("axis x is 257, the core addresses at most 256 voxels per axis"));
    write_file(d.file("v.bin"), v);
    CHECK_THAT(error_of(d.file("v.bin"), raw_options(5, 4, 300)), Contains("axis z is 300"));
    write_file(d.file("v.300x1x1"), v);
    CHECK_THAT(error_of(d.file("v.300x1x1")), Contains("the core addresses at most 256 voxels per axis"));
    write_file(d.file("neg.den"), den_file(-5, 4, 3, v, false, 60));
    CHECK_THAT(error_of(d.file("neg.den")), Contains("axis x is -5"));
    write_file(d.file("dim4.nrrd"), "NRRD0004\ntype: uchar\ndimension: 4\nsizes: 5 4 3 1\nencoding: raw\n\n", v);
    CHECK_THAT(error_of(d.file("dim4.nrrd")), Contains("only 3-D volumes are read"));
  }
  SECTION("bad gzip stream") {
    Bytes junk(100);
    for (size_t i = 0; i < junk.size(); ++i) junk[i] = uint8_t(i * 13 + 7);
    write_file(d.file("junk.nrrd"), nrrd_header("uchar", "gzip") + "\n", junk);
    CHECK_THAT(error_of(d.file("junk.nrrd")), Contains(d.file("junk.nrrd")) && Contains("bad gzip/zlib stream"));
    write_file(d.file("junk.mha"), "NDims = 3\nDimSize = 5 4 3\nElementType = MET_UCHAR\nCompressedData = True\nElementDataFile = LOCAL\n", junk);
    CHECK_THAT(error_of(d.file("junk.mha")), Contains("bad gzip/zlib stream"));
  }
  SECTION("detached header whose data file is missing") {
    write_file(d.file("lost.nhdr"), nrrd_header("uchar", "raw", "data file: lost.raw\n"));
    CHECK_THAT(error_of(d.file("lost.nhdr")), Contains(d.file("lost.nhdr") + ": data file '" + d.file("lost.raw") + "' is missing"));
    write_file(d.file("nodata.nhdr"), nrrd_header("uchar", "raw"));
    CHECK_THAT(error_of(d.file("nodata.nhdr")), Contains("needs a 'data file' field"));
    write_file(d.file("lost.mhd"), "NDims = 3\nDimSize = 5 4 3\nElementType = MET_UCHAR\nElementDataFile = lost.raw\n");
    CHECK_THAT(error_of(d.file("lost.mhd")), Contains("data file '" + d.file("lost.raw") + "' is missing"));
  }
  SECTION("den magic and inconsistent header") {
    Bytes bad = den_file(5, 4, 3, v, false);
    bad[0] = 0x37;
    bad[1] = 0x7a;
    write_file(d.file("bad.den"), bad);
    CHECK_THAT(error_of(d.file("bad.den")), Contains("not a VolPack .den file (magic bytes 37 7a"));
    write_file(d.file("inc.den"), den_file(5, 4, 3, v, false, 61));
    CHECK_THAT(error_of(d.file("inc.den")), Contains("inconsistent .den header: map_length 61"));
  }
  SECTION("bad spacing and window") {
    write_file(d.file("sp.nrrd"), nrrd_header("uchar", "raw", "spacings: 1 0 1\n") + "\n", v);
    CHECK_THAT(error_of(d.file("sp.nrrd")), Contains("spacing must be a finite number > 0"));
    write_file(d.file("ok.5x4x3"), v);
    VolumeOptions o;
    o.spacing = std::array<double, 3>{1, -1, 1};
    CHECK_THAT(error_of(d.file("ok.5x4x3"), o), Contains("--spacing"));
    VolumeOptions w;
    w.window_level = std::array<double, 2>{0, 10};
    CHECK_THAT(error_of(d.file("ok.5x4x3"), w), Contains("the window must be a finite number > 0"));
  }
}

TEST_CASE("volume: the real engine CT, MRI head and brainsmall.den", "[ref][slow]") {
  SECTION("engine.256x256x110") {
    tvr::Volume v = load_real("engine.256x256x110");
    CHECK(v.dims == std::array<int, 3>{256, 256, 110});
    // An industrial CT: mostly air, a solid part in the middle.
    const double border = mean_box(v, 0, 8, 0, 256, 0, 110), centre = mean_box(v, 96, 160, 96, 160, 40, 70);
    CHECK(border < 20);
    CHECK(centre > 60);
    const size_t solid = size_t(std::count_if(v.data.begin(), v.data.end(), [](uint8_t x) { return x >= 60; }));
    CHECK(solid > v.size() / 20);
    CHECK(solid < v.size() / 2);
  }
  SECTION("brain.256x256x109") {
    tvr::Volume v = load_real("brain.256x256x109");
    CHECK(v.dims == std::array<int, 3>{256, 256, 109});
    CHECK(mean_box(v, 0, 256, 0, 6, 0, 109) < 15);         // air around the head
    CHECK(mean_box(v, 96, 160, 96, 160, 40, 70) > 40);     // tissue inside
  }
  SECTION("brainsmall.den: 128x128x84, a head like brain.256x256x109") {
    tvr::Volume s = load_real("brainsmall.den");
    REQUIRE(s.dims == std::array<int, 3>{128, 128, 84});
    CHECK(mean_box(s, 0, 128, 0, 3, 0, 84) < 15);
    CHECK(mean_box(s, 48, 80, 48, 80, 20, 60) > 40);
    // It is the same MRI scaled down (its header's orig_len is 256x256x109): compare each voxel
    // with the big volume at the same relative place.
    tvr::Volume b = load_real("brain.256x256x109");
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    long n = 0;
    for (int z = 0; z < 84; ++z)
      for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x, ++n) {
          const double p = s.at(x, y, z);
          const double q = b.at(2 * x, 2 * y, std::min(108, int(std::lround(z * 108.0 / 83.0))));
          sx += p; sy += q; sxx += p * p; syy += q * q; sxy += p * q;
        }
    const double corr = (n * sxy - sx * sy) / std::sqrt((n * sxx - sx * sx) * (n * syy - sy * sy));
    CHECK(corr > 0.9);  // measured: 0.977
  }
}

TEST_CASE("volume: downsample averages blocks, the last ones partial, and scales the spacing", "[ref]") {
  tvr::Volume v;
  v.name = "ramp";
  v.dims = {3, 3, 3};
  v.spacing = {1.0, 2.0, 0.5};
  v.data.resize(27);
  for (int i = 0; i < 27; ++i) v.data[size_t(i)] = uint8_t(i * 9);  // (x, y, z) -> 9 (x + 3y + 9z)
  const tvr::Volume d = tvr::downsample(v, 2);
  CHECK(d.dims == std::array<int, 3>{2, 2, 2});
  CHECK(d.spacing == std::array<double, 3>{2.0, 4.0, 1.0});
  // Block (0,0,0): x, y, z in {0, 1}: mean of 9 (x + 3y + 9z) = 9 * 6.5 = 58.5 -> (468 + 4) / 8 = 59.
  CHECK(d.at(0, 0, 0) == 59);
  // Block (1,1,1) is the single voxel (2,2,2).
  CHECK(d.at(1, 1, 1) == v.at(2, 2, 2));
  // Block (1,0,0): x = 2, y, z in {0, 1}: 9 (2 + 3y + 9z), mean 9 * 8 = 72.
  CHECK(d.at(1, 0, 0) == 72);
  CHECK(tvr::downsample(v, 1).data == v.data);
  CHECK_THROWS_WITH(tvr::downsample(v, 0), Catch::Contains("ramp") && Catch::Contains("below 1"));
  // Through load_volume, as --downsample gives it.
  tvr::VolumeOptions opt;
  opt.phantom = true;
  opt.downsample = 4;
  const tvr::Volume s = tvr::load_volume("sphere:32", opt);
  CHECK(s.dims == std::array<int, 3>{8, 8, 8});
  CHECK(s.data == tvr::downsample(tvr::make_phantom("sphere:32"), 4).data);
}
