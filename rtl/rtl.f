// rtl.f: every file of the tvr core in compile order (paths relative to this file: verilator -F).
// Read by scripts/lint.sh, tb/CMakeLists.txt (verilate) and Yosys. Waivers: rtl/tvr.vlt.
// By hand, from the repository root: verilator --lint-only -Wall rtl/tvr.vlt -F rtl/rtl.f --top-module tvr_top
// With -f from the repository root the -y line below lets the bare names resolve; readers that
// take this file as a plain list skip lines starting with '-'.
-y rtl
// assertion macros (empty in synthesis), then the package
tvr_assert.svh
tvr_pkg.sv
// shared handshake cells
tvr_fifo.sv
tvr_fifo_ram.sv
tvr_skid.sv
// block RAM
tvr_ram_1r1w.sv
// ray-casting datapath
tvr_template_gen.sv
tvr_ray_dispatch.sv
tvr_brick_scan.sv
tvr_brick_build.sv
tvr_leap_traverser.sv
tvr_addr_unit.sv
tvr_div_pipe.sv
tvr_compositor.sv
tvr_raycaster.sv
// shading, warp, slice
tvr_line_ring.sv
tvr_normalize.sv
tvr_shade_gradient.sv
tvr_shade_normal.sv
tvr_shade_smooth.sv
tvr_shade_phong.sv
tvr_shade.sv
tvr_raster_walk.sv
tvr_warp.sv
tvr_slice.sv
// registers, memory sharing, top
tvr_csr.sv
tvr_mem_arbiter.sv
tvr_top.sv
