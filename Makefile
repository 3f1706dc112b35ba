# infoground: `make demo` and `make test` work on a fresh Debian machine.
BUILD ?= build
JOBS  ?= 2
OUT   ?= out/demo

.PHONY: setup build demo test bench clean

setup:
	bash scripts/setup.sh

build: setup
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null
	cmake --build $(BUILD) -j$(JOBS)

demo: build
	bash scripts/demo.sh $(BUILD)/infoground $(OUT)

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS) --timeout 600

bench: build
	bash scripts/bench.sh $(BUILD)

clean:
	rm -rf $(BUILD)
