# neatfx: the two commands are `make run` (the editor) and `make test` (every test).
# Both install missing Debian packages first (scripts/setup), then build with CMake presets.
.PHONY: all setup build run test bench clean

JOBS ?= $(shell nproc 2>/dev/null || echo 2)

all: build

setup:
	@bash scripts/setup

build: setup
	@cmake --preset release >/dev/null
	@cmake --build build -j $(JOBS)

run: build
	@./build/neatfx

test: build
	@ctest --test-dir build --output-on-failure -j $(JOBS)

bench: build
	@./build/neatfx bench net

clean:
	rm -rf build build-debug build-asan
