# The two set-up commands of the README: `make run` and `make test`.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: deps build run test bench fuzz clean

deps:
	@scripts/install_deps.sh

build: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) > /dev/null
	@cmake --build $(BUILD_DIR) -j $(JOBS)

RUN_DIR ?= runs/aprl_s0

# The main job: train APRL on the simulated Go1 (flat ground); a second `make run` continues the same run.
run: build
	@if [ -f $(RUN_DIR)/config.toml ]; then \
	  $(BUILD_DIR)/aprl resume --run $(RUN_DIR); \
	else \
	  $(BUILD_DIR)/aprl train --config configs/aprl.toml --out $(RUN_DIR); \
	fi

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

bench: build
	$(BUILD_DIR)/aprl bench

FUZZ_SECONDS ?= 60

# The Go1 state decoder under libFuzzer for FUZZ_SECONDS (findings go to build/fuzz_findings/).
fuzz: build
	@mkdir -p $(BUILD_DIR)/fuzz_findings
	$(BUILD_DIR)/low_state_fuzzer -max_total_time=$(FUZZ_SECONDS) -max_len=1024 \
	  -artifact_prefix=$(BUILD_DIR)/fuzz_findings/

clean:
	rm -rf $(BUILD_DIR)
