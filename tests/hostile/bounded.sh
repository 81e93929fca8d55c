#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# bounded.sh MEMORY_MB SECONDS COMMAND...: runs COMMAND with its address space limited to
# MEMORY_MB (ulimit -v, inherited by every child) and kills it after SECONDS. A case that used
# to take quadratic memory or time fails here, by the harness, rather than by a timed
# assertion. MEMORY_MB 0 means no memory bound: the sanitizers reserve terabytes of address
# space for their shadow memory, so their build bounds time only.
set -euo pipefail
memory_mb=$1 seconds=$2
shift 2
if ((memory_mb > 0)); then
    ulimit -v $((memory_mb * 1024))
fi
exec timeout --signal=KILL "${seconds}s" "$@"
