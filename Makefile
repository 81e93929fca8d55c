# SPDX-License-Identifier: MIT
# The two commands of the quick start are `make run` and `make test`.
# Each installs what is missing, builds what it needs, and then renders or tests: `make run`
# builds only the shadelab binary (the first picture comes sooner), `make test` everything.
BUILD_DIR ?= build
JOBS ?= 2
CMAKE_FLAGS ?=
# ccache, where it is installed (scripts/deps.sh installs it): a second build of the same
# sources, in this folder or in another clone, compiles only what changed (CI's builds, the
# sanitizer's and the fuzzers' among them; docs/performance.md, "CI, stage by stage").
LAUNCHER := $(if $(shell command -v ccache),-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

PREFIX ?= /usr/local

.PHONY: all deps build app install deb run test bench figures textures docs web serve-web test-web sanitize fuzz format clean

all: build

deps:
	@scripts/deps.sh

$(BUILD_DIR)/CMakeCache.txt:
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(LAUNCHER) $(CMAKE_FLAGS)

build: deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j$(JOBS)

# The binary and the libraries it links, none of the tests or tools.
app: deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j$(JOBS) --target shadelab

# The binary, its man page and bash completion, and the docs under PREFIX (cmake/Install.cmake);
# `make install PREFIX=$HOME/.local` needs no root.
install: app
	cmake --build $(BUILD_DIR) -j$(JOBS) --target shadelab_install_files
	cmake --install $(BUILD_DIR) --prefix $(PREFIX)

# A Debian package in $(BUILD_DIR)/package/ (CPack), its Depends from dpkg-shlibdeps.
deb: app
	cmake --build $(BUILD_DIR) -j$(JOBS) --target shadelab_install_files
	cd $(BUILD_DIR) && cpack -G DEB
	@ls $(BUILD_DIR)/package/*.deb

run: app
	$(BUILD_DIR)/shadelab render four-spheres -o four-spheres.png

test: build
	scripts/run-tests.sh $(BUILD_DIR)

bench: app
	$(BUILD_DIR)/shadelab bench

# Regenerates docs/gallery.md and its images (the compare grid, plots and pitfalls).
figures: app
	scripts/figures.sh $(BUILD_DIR)/shadelab

# Regenerates the built-in scenes' images (scenes/textures/) from tools/TextureGenerator.cpp.
textures: build
	$(BUILD_DIR)/tools/make-textures scenes

# The UML class diagram of docs/architecture.md, from its text source (Graphviz dot).
docs:
	@scripts/deps.sh docs
	dot -Tsvg docs/uml/core-classes.dot -o docs/images/core-classes.svg

# The page: the same engine as WebAssembly on WebGL2, a static site in build-web/ (docs/web.md).
# Debian's emscripten, offline; NODE_PATH lets it find Debian's acorn whatever node is first.
WEB_DIR ?= build-web
web:
	@scripts/deps.sh web
	NODE_PATH=/usr/share/nodejs emcmake cmake -S . -B $(WEB_DIR) -DCMAKE_BUILD_TYPE=Release
	NODE_PATH=/usr/share/nodejs cmake --build $(WEB_DIR) -j$(JOBS)

# Serves build-web/ on 127.0.0.1 only (PORT=8000 by default), for a browser on this machine,
# with the gzipped copies of its files where the browser accepts them (node, from deps web).
PORT ?= 8000
serve-web:
	node tests/web/serve.mjs $(WEB_DIR) $(PORT)

# The page in headless Chromium (puppeteer-core), against native renders of build/shadelab.
test-web: web build
	@scripts/deps.sh web
	scripts/test-web.sh $(WEB_DIR) $(BUILD_DIR)

# The tests again, built with AddressSanitizer and UndefinedBehaviorSanitizer.
sanitize: deps
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DSHADELAB_SANITIZE=ON $(LAUNCHER)
	cmake --build build-asan -j$(JOBS)
	scripts/run-tests.sh build-asan

# The libFuzzer targets of tests/fuzz (clang, ASan + UBSan), each for FUZZ_SECONDS seconds.
FUZZ_SECONDS ?= 300
fuzz: deps
	JOBS=$(JOBS) LAUNCHER="$(LAUNCHER)" scripts/fuzz.sh $(FUZZ_SECONDS)

format:
	clang-format -i $$(git ls-files '*.cpp' '*.h')

clean:
	rm -rf $(BUILD_DIR) build-asan build-fuzz $(WEB_DIR)
