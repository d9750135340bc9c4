// Tests of the dispatch, traversal and memory stages: RayDispatch, LeapTraverser (interval,
// walk, leaping), BrickScan and AddrUnit (ref/README.md sections 3 to 6).
#include <catch2/catch.hpp>

#include <set>

#include "test_volumes.h"
#include "tvr/addr_unit.h"
#include "tvr/leap_traverser.h"
#include "tvr/ray_dispatch.h"
#include "tvr/renderer.h"
#include "tvr/template_gen.h"

using namespace tvr;

namespace {

const glm::dvec3 kViews[] = {
    {0, 0, 1},   {0, 0, -1},  {1, 0, 0},     {-1, 0, 0},       {0, 1, 0},          {0, -1, 0},
    {1, 1, 1},   {-1, 2, 3},  {0.3, -1, 0.2}, {-2, -0.5, 0.7}, {0.71, 0.7, -0.05}, {1, -1, -1},
};

}  // namespace

TEST_CASE("traverser: leaping off, every voxel is visited exactly once", "[ref]") {
  const Volume vol = tvr_test::blob_volume(19, 13, 22);
  for (const glm::dvec3& d : kViews) {
    for (uint32_t lanes : {1u, 4u, 8u}) {
      for (auto method : {TemplateMethod::Calculus, TemplateMethod::Projections}) {
        RenderOptions o;
        o.mode = Mode::Average;  // never done: every ray walks its whole length
        o.leap = false;
        o.lanes = lanes;
        o.template_method = method;
        const FrameConfig cfg = make_frame_config(vol, tvr_test::view_along(d.x, d.y, d.z), o);
        std::vector<uint32_t> visits;
        FrameStats st;
        render_base_plane(cfg, vol, 1, st, FrameDebug{&visits});
        INFO("view " << d.x << "," << d.y << "," << d.z << " P " << lanes);
        REQUIRE(visits.size() == vol.size());
        size_t bad = 0;
        for (uint32_t v : visits) bad += v != 1;
        CHECK(bad == 0);
        CHECK(st.samples == vol.size());
        CHECK(st.leaps == 0);
        CHECK(st.bundles == uint64_t(cfg.bp_h) * ((cfg.bp_w + lanes - 1) / lanes));
      }
    }
  }
}

TEST_CASE("traverser: the bundle interval is where some lane meets the volume", "[ref]") {
  const Volume vol = tvr_test::blob_volume(17, 11, 23);
  for (const glm::dvec3& d : kViews) {
    RenderOptions o;
    o.lanes = 4;
    const FrameConfig cfg = make_frame_config(vol, tvr_test::view_along(d.x, d.y, d.z), o);
    const TemplateGen tg(cfg);
    const BrickMap bm = BrickScan::run(vol);
    LeapTraverser trav(cfg, tg, bm);
    RayDispatch disp(cfg);
    const int na = int(cfg.dims[(cfg.k_axis + 1) % 3]), nb = int(cfg.dims[(cfg.k_axis + 2) % 3]);
    Bundle bd;
    while (disp.next(bd)) {
      uint32_t first = uint32_t(tg.nk()), last = 0;
      for (int s = 0; s < tg.nk(); ++s) {
        const int b = bd.j + tg.tpl_b()[size_t(s)];
        bool any = false;
        for (uint32_t l = 0; l < cfg.lanes; ++l) {
          const int a = bd.i_lo + int(l) + tg.tpl_a()[size_t(s)];
          any |= a >= 0 && a < na && b >= 0 && b < nb;
        }
        if (any) {
          first = std::min(first, uint32_t(s));
          last = uint32_t(s) + 1;
        }
      }
      const auto iv = trav.interval(bd);
      INFO("bundle row " << bd.row << " col " << bd.col);
      if (first == uint32_t(tg.nk())) {
        REQUIRE(iv.s_start >= iv.s_end);
      } else {
        REQUIRE(iv.s_start == first);
        REQUIRE(iv.s_end == last);
      }
    }
  }
}

TEST_CASE("traverser: leaps skip only empty bricks and do leap", "[ref]") {
  const Volume vol = tvr_test::blob_volume(40, 33, 37);
  for (Mode mode : {Mode::FirstHit, Mode::Average, Mode::Mip, Mode::MinIp, Mode::Composite}) {
    for (const glm::dvec3& d : {glm::dvec3(0, 0, 1), glm::dvec3(1, -0.4, 0.3), glm::dvec3(-0.2, 1, -0.6)}) {
      RenderOptions o;
      o.mode = mode;
      o.lanes = 4;
      o.threshold = 60;
      const FrameConfig cfg = make_frame_config(vol, tvr_test::view_along(d.x, d.y, d.z), o);
      const TemplateGen tg(cfg);
      const BrickMap bm = BrickScan::run(vol);
      LeapTraverser trav(cfg, tg, bm);
      Compositor comp(cfg);
      RayDispatch disp(cfg);
      const AddrUnit au(cfg);
      Bundle bd;
      Beat beat;
      uint64_t leaps = 0;
      while (disp.next(bd)) {
        comp.reset(bd.live);
        trav.begin(bd);
        while (trav.next(comp, beat)) {
          if (beat.kind == Beat::Kind::Sample) {
            for (uint32_t l = 0; l < cfg.lanes; ++l)
              if (beat.mask >> l & 1) {
                const auto p = au.to_xyz(uint32_t(beat.a_lo + int(l)), uint32_t(beat.b), beat.k);
                comp.sample(l, vol.at(int(p[0]), int(p[1]), int(p[2])), beat.s, 0, 0, 0);
              }
            continue;
          }
          ++leaps;
          // Every voxel the lanes pass during the leap is inside the volume and changes nothing.
          for (uint32_t s = beat.s; s < beat.s + beat.n; ++s) {
            const uint32_t k = cfg.k_dir ? uint32_t(tg.nk()) - 1 - s : s;
            for (uint32_t l = 0; l < cfg.lanes; ++l) {
              const int a = bd.i_lo + int(l) + tg.tpl_a()[s], b = bd.j + tg.tpl_b()[s];
              REQUIRE(a >= 0);
              REQUIRE(a < int(cfg.dims[(cfg.k_axis + 1) % 3]));
              REQUIRE(b >= 0);
              REQUIRE(b < int(cfg.dims[(cfg.k_axis + 2) % 3]));
              const auto p = au.to_xyz(uint32_t(a), uint32_t(b), k);
              const uint32_t v = vol.at(int(p[0]), int(p[1]), int(p[2]));
              switch (mode) {
                case Mode::FirstHit: REQUIRE(v < cfg.threshold); break;
                case Mode::Average: REQUIRE(v == 0); break;
                case Mode::Mip: REQUIRE(v <= comp.running_max(l)); break;
                case Mode::MinIp: REQUIRE(v >= comp.running_min(l)); break;
                case Mode::Composite: REQUIRE((cfg.tf[v] >> 24) == 0); break;
              }
            }
          }
          for (uint32_t l = 0; l < cfg.lanes; ++l) comp.leap(l, beat.n);
        }
      }
      INFO("mode " << int(mode));
      CHECK(leaps > 0);
    }
  }
}

