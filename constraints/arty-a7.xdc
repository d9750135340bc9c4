# arty-a7.xdc: Arty A7-100T (XC7A100TCSG324-1) pins and clocks for rtl/board/tvr_board_arty.sv.
# Used by scripts/vivado/arty.tcl (Vivado). The Yosys flow (scripts/synth_xilinx.sh) only
# estimates resources and does not read this file.

# 100 MHz oscillator; the MMCM's 50 MHz output is derived by Vivado from this constraint
set_property -dict { PACKAGE_PIN E3 IOSTANDARD LVCMOS33 } [get_ports { CLK100MHZ }]
create_clock -name sys_clk -period 10.000 -waveform {0 5} [get_ports { CLK100MHZ }]

# red reset button (active low)
set_property -dict { PACKAGE_PIN C2 IOSTANDARD LVCMOS33 } [get_ports { ck_rst }]
set_false_path -from [get_ports { ck_rst }]

# FTDI UART: uart_txd_in = FTDI out into the FPGA, uart_rxd_out = FPGA out to the FTDI
set_property -dict { PACKAGE_PIN A9  IOSTANDARD LVCMOS33 } [get_ports { uart_txd_in }]
set_property -dict { PACKAGE_PIN D10 IOSTANDARD LVCMOS33 } [get_ports { uart_rxd_out }]
# asynchronous to every clock: synchronised in tvr_uart_rx, sampled at bit rate by the host
set_false_path -from [get_ports { uart_txd_in }]
set_false_path -to   [get_ports { uart_rxd_out }]

# green LEDs LD4..LD7: frame done, UART rx, UART tx, reset released
set_property -dict { PACKAGE_PIN H5  IOSTANDARD LVCMOS33 } [get_ports { led[0] }]
set_property -dict { PACKAGE_PIN J5  IOSTANDARD LVCMOS33 } [get_ports { led[1] }]
set_property -dict { PACKAGE_PIN T9  IOSTANDARD LVCMOS33 } [get_ports { led[2] }]
set_property -dict { PACKAGE_PIN T10 IOSTANDARD LVCMOS33 } [get_ports { led[3] }]
set_false_path -to [get_ports { led[*] }]

# configuration bank voltage
set_property CONFIG_VOLTAGE 3.3 [current_design]
set_property CFGBVS VCCO [current_design]
