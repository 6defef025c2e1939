# Thin convenience layer over CMake. The build tree is build/, the command build/bin/duet.
BUILD ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=

.PHONY: all configure build run test check-netlib asan fuzz clean

all: build

configure:
	@test -f $(BUILD)/CMakeCache.txt || cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# The main job on a bundled example: every method on one problem, side by side
# (a few seconds).
run: build
	$(BUILD)/bin/duet compare examples/picker-6.json --time-limit 10

# The whole test suite that CI runs (everything but the long 'full' label).
test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -LE full

# All 88 Netlib LPs (long).
check-netlib: build
	cd $(BUILD) && ctest --output-on-failure -L netlib-full

# The sanitizer stage of CI (docs/reliability.md): the suites of the sanitizer_suite
# target (tests/CMakeLists.txt) built with ASan + UBSan in build-asan/ and run; any
# sanitizer report fails the test that made it. No Python module (it would need an
# unsanitized interpreter). ASAN_LABELS selects the ctest entries of those suites.
ASAN_LABELS ?= ^(base|milp|core|fuzz)$$
asan:
	@test -f build-asan/CMakeCache.txt || cmake -S . -B build-asan -DDUET_SANITIZE=ON \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDUET_PYTHON=OFF -DDUET_BUILD_BENCH=OFF $(CMAKE_FLAGS)
	cmake --build build-asan -j $(JOBS) --target sanitizer_suite
	cd build-asan && ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure -j $(JOBS) -L "$(ASAN_LABELS)" -LE full

clean:
	rm -rf $(BUILD)

# libFuzzer targets (fuzz/, clang, build-fuzz/): each runs FUZZ_SECONDS (docs/reliability.md).
FUZZ_SECONDS ?= 60
fuzz:
	scripts/fuzz.sh $(FUZZ_SECONDS)
