# Two commands do everything (README quick start):
#   make demo   install what is missing, build, render the demo shot into frames/
#   make test   install what is missing, build, run every test (release + ASan/UBSan unit tests)
# Everything else goes through CMake presets (CMakePresets.json).

DEMO_SHOT ?= scenes/cafeteria/shot.yaml
JOBS ?= $(shell nproc)

.PHONY: all deps build demo test test-release test-asan bench golden-update install clean

all: build

deps:
	@bash tools/install-deps.sh

build: deps
	cmake --preset release
	cmake --build --preset release -j $(JOBS)

demo: build
	./build/release/ryanrender $(DEMO_SHOT) -o frames/

test: deps test-release test-asan

test-release:
	cmake --preset release
	cmake --build --preset release -j $(JOBS)
	ctest --preset release

test-asan:
	cmake --preset asan
	cmake --build --preset asan -j $(JOBS)
	ctest --preset asan

bench: build
	python3 bench/run_bench.py --build build/release

# Rewrites the golden reference images from the current renderer (look at each one).
golden-update: build
	RYAN_GOLDEN_UPDATE=1 ./build/release/ryan_golden_tests

install: build
	cmake --install build/release

clean:
	rm -rf build
