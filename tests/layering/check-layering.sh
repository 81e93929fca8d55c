#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Checks that every source file includes only the layers its layer may use
# (docs/architecture.md). Every target sees all of src/, so the compiler cannot tell; this can.
set -euo pipefail
src=${1:?usage: check-layering.sh SRC_DIR}

declare -A allowed=(
    [geometry]="geometry"
    [lighting]="lighting"
    [io]="io"
    [gl]="gl"
    [platform]="platform"
    [scene]="scene geometry lighting io"
    [reference]="reference scene geometry lighting io"
    [render]="render gl scene geometry lighting io"
    [grade]="grade render reference scene geometry lighting io"
    [cli]="cli scene geometry lighting"
    [viewer]="viewer cli render platform scene geometry lighting io"
    [figures]="figures cli render platform scene geometry lighting io"
    [app]="app cli viewer figures grade render platform reference scene geometry lighting io gl"
    [web]="web viewer grade render platform scene geometry lighting io gl"
)

status=0
for dir in "$src"/*/; do
    layer=$(basename "$dir")
    if [[ -z ${allowed[$layer]+set} ]]; then
        echo "layering: $layer/ is not in the table of docs/architecture.md; add it here" >&2
        status=1
        continue
    fi
    while IFS=: read -r file line include; do
        used=$(sed -E 's/.*#include "([a-z]+)\/.*/\1/' <<<"$include")
        if [[ " ${allowed[$layer]} " != *" $used "* ]]; then
            echo "layering: $file:$line: $layer/ may not include $used/ ($include)" >&2
            status=1
        fi
    done < <(grep -rnoE '#include "[a-z]+/[^"]*"' "$dir" || true)
done
if ((status == 0)); then
    echo "layering: every include in $src keeps to its layer"
fi
exit $status
