# phonglab's two front doors: `make run` and `make test`. Both install what is missing first.
PRESET ?= release
BUILD_DIR := build/$(PRESET)
JOBS ?= $(shell nproc)

PREFIX ?= $(HOME)/.local

.PHONY: run test test-asan build-asan fuzz print-fuzzers deps configure build build-phonglab install bench format clean \
	web web-serve docs-reference

# The main job needs only the phonglab binary, not the tests and benchmarks.
run: build-phonglab
	@./scripts/run-main-job.sh $(BUILD_DIR)/src/phonglab

# The web page's tests (ctest -L web) load build/web in headless Chromium, so it is built first.
test: build web
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS)

# The unit, GL and CLI tests again under AddressSanitizer and UndefinedBehaviorSanitizer
# (build/asan), and the libFuzzer targets: one clang build serves both, its code instrumented
# for the sanitizers and for the fuzzers' coverage (CMakePresets.json, asan). Leaks are checked;
# tests/lsan.supp suppresses the GL driver's own, nothing else. The lab is left out (its
# end-to-end tests need a display and are not run here), and so are the benchmarks.
SANITIZER_ENV := ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1 \
	LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0:use_tls=0 \
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
FUZZERS := obj_reader scene_file scene_flags scene_query shader_include
ASAN_TARGETS := phonglab unit_tests gl_tests frame_allocation_tests cli_tests $(FUZZERS:%=%_fuzz)
build-asan: deps
	@if [ ! -f build/asan/CMakeCache.txt ]; then cmake --preset asan; fi
	cmake --build build/asan -j $(JOBS) --target $(ASAN_TARGETS)

# Left out here, run in the release tests: the check's mutants, one grading run 18 times (about
# 20 s each under the sanitizers), and the maps' slips, one 10 times (about 11 s each), whose
# code paths the Check.* cases and the maps' solutions take; the battery's visibility of each
# mistake, the CPU reference drawing every scene with every mistake (13 s an exercise), which
# the GL tests' reference scenes exercise; the docs' commands (Docs/...), which run the
# release binary's lines and are skipped here anyway; and the line analysis's slips (Slips/...,
# a check and its probes 18 times, about 8 s each here, and Light casters' and Multiple lights'
# slips named at their lines, Slips/LightCastersSlipLine, a check each, some 10 s each here),
# whose code paths the line analysis's solutions and its other cases take; and each solution's
# margin (Solutions/CheckSolutions, a passing check each, 16 of them), whose code paths
# Check.TheProjectsOwnSolutionsPass... and the maps' solutions take.
ASAN_LEFT_OUT := ^(Mutants|MapsSlips|Docs|Slips|Solutions)/|EachMistakeIsVisibleInAtLeastThreeScenes
test-asan: build-asan
	$(SANITIZER_ENV) ctest --test-dir build/asan --output-on-failure -j $(JOBS) -L 'unit|gl|cli' \
		-E '$(ASAN_LEFT_OUT)'

# Each libFuzzer target for FUZZ_SECONDS on its seed corpus (fuzz/corpus/NAME, grown in
# build/asan/corpus/NAME), two at a time on two cores; a crash fails the target and leaves its
# input in build/asan/crashes.
FUZZ_SECONDS ?= 60
fuzz: build-asan
	@./scripts/run-fuzzers.sh build/asan $(FUZZ_SECONDS) $(FUZZERS)

# The fuzzers' names, for scripts (.ci/run).
print-fuzzers:
	@echo $(FUZZERS)

deps:
	@./scripts/install-deps.sh

# The lab as a web page: the same core and renderer, compiled by Debian's Emscripten for WebGL2,
# into build/web/ (index.html, lab.js, phonglab.js, phonglab.wasm). Emscripten's optimizer needs
# Debian's node modules when another node comes first on the PATH.
WEB_BUILD := build/web-build
WEB_PORT ?= 8000
EMSCRIPTEN_ENV := NODE_PATH=/usr/share/nodejs
# glslang for the page is built once into a cache outside the tree (scripts/glslang-wasm.sh).
web: deps
	@glslang=$$(./scripts/glslang-wasm.sh) && \
	if [ ! -f $(WEB_BUILD)/CMakeCache.txt ]; then \
	  $(EMSCRIPTEN_ENV) emcmake cmake -G Ninja -S . -B $(WEB_BUILD) -DCMAKE_BUILD_TYPE=Release \
	    -DPHONGLAB_WASM_GLSLANG=$$glslang/install; fi
	$(EMSCRIPTEN_ENV) cmake --build $(WEB_BUILD) -j $(JOBS)
	@echo "the page is in build/web/ (make web-serve serves it)"

web-serve: web
	@echo "phonglab: http://127.0.0.1:$(WEB_PORT)/index.html (Ctrl+C stops)"
	@cd build/web && python3 -m http.server $(WEB_PORT) --bind 127.0.0.1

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

# The flag reference is made from the command line, never by hand (a test holds it to this).
docs-reference: build-phonglab
	$(BUILD_DIR)/src/phonglab help --markdown > docs/reference/flags.md

clean:
	rm -rf build
