#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Every class that docs/uml/core-classes.dot draws must still be a class or struct in src/, so
# the diagram of docs/architecture.md cannot silently outlive a rename.
set -euo pipefail
dot_file=${1:?usage: check-uml.sh DOT_FILE SRC_DIR}
src=${2:?usage: check-uml.sh DOT_FILE SRC_DIR}

status=0
count=0
# Node statements: a line that starts with a name and then "[label=".
while read -r name; do
    count=$((count + 1))
    if ! grep -rqE "(class|struct) $name\b" "$src"; then
        echo "uml: $dot_file draws $name, but src/ has no class or struct $name" >&2
        status=1
    fi
done < <(sed -nE 's/^ *([A-Za-z_][A-Za-z0-9_]*) \[label=.*/\1/p' "$dot_file")
if ((count < 10)); then
    echo "uml: found only $count classes in $dot_file; has its format changed?" >&2
    status=1
fi
if ((status == 0)); then
    echo "uml: all $count classes of $dot_file exist in $src"
fi
exit $status
