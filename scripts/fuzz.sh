#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# scripts/fuzz.sh [SECONDS]: builds the libFuzzer targets of tests/fuzz with clang (ASan +
# UBSan) in build-fuzz/, then runs each for SECONDS (default FUZZ_SECONDS or 300), starting
# from its seed corpus and past findings, with its dictionary. A target is found by name:
# build-fuzz/fuzz/fuzz_NAME with tests/fuzz/corpus/NAME and tests/fuzz/NAME.dict. New inputs
# collect in build-fuzz/corpus/NAME; a finding is written to build-fuzz/findings/NAME/ and
# fails the run. Copy it into tests/fuzz/regressions/NAME/ so `make test` replays it.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-${FUZZ_SECONDS:-300}}
build=${FUZZ_BUILD_DIR:-build-fuzz}
jobs=${JOBS:-2}

if ! command -v clang++ >/dev/null; then
    echo "fuzz: clang++ is missing; run 'make deps' (package clang)" >&2
    exit 1
fi
# Configured every time, not only the first: a target added since the last run (a new
# corpus folder) is unknown to the generated build files until CMake runs again.
# shellcheck disable=SC2086 # LAUNCHER is the Makefile's ccache flags, or nothing
CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DSHADELAB_FUZZ=ON ${LAUNCHER:-} >/dev/null
targets=()
for dir in tests/fuzz/corpus/*/; do
    targets+=("$(basename "$dir")")
done
cmake --build "$build" -j"$jobs" --target "${targets[@]/#/fuzz_}"

status=0
for name in "${targets[@]}"; do
    corpus=$build/corpus/$name findings=$build/findings/$name
    mkdir -p "$corpus" "$findings"
    echo "fuzz: $name for ${seconds}s"
    # -rss_limit_mb and -timeout make runaway memory or time a finding, as for a crash.
    log=$build/fuzz-$name.log rc=0
    "$build/fuzz/fuzz_$name" -max_total_time="$seconds" -print_final_stats=1 \
        -rss_limit_mb=2048 -timeout=10 -max_len=8192 -dict="tests/fuzz/$name.dict" \
        -artifact_prefix="$findings/" "$corpus" "tests/fuzz/corpus/$name" \
        "tests/fuzz/regressions/$name" >"$log" 2>&1 || rc=$?
    grep -E '^(#[0-9]+[[:space:]]+(INITED|DONE)|stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)|SUMMARY)' "$log" || true
    if ((rc != 0)) || ls "$findings"/* >/dev/null 2>&1; then
        echo "fuzz: $name found something; see $log and $findings/" >&2
        status=1
    fi
done
exit $status
