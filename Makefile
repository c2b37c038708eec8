# phonglab's two front doors: `make run` and `make test`. Both install what is missing first.
PRESET ?= release
BUILD_DIR := build/$(PRESET)
JOBS ?= $(shell nproc)

PREFIX ?= $(HOME)/.local

.PHONY: run test deps configure build build-phonglab install bench format clean

# The main job needs only the phonglab binary, not the tests and benchmarks.
run: build-phonglab
	@./scripts/run-main-job.sh $(BUILD_DIR)/src/phonglab

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS)

deps:
	@./scripts/install-deps.sh

configure: deps
	@if [ ! -f $(BUILD_DIR)/CMakeCache.txt ]; then cmake --preset $(PRESET); fi

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

build-phonglab: configure
	cmake --build $(BUILD_DIR) --target phonglab -j $(JOBS)

# The shaders are embedded: the binary stands alone in $(PREFIX)/bin.
install: build-phonglab
	install -D -m 755 $(BUILD_DIR)/src/phonglab $(DESTDIR)$(PREFIX)/bin/phonglab
	@echo "installed $(DESTDIR)$(PREFIX)/bin/phonglab"

bench: build
	$(BUILD_DIR)/src/phonglab bench --floor
	$(BUILD_DIR)/bench/phonglab_microbench

format:
	clang-format -i $$(git ls-files '*.cpp' '*.h')

clean:
	rm -rf build
