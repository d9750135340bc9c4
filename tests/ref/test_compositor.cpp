// Tests of tvr::Compositor (ref/README.md section 7) on hand-computed sequences.
#include <catch2/catch.hpp>

#include "tvr/compositor.h"

using namespace tvr;

namespace {
FrameConfig config(Mode mode) {
  FrameConfig cfg;
  cfg.mode = mode;
  cfg.lanes = 2;
  return cfg;
}
}  // namespace

TEST_CASE("compositor: firsthit takes the first voxel at or above the threshold", "[ref]") {
  FrameConfig cfg = config(Mode::FirstHit);
  cfg.threshold = 100;
  Compositor c(cfg);
  c.reset(2);
  const uint32_t seq[] = {10, 99, 100, 200};
  for (uint32_t s = 0; s < 4; ++s) c.sample(0, seq[s], s, 7 + s, 8, 30 - s);
  c.sample(1, 99, 0, 1, 1, 1);
  const BpPixel p = c.pixel(0);
  CHECK(c.done(0));
  CHECK_FALSE(c.done(1));
  CHECK_FALSE(c.all_done());
  CHECK(p.rgba == gray_rgba(100));
  CHECK(p.depth == 2);
  CHECK(p.hit_a == 9);
  CHECK(p.hit_b == 8);
  CHECK(p.hit_k == 28);
  const BpPixel miss = c.pixel(1);
  CHECK(miss.rgba == gray_rgba(0));
  CHECK(miss.depth == kNoDepth);
  CHECK_FALSE(miss.hit());
}

TEST_CASE("compositor: sub-voxel firsthit interpolates the threshold crossing", "[ref]") {
  FrameConfig cfg = config(Mode::FirstHit);
  cfg.lanes = 4;
  cfg.threshold = 100;
  cfg.subvoxel = true;
  Compositor c(cfg);
  c.reset(4);
  // Lane 0: 60 at s = 4, 160 at s = 5 (a and b step by +1, -1): the line crosses 100 at 0.4
  // of the step, 0.6 before the hit: back = floor(256 * 60 / 100) = 153.
  c.sample(0, 60, 4, 10, 20, 4);
  c.sample(0, 160, 5, 11, 19, 5);
  // Lane 1: the first sample hits (the ray enters there): the sample before reads 0,
  // back = floor(256 * 50 / 150) = 85.
  c.sample(1, 150, 7, 3, 3, 7);
  // Lane 2: a gap in s (no sample at s - 1) counts as 0 too; at s = 0 the depth stops at 0.
  c.sample(2, 20, 1, 5, 5, 1);
  c.sample(2, 255, 3, 5, 5, 3);
  c.sample(3, 200, 0, 0, 0, 0);
  const BpPixel p0 = c.pixel(0), p1 = c.pixel(1), p2 = c.pixel(2), p3 = c.pixel(3);
  CHECK(p0.depth == 5 * 256 - 153);
  CHECK(p0.step_a == 1);
  CHECK(p0.step_b == -1);
  CHECK(p0.hit_a == 11);
  CHECK(p0.rgba == gray_rgba(160));
  CHECK(p1.depth == 7 * 256 - 85);
  CHECK(p1.step_a == 0);
  CHECK(p1.step_b == 0);
  CHECK(p2.depth == 3 * 256 - (155 * 256) / 255);
  CHECK(p3.depth == 0);
  // A threshold of 0 hits the first sample exactly.
  cfg.threshold = 0;
  Compositor z(cfg);
  z.reset(1);
  z.sample(0, 0, 9, 0, 0, 9);
  CHECK(z.pixel(0).depth == 9 * 256);
}

