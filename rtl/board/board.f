// board.f: the board-level RTL after rtl/rtl.f (paths relative to this file: verilator -F).
// Board tops (tvr_board_<board>.sv) are added by each flow in scripts/.
tvr_uart_rx.sv
tvr_uart_tx.sv
tvr_uart_bridge.sv
tvr_bram_volume.sv
tvr_axi_read_master.sv
tvr_reset_sync.sv
tvr_board_core.sv
tvr_tmds_encoder.sv
tvr_video_timing.sv
tvr_tmds_serializer.sv
tvr_dvi_out.sv
tvr_sdram_ctrl.sv
tvr_brick_cache.sv
tvr_sdram_arbiter.sv
tvr_recip.sv
tvr_vol_geometry.sv
tvr_vol_addr_map.sv
tvr_sdram_byte_writer.sv
tvr_frame_buffer.sv
tvr_board_sdram_system.sv
