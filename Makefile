# Thin convenience layer over CMake. The build tree is build/, the command build/bin/duet.
BUILD ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=

.PHONY: all configure build run test check-netlib asan clean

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

asan:
	$(MAKE) BUILD=build-asan CMAKE_FLAGS="-DDUET_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo" test

clean:
	rm -rf $(BUILD)
