# infoground: `make demo` and `make test` work on a fresh Debian machine.
BUILD ?= build
JOBS  ?= 2
OUT   ?= out/demo

.PHONY: setup build demo demo-pixels test bench clean test-asan fuzz

setup:
	bash scripts/setup.sh

build: setup
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null
	cmake --build $(BUILD) -j$(JOBS)

demo: build
	bash scripts/demo.sh $(BUILD)/infoground $(OUT)

# The same job from pixels: a small CLIP trained on rendered demos (docs/clip.md).
PIXELS_OUT ?= out/demo-pixels
demo-pixels: build
	bash scripts/demo_pixels.sh $(BUILD)/infoground $(PIXELS_OUT)

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS) --timeout 600

bench: build
	bash scripts/setup.sh --bench
	bash scripts/bench.sh $(BUILD)

clean:
	rm -rf $(BUILD)

# Reliability (docs/reliability.md). The sanitizer build leaves out the
# stages that link LibTorch (clip, ground, the program and its CLI tests).
ASAN_BUILD ?= build-asan
ASAN_TESTS ?= core data concepts vlm sim
test-asan: setup
	cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DIG_SANITIZE=ON >/dev/null
	cmake --build $(ASAN_BUILD) -j$(JOBS) --target $(addprefix test_,$(ASAN_TESTS))
	@for t in $(ASAN_TESTS); do echo "== test_$$t (ASan + UBSan)"; \
	  OMP_WAIT_POLICY=PASSIVE ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/scripts/lsan.supp UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  $(ASAN_BUILD)/test_$$t || exit 1; done

FUZZ_BUILD   ?= build-fuzz
FUZZ_SECONDS ?= 180
fuzz: setup
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DIG_FUZZ=ON \
	  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ >/dev/null
	cmake --build $(FUZZ_BUILD) -j$(JOBS) --target fuzzers
	bash scripts/fuzz.sh $(FUZZ_BUILD) $(FUZZ_SECONDS)