TEST_CASE("brick scan: min and max of every brick, partial bricks included", "[ref]") {
  const Volume vol = tvr_test::blob_volume(21, 9, 17);
  const BrickMap bm = BrickScan::run(vol);
  CHECK(bm.bdims == std::array<uint32_t, 3>{3, 2, 3});
  for (uint32_t bz = 0; bz < 3; ++bz)
    for (uint32_t by = 0; by < 2; ++by)
      for (uint32_t bx = 0; bx < 3; ++bx) {
        int mn = 255, mx = 0;
        for (int z = int(bz) * 8; z < std::min(17, int(bz) * 8 + 8); ++z)
          for (int y = int(by) * 8; y < std::min(9, int(by) * 8 + 8); ++y)
            for (int x = int(bx) * 8; x < std::min(21, int(bx) * 8 + 8); ++x) {
              mn = std::min<int>(mn, vol.at(x, y, z));
              mx = std::max<int>(mx, vol.at(x, y, z));
            }
        REQUIRE(bm.min[bm.index(bx, by, bz)] == mn);
        REQUIRE(bm.max[bm.index(bx, by, bz)] == mx);
      }
}

TEST_CASE("addr unit: P consecutive voxels along any axis hit P distinct banks", "[ref]") {
  const Volume vol = tvr_test::blob_volume(19, 10, 7);
  for (uint32_t lanes : {1u, 2u, 4u, 8u}) {
    FrameConfig cfg;
    cfg.dims = {19, 10, 7};
    cfg.lanes = lanes;
    cfg.stride_y = (19 + lanes - 1) / lanes;
    cfg.stride_z = cfg.stride_y * 10;
    for (uint32_t k = 0; k < 3; ++k) {
      cfg.k_axis = k;
      const AddrUnit au(cfg);
      const BankImage mem = au.memory_image(vol);
      REQUIRE(mem.size() == lanes);
      std::set<std::pair<uint32_t, uint32_t>> used;
      for (int z = 0; z < 7; ++z)
        for (int y = 0; y < 10; ++y)
          for (int x = 0; x < 19; ++x) {
            const BankAddr ba = au.address(uint32_t(x), uint32_t(y), uint32_t(z));
            REQUIRE(ba.word < au.bank_words());
            REQUIRE(mem[ba.bank][ba.word] == vol.at(x, y, z));
            REQUIRE(used.insert({ba.bank, ba.word}).second);  // one voxel per word
          }
      // Runs of P along a: distinct banks.
      const uint32_t na = cfg.dims[(k + 1) % 3];
      for (uint32_t a0 = 0; a0 + lanes <= na; ++a0) {
        std::set<uint32_t> banks;
        for (uint32_t l = 0; l < lanes; ++l) banks.insert(au.address_abk(a0 + l, 1, 2).bank);
        REQUIRE(banks.size() == lanes);
      }
    }
  }
}

TEST_CASE("ray dispatch: raster order (bottom-up when M11 < 0), dead lanes past the base-plane width", "[ref]") {
  FrameConfig cfg;
  cfg.lanes = 4;
  cfg.bp_w = 10;
  cfg.bp_h = 2;
  cfg.i0 = -3;
  cfg.j0 = -1;
  RayDispatch d(cfg);
  std::vector<Bundle> all;
  Bundle b;
  while (d.next(b)) all.push_back(b);
  REQUIRE(all.size() == 6);
  CHECK(all[0].i_lo == -3);
  CHECK(all[0].j == -1);
  CHECK(all[2].col == 8);
  CHECK(all[2].live == 2);
  CHECK(all[3].row == 1);
  CHECK(all[3].j == 0);
  CHECK(all[1].live == 4);

  // M11 < 0: the same bundles, rows bottom-up.
  cfg.warp_m[3] = -1;
  RayDispatch up(cfg);
  std::vector<Bundle> rev;
  while (up.next(b)) rev.push_back(b);
  REQUIRE(rev.size() == 6);
  for (size_t n = 0; n < 6; ++n) {
    const Bundle& e = all[(n < 3 ? n + 3 : n - 3)];
    CHECK(rev[n].row == e.row);
    CHECK(rev[n].j == e.j);
    CHECK(rev[n].i_lo == e.i_lo);
    CHECK(rev[n].live == e.live);
  }
  CHECK(rev[0].j == 0);
  CHECK(rev[5].j == -1);
}
