// Tests of image_io (ref/src/io/image_io.cpp): exact round trips of every image kind through PNG
// (and TIFF), 16-bit planes, errors, and that no temporary file is left behind.
#include <catch2/catch.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <functional>
#include <unistd.h>

#include "tvr/error.h"
#include "tvr/image_io.h"

namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    static std::atomic<int> counter{0};
    path = fs::temp_directory_path() / ("tvr-test-image-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
  size_t entries() const { return size_t(std::distance(fs::directory_iterator(path), fs::directory_iterator())); }
};

// 7x5 pixels, all channels different, some transparent, some without depth.
tvr::Image test_image() {
  tvr::Image img;
  img.w = 7;
  img.h = 5;
  for (int i = 0; i < img.w * img.h; ++i) {
    img.rgba.push_back(tvr::pack_rgba(uint32_t(i * 7) & 255, uint32_t(255 - i * 3) & 255, uint32_t(i * 29) & 255,
                                      i % 4 == 0 ? 0 : uint32_t(100 + i)));
    img.depth.push_back(i % 5 == 0 ? tvr::kNoDepth : uint16_t(i * 1000 + 3));
  }
  return img;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const tvr::Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("image_io: every kind round-trips exactly through PNG", "[ref]") {
  TempDir d;
  const tvr::Image img = test_image();
  const size_t n = img.rgba.size();

  tvr::write_image(d.file("rgba.png"), img, tvr::ImageKind::Rgba8);
  tvr::Image a = tvr::read_image(d.file("rgba.png"));
  CHECK(a.w == 7);
  CHECK(a.h == 5);
  CHECK(a.rgba == img.rgba);
  CHECK(a.depth == std::vector<uint16_t>(n, tvr::kNoDepth));

  tvr::write_image(d.file("rgb.png"), img, tvr::ImageKind::Rgb8);
  tvr::Image b = tvr::read_image(d.file("rgb.png"));
  for (size_t i = 0; i < n; ++i) CHECK(b.rgba[i] == ((img.rgba[i] & 0xFFFFFFu) | 0xFF000000u));

  tvr::write_image(d.file("gray.png"), img, tvr::ImageKind::Gray8);
  tvr::Image g = tvr::read_image(d.file("gray.png"));
  for (size_t i = 0; i < n; ++i) CHECK(g.rgba[i] == tvr::gray_rgba(img.rgba[i] & 0xFF));

  tvr::write_image(d.file("depth.png"), img, tvr::ImageKind::Depth16);
  tvr::Gray16Image z = tvr::read_gray16(d.file("depth.png"));
  CHECK(z.w == 7);
  CHECK(z.h == 5);
  CHECK(z.px == img.depth);  // kNoDepth = 65535 kept

  std::vector<uint16_t> plane(12 * 3);
  for (size_t i = 0; i < plane.size(); ++i) plane[i] = uint16_t(i * 1800 + 1);
  tvr::write_gray16(d.file("plane.png"), 12, 3, plane);
  CHECK(tvr::read_gray16(d.file("plane.png")).px == plane);

  // Only the five images: no temporary file left.
  CHECK(d.entries() == 5);
}

TEST_CASE("image_io: the format follows the extension", "[ref]") {
  TempDir d;
  const tvr::Image img = test_image();
  tvr::write_image(d.file("rgba.tif"), img, tvr::ImageKind::Rgba8);
  CHECK(tvr::read_image(d.file("rgba.tif")).rgba == img.rgba);
  tvr::write_image(d.file("depth.tif"), img, tvr::ImageKind::Depth16);
  CHECK(tvr::read_gray16(d.file("depth.tif")).px == img.depth);
  tvr::write_image(d.file("gray.pgm"), img, tvr::ImageKind::Gray8);
  CHECK(tvr::read_image(d.file("gray.pgm")).rgba[3] == tvr::gray_rgba(img.rgba[3] & 0xFF));
  // Overwriting an existing file replaces it.
  tvr::Image other = img;
  other.rgba.assign(other.rgba.size(), tvr::pack_rgba(1, 2, 3, 4));
  tvr::write_image(d.file("rgba.tif"), other, tvr::ImageKind::Rgba8);
  CHECK(tvr::read_image(d.file("rgba.tif")).rgba == other.rgba);
  CHECK(d.entries() == 3);
}

TEST_CASE("image_io: bad paths and images are a tvr::Error, leaving no file", "[ref]") {
  TempDir d;
  const tvr::Image img = test_image();
  using Catch::Matchers::Contains;
  CHECK_THAT(error_of([&] { tvr::write_image(d.file("x.nosuchformat"), img, tvr::ImageKind::Rgb8); }),
             Contains(d.file("x.nosuchformat")) && Contains("unknown image format '.nosuchformat'"));
  CHECK_THAT(error_of([&] { tvr::write_image(d.file("noext"), img, tvr::ImageKind::Rgb8); }), Contains("no file extension"));
  const std::string unwritable = d.file("no/such/dir/out.png");
  CHECK_THAT(error_of([&] { tvr::write_image(unwritable, img, tvr::ImageKind::Rgb8); }),
             Contains(unwritable + ": cannot write"));
  tvr::Image bad = img;
  bad.rgba.pop_back();
  CHECK_THAT(error_of([&] { tvr::write_image(d.file("bad.png"), bad, tvr::ImageKind::Rgba8); }),
             Contains("the image is 7x5 but its rgba plane has 34 pixels"));
  bad = img;
  bad.depth.clear();
  CHECK_THAT(error_of([&] { tvr::write_image(d.file("bad.png"), bad, tvr::ImageKind::Depth16); }),
             Contains("depth plane has 0 pixels"));
  CHECK_THAT(error_of([&] { tvr::write_image(d.file("empty.png"), tvr::Image{}, tvr::ImageKind::Gray8); }),
             Contains("cannot write an empty image"));
  CHECK_THAT(error_of([&] { tvr::write_gray16(d.file("g.png"), 4, 4, std::vector<uint16_t>(15)); }),
             Contains("a 4x4 image needs 16 pixels, got 15"));
  CHECK(d.entries() == 0);

  CHECK_THAT(error_of([&] { tvr::read_image(d.file("missing.png")); }), Contains("no such file"));
  {
    std::ofstream junk(d.file("junk.png"));
    junk << "not an image";
  }
  CHECK_THAT(error_of([&] { tvr::read_image(d.file("junk.png")); }), Contains(d.file("junk.png") + ": cannot read as an image"));
  tvr::write_image(d.file("rgb.png"), img, tvr::ImageKind::Rgb8);
  CHECK_THAT(error_of([&] { tvr::read_gray16(d.file("rgb.png")); }), Contains("expected a 1-channel image, it has 3 channels"));
}
