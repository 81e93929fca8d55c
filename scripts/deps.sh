#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs the Debian 12 packages that shadelab needs to build, test and run.
#   scripts/deps.sh        what `make build` and `make test` need
#   scripts/deps.sh docs   that and graphviz, for `make docs` (the UML diagram) only
#   scripts/deps.sh web    that and emscripten, chromium and npm, for `make web` and
#                          `make test-web` (the page, docs/web.md)
#   scripts/deps.sh video  that and ffmpeg, for `shadelab animate -o OUT.mp4` and its test
#                          (docs/animate.md; without it the MP4 test skips)
# As root it installs what is missing with apt-get; otherwise it prints the exact
# command to run and stops, so a user is never surprised by a sudo prompt.
set -euo pipefail

packages=(
    build-essential cmake pkg-config make
    # ccache: a rebuild of the same sources (another clone's, CI's next run) compiles only what
    # changed (the Makefile uses it where it is installed).
    ccache
    libegl-dev libegl-mesa0 libgl1-mesa-dri libgl1 libglx-mesa0 libepoxy-dev
    libglfw3-dev libimgui-dev libglm-dev libstb-dev libpng-dev libjpeg62-turbo-dev nlohmann-json3-dev libtinyobjloader-dev
    # glTF 2.0 models (geometry/GltfModel.h): tinygltf's header and Debian's shared library.
    libtinygltf-dev
    # shadelab animate's GIFs: giflib (MIT) writes them; the palette is shadelab's own.
    libgif-dev
    # make install's man page (made from shadelab --help) and make deb's dependencies.
    help2man dpkg-dev
    googletest libgtest-dev libgmock-dev libbenchmark-dev
    xvfb xauth fonts-dejavu-core libxml2-utils
    # libFuzzer and clang's sanitizer runtimes: clang only recommends them, and recommends are
    # not installed here.
    clang libclang-rt-14-dev
)
if [[ ${1:-} == docs ]]; then
    packages+=(graphviz)
fi
if [[ ${1:-} == video ]]; then
    packages+=(ffmpeg)
fi
if [[ ${1:-} == web ]]; then
    packages+=(emscripten chromium)
    # npm installs puppeteer-core (package-lock.json), which drives the system chromium. A
    # machine with a node of its own (NodeSource's brings npm) keeps it.
    if ! command -v npm >/dev/null; then
        packages+=(npm)
    fi
fi

missing=()
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$p")
    fi
done

if ((${#missing[@]} == 0)); then
    echo "deps: all ${#packages[@]} packages are installed"
    exit 0
fi

command="apt-get install -y --no-install-recommends ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then
    echo "deps: missing packages: ${missing[*]}" >&2
    echo "deps: run this as root, then try again:" >&2
    echo "    apt-get update && $command" >&2
    exit 1
fi

echo "deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
# shellcheck disable=SC2086
apt-get install -y -q --no-install-recommends ${missing[*]}
