# neatfx: the two commands are `make run` (the editor) and `make test` (every test).
# Both install missing Debian packages first (scripts/setup), then build with CMake presets.
.PHONY: all setup build run test tsan bench clean

JOBS ?= $(shell nproc 2>/dev/null || echo 2)

all: build

setup:
	@bash scripts/setup

build: setup
	@cmake --preset release >/dev/null
	@cmake --build build -j $(JOBS)

run: build
	@./build/neatfx

# Every test twice: the release build, then clang with ASan + UBSan, which also runs each
# libFuzzer target for a bounded time (fuzz/, NEATFX_FUZZ_SECONDS, 30 s by default).
test: build
	@ctest --test-dir build --output-on-failure -j $(JOBS)
	@cmake --preset sanitize >/dev/null
	@cmake --build build-sanitize -j $(JOBS)
	@ctest --test-dir build-sanitize --output-on-failure -j $(JOBS)

# ThreadSanitizer over the tests of the threaded code (not part of `make test`: clang 14's TSan
# cannot start on kernels with 32 bits of mmap randomness, which a CI machine may have).
TSAN_TESTS = neat net fx iec capi
tsan: setup
	@cmake --preset tsan >/dev/null
	@cmake --build build-tsan -j $(JOBS) --target $(addprefix test_,$(TSAN_TESTS))
	@for t in $(TSAN_TESTS); do \
	  echo "-- ThreadSanitizer: test_$$t"; \
	  TSAN_OPTIONS=halt_on_error=1 ./build-tsan/tests/$$t/test_$$t --gtest_brief=1 || exit 1; \
	done

bench: build
	@./build/neatfx bench net

clean:
	rm -rf build build-debug build-sanitize build-tsan