TEST_CASE("compositor: average counts leaped steps as zeros and rounds the U8.8 mean", "[ref]") {
  Compositor c(config(Mode::Average));
  c.reset(2);
  c.sample(0, 10, 0, 0, 0, 0);
  c.sample(0, 20, 1, 0, 0, 0);
  c.leap(0, 2);
  c.sample(0, 31, 4, 0, 0, 0);
  // sum 61, count 5: mean88 = (61*256 + 2) / 5 = 3123, value = (3123 + 128) >> 8 = 12.
  const BpPixel p = c.pixel(0);
  CHECK(p.mean88 == 3123);
  CHECK(p.rgba == gray_rgba(12));
  CHECK(p.depth == kNoDepth);
  CHECK(c.pixel(1).mean88 == 0);  // no samples: 0
  // Full-scale: 256 samples of 255 give mean88 = 65280 and value 255.
  c.reset(1);
  for (uint32_t s = 0; s < 256; ++s) c.sample(0, 255, s, 0, 0, 0);
  CHECK(c.pixel(0).mean88 == 65280);
  CHECK(c.pixel(0).rgba == gray_rgba(255));
  CHECK(Compositor::mean88(1, 3) == 85);  // (256 + 1) / 3
}

TEST_CASE("compositor: mip keeps the first maximum and its position", "[ref]") {
  Compositor c(config(Mode::Mip));
  c.reset(2);
  const uint32_t seq[] = {5, 9, 9, 3};
  for (uint32_t s = 0; s < 4; ++s) c.sample(0, seq[s], s, s, 2 * s, 3 * s);
  const BpPixel p = c.pixel(0);
  CHECK(p.rgba == gray_rgba(9));
  CHECK(p.depth == 1);
  CHECK(p.hit_a == 1);
  CHECK(p.hit_b == 2);
  CHECK(p.hit_k == 3);
  c.sample(1, 0, 0, 0, 0, 0);  // zeros never raise the max
  CHECK(c.pixel(1).depth == kNoDepth);
  CHECK(c.pixel(1).rgba == gray_rgba(0));
}

TEST_CASE("compositor: minip is 0 for a ray that saw nothing, else its minimum", "[ref]") {
  Compositor c(config(Mode::MinIp));
  c.reset(2);
  c.leap(0, 5);  // only leaps: seen, min stays 255
  CHECK(c.pixel(0).rgba == gray_rgba(255));
  CHECK(c.pixel(0).depth == kNoDepth);
  CHECK(c.pixel(1).rgba == gray_rgba(0));  // nothing at all
  c.reset(1);
  const uint32_t seq[] = {40, 30, 30, 200};
  for (uint32_t s = 0; s < 4; ++s) c.sample(0, seq[s], s + 10, 1, 2, 3);
  CHECK(c.pixel(0).rgba == gray_rgba(30));
  CHECK(c.pixel(0).depth == 11);
  CHECK(c.done(1));  // dead lane
}

TEST_CASE("compositor: composite front to back, first alpha sets the depth, early termination", "[ref]") {
  FrameConfig cfg = config(Mode::Composite);
  cfg.tf[1] = pack_rgba(255, 128, 0, 128);
  cfg.tf[2] = pack_rgba(0, 0, 255, 255);
  cfg.tf[3] = pack_rgba(9, 9, 9, 0);
  Compositor c(cfg);
  c.reset(2);
  // Hand computed: w = 33024, 16383, 16129; C_r = 49407, C_g = 24896, C_b = 16129, A = 65536.
  c.sample(0, 3, 0, 0, 0, 0);  // alpha 0: no contribution, no depth
  c.sample(0, 1, 1, 4, 5, 6);
  c.sample(0, 1, 2, 0, 0, 0);
  CHECK_FALSE(c.done(0));
  c.sample(0, 2, 3, 0, 0, 0);
  const BpPixel p = c.pixel(0);
  CHECK(p.rgba == pack_rgba(192, 97, 63, 255));
  CHECK(p.depth == 1);
  CHECK(p.hit_a == 4);
  CHECK(p.hit_b == 5);
  CHECK(p.hit_k == 6);
  CHECK(c.done(0));  // A = 65536 >= 65536

  cfg.opacity_limit = 32768;
  Compositor e(cfg);
  e.reset(1);
  e.sample(0, 1, 0, 0, 0, 0);  // A = 33024 >= 32768: done
  CHECK(e.done(0));
  CHECK(e.all_done());
  e.sample(0, 2, 1, 0, 0, 0);  // ignored
  CHECK(e.pixel(0).rgba == pack_rgba(Compositor::to8(33024), Compositor::to8(16641), 0, Compositor::to8(33024)));
  CHECK(Compositor::to8(33024) == 128);
  CHECK(Compositor::q8(255) == 256);
  CHECK(Compositor::q8(127) == 127);
}
