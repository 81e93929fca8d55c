#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# spdx.sh [--fix] [REPO]: every source file of the repository names its licence on its first
# line, or on its second after a shebang: "// SPDX-License-Identifier: MIT" (C++, GLSL,
# JavaScript) or "# SPDX-License-Identifier: MIT" (CMake, make, shell, Python).
#
# The source files are the tracked files (git ls-files; every file when REPO is no git work
# tree, as in an unpacked release) under src/, tests/, tools/, shaders/, web/, scripts/,
# cmake/ and .ci/, plus the top-level CMakeLists.txt and Makefile, that are code: .cpp .h .c
# .glsl .vert .frag .geom .js .mjs .sh .py .cmake, CMakeLists.txt, Makefile, and .ci/run.
# Data is not code and is left as it is: tests/data/, tests/goldens/, tests/fuzz/corpus/
# and scenes/ hold inputs whose bytes and line numbers the tests rely on.
#
# Without --fix it prints each file that lacks the line and fails; with --fix it adds the line.
set -euo pipefail
fix=0
if [[ ${1:-} == --fix ]]; then
    fix=1
    shift
fi
repo=${1:-$(cd "$(dirname "$0")/.." && pwd)}
cd "$repo"

list_files() {
    if git -C "$repo" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
        git ls-files -- src tests tools shaders web scripts cmake .ci CMakeLists.txt Makefile
    else
        find src tests tools shaders web scripts cmake .ci CMakeLists.txt Makefile -type f \
            2>/dev/null | sort
    fi
}

# The comment marker of a source file, or nothing for a file that is not code.
marker_of() {
    case $1 in
    tests/data/* | tests/goldens/* | tests/fuzz/corpus/* | scenes/*) ;;
    *.cpp | *.h | *.c | *.glsl | *.vert | *.frag | *.geom | *.js | *.mjs) echo "//" ;;
    *.sh | *.py | *.cmake | */CMakeLists.txt | CMakeLists.txt | Makefile | .ci/run) echo "#" ;;
    esac
}

missing=0
while IFS= read -r file; do
    marker=$(marker_of "$file")
    [[ -n $marker && -f $file ]] || continue
    line="$marker SPDX-License-Identifier: MIT"
    first=$(head -n 1 "$file")
    if [[ $first == '#!'* ]]; then
        want=$(sed -n 2p "$file")
        at=2
    else
        want=$first
        at=1
    fi
    [[ $want == "$line" ]] && continue
    if ((fix)); then
        if ((at == 2)); then
            sed -i "1a $line" "$file"
        else
            sed -i "1i $line" "$file"
        fi
        echo "spdx: added to $file"
    else
        echo "spdx: $file: line $at is not '$line'; run scripts/spdx.sh --fix" >&2
        missing=$((missing + 1))
    fi
done < <(list_files)

if ((missing)); then
    echo "spdx: $missing source file(s) without the licence line" >&2
    exit 1
fi
