# Thin front end over CMake/ctest and scripts/. `make help` lists the targets.
BUILD   ?= build
JOBS    ?= $(shell nproc)
OUT     ?= out
CMAKE_FLAGS ?=
TVR      = $(BUILD)/ref/tvr
TVR_SIM  = $(BUILD)/tb/tvr-sim
ENGINE   = data/engine.256x256x110
BRAIN    = data/brain.256x256x109

N       ?= 1000
FUZZ_SECONDS ?= 120
SEED    ?= $(shell date +%s)

.PHONY: all build deps data test test-fast lint formal sim wave synth gate demo bench soak view fuzz help clean

all: build

help:
	@echo "make            build the reference (tvr), the testbench (tvr-sim) and the tests into $(BUILD)/"
	@echo "make test       install what is missing, fetch the volumes, build, run every test (ctest)"
	@echo "make test-fast  the tests without the [slow] set"
	@echo "make lint       verilator --lint-only -Wall on every module, and Yosys reads the core"
	@echo "make formal     SymbiYosys proofs of formal/*.sby (k-induction and covers): a table"
	@echo "make sim        one frame of the engine CT through the RTL, compared with the reference"
	@echo "make wave       an FST trace of a small frame and a GTKWave save file"
	@echo "make synth      synthesis and place-and-route for iCE40, ECP5 and Xilinx 7: a table"
	@echo "make gate       the Yosys gate netlist of a small core simulated against the RTL"
	@echo "make demo       render the engine CT and the MRI head (PNG files in $(OUT)/), RTL check"
	@echo "make bench      cycle counts and software wall times, as tables"
	@echo "make soak       N random frames (default 1000, SEED: default the time) on the RTL against the reference"
	@echo "make view       the interactive viewer (tvr view) on the engine CT"
	@echo "make fuzz       libFuzzer + ASan/UBSan on the readers, the TF parser and the command line (FUZZ_SECONDS each)"
	@echo "Each target builds only the programs it runs."

deps:
	@scripts/setup-deps.sh

data: deps
	@scripts/fetch-data.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)
	@echo "built: $(TVR), $(TVR_SIM)"

test: data build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

test-fast: deps build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -LE slow

lint: deps
	@scripts/lint.sh

formal: deps
	@scripts/formal.sh

# Only the programs a target runs: cmake --build with --target.
build_only = cmake --build $(BUILD) -j $(JOBS) --target

sim: data $(BUILD)/CMakeCache.txt
	$(build_only) tvr-sim
	@mkdir -p $(OUT)
	$(TVR_SIM) render $(ENGINE) --vpn 0.47,-0.34,0.81 --vup 0,-1,0 --mode firsthit --threshold 60 \
	  --shading phong --light 0.3,-0.8,1 --viewport 256x256 --out $(OUT)/sim-engine.png
	@echo "sim: RTL image $(OUT)/sim-engine.png (reference and diff images beside it on a mismatch)"

wave: $(BUILD)/CMakeCache.txt
	$(build_only) tvr-sim
	@scripts/wave.sh $(BUILD) $(OUT)

synth:
	@scripts/setup-deps.sh --synth
	@scripts/synth.sh

gate: data $(BUILD)/CMakeCache.txt
	@scripts/gate_check.sh $(BUILD)

demo: data
	@JOBS=$(JOBS) CMAKE_FLAGS="$(CMAKE_FLAGS)" scripts/demo.sh $(BUILD) $(OUT)

bench: data $(BUILD)/CMakeCache.txt
	$(build_only) tvr tvr-sim tvr-sim-p1 tvr-sim-p8 tvr-sim-lite
	@if cmake --build $(BUILD) --target help | grep -qw volpack_bench; then $(build_only) volpack_bench; fi
	@scripts/bench.sh $(BUILD)

soak: data $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) --target tvr-soak -j $(JOBS)
	@mkdir -p $(OUT)
	bash -o pipefail -c '$(BUILD)/tb/tvr-soak --frames $(N) --seed $(SEED) | tee $(OUT)/soak.log'
	@echo "soak: log in $(OUT)/soak.log"

view: data $(BUILD)/CMakeCache.txt
	$(build_only) tvr tvr-view
	$(TVR) view $(ENGINE) --azimuth 30 --elevation 20 --threshold 80 --shading phong

fuzz:
	@scripts/setup-deps.sh --fuzz
	@scripts/fuzz.sh --seconds $(FUZZ_SECONDS) --build $(BUILD)-fuzz

clean:
	rm -rf $(BUILD)
