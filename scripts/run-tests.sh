#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs every test of a build directory with CTest. The viewer's tests open a real window,
# so CTest itself runs under one Xvfb server that every test shares.
set -euo pipefail
build_dir=${1:-build}

if ! command -v xvfb-run >/dev/null; then
    echo "run-tests: xvfb-run is missing; run 'make deps' (package xvfb)" >&2
    exit 1
fi

# The GL tests must really run: a machine without headless EGL fails here, loudly.
export LP_NUM_THREADS=${LP_NUM_THREADS:-2}
xvfb-run -a -s "-screen 0 1600x1200x24" \
    ctest --test-dir "$build_dir" --output-on-failure --timeout 300 -j2
