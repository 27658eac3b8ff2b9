# The two commands of the README: `make demo` and `make test`. Both first install the missing
# Debian packages (scripts/install-deps.sh), then configure and build with CMake.
BUILD ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all deps configure build test sanitize sanitize-thread demo bench format clean

all: build

deps:
	@scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS) -- --no-print-directory

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -LE long

# The ASan + UBSan build (build-asan) and its runs, as CI does after `make test`; the TSan one
# (build-tsan) on its own (docs/reliability.md).
sanitize: deps
	@JOBS=$(JOBS) scripts/sanitize.sh address

sanitize-thread: deps
	@JOBS=$(JOBS) scripts/sanitize.sh thread

demo: build
	@scripts/demo.sh $(BUILD)

bench: build
	@cmake --build $(BUILD) -j $(JOBS) --target benchmarks

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	@rm -rf $(BUILD)
