# Decel: two commands on a fresh machine.
#   make demo   install dependencies, build (Release), run the main example
#   make test   install dependencies, build, run every test through ctest
#   make dragonfly-mc   the four Dragonfly campaigns and their Table 2 (out/dragonfly_mc)
JOBS ?= $(shell nproc)
BUILD ?= build/release

.PHONY: deps build demo test bench clean format dragonfly-mc

deps:
	@bash scripts/install-deps.sh

# The build writes only into $(BUILD): the Python package is build/release/python/decel
# (PYTHONPATH=$(BUILD)/python), `cmake --install` puts everything under a prefix (docs/install.md).
build: deps
	@cmake --preset release >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	@bash scripts/demo.sh

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: deps
	@cmake --preset release -DDECEL_BENCH=ON >/dev/null
	@cmake --build $(BUILD) -j $(JOBS) --target decel_bench
	@$(BUILD)/bench/decel_bench

# The four Dragonfly Monte Carlo campaigns and their Table 2 (docs/dragonfly.md).
DRAGONFLY_RUNS ?= 600
dragonfly-mc: build
	@DECEL=$(BUILD)/decel examples/dragonfly/run_all.sh $(DRAGONFLY_RUNS) out/dragonfly_mc

format:
	@find src apps tests bench verification bindings -type f \( -name "*.h" -o -name "*.cc" \) | xargs clang-format -i

clean:
	rm -rf build out
