#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# check-install.sh BUILD_DIR: `cmake --install` into a staging folder holds the binary, the man
# page, the bash completion and the docs, and the staged binary works from an empty folder,
# far from the source and build trees (its shaders and built-in scenes are compiled in).
set -euo pipefail
build=$(cd "$1" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
stage=$work/stage

cmake --install "$build" --prefix "$stage" >"$work/install.log"
for file in bin/shadelab share/man/man1/shadelab.1 share/bash-completion/completions/shadelab \
    share/doc/shadelab/LICENSE share/doc/shadelab/THIRD-PARTY.md share/doc/shadelab/CHANGELOG.md \
    share/doc/shadelab/README.md share/doc/shadelab/docs/scene-format.md; do
    if [[ ! -s $stage/$file ]]; then
        echo "check-install: the staged install lacks $file" >&2
        find "$stage" -type f | sed "s|$stage/||" | sort >&2
        exit 1
    fi
done

empty=$work/empty
mkdir "$empty"
cd "$empty"
version=$("$stage/bin/shadelab" --version)
for want in "shadelab 1.0.0" "OpenGL: " "licence: MIT" "giflib 5.2: MIT"; do
    if ! grep -qF "$want" <<<"$version"; then
        echo "check-install: 'shadelab --version' does not say '$want':" >&2
        echo "$version" >&2
        exit 1
    fi
done
"$stage/bin/shadelab" render four-spheres --size 64x48 -o four.png >/dev/null
if [[ $(head -c 8 four.png | od -An -tx1 | tr -d ' \n') != 89504e470d0a1a0a ]]; then
    echo "check-install: the staged binary's render is not a PNG" >&2
    exit 1
fi
# The man page is roff made from --help, and names every command of the table.
for command in render animate view compare bench; do
    grep -q "$command" "$stage/share/man/man1/shadelab.1" ||
        { echo "check-install: the man page does not name '$command'" >&2; exit 1; }
done
# The completion script is valid bash and completes a command.
bash -c "source '$stage/share/bash-completion/completions/shadelab'
COMP_WORDS=(shadelab ani); COMP_CWORD=1; _shadelab; [[ \${COMPREPLY[*]} == animate ]]" ||
    { echo "check-install: the bash completion does not complete 'ani' to 'animate'" >&2; exit 1; }
echo "check-install: $(find "$stage" -type f | wc -l) files staged; --version and a render ran from an empty folder"
