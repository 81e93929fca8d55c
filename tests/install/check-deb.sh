#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# check-deb.sh BUILD_DIR: `make deb` (CPack) gives a .deb whose Depends come from the libraries
# the binary links (dpkg-shlibdeps) and that holds the installed files. It packs into a
# temporary folder, so the build's own package/ folder is left alone.
set -euo pipefail
build=$(cd "$1" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

(cd "$build" && cpack -G DEB -B "$work" >"$work/cpack.log" 2>&1) ||
    { cat "$work/cpack.log" >&2; exit 1; }
deb=$(find "$work" -maxdepth 1 -name 'shadelab_*.deb' | head -n 1)
if [[ -z $deb ]]; then
    echo "check-deb: cpack wrote no shadelab_*.deb" >&2
    cat "$work/cpack.log" >&2
    exit 1
fi
control=$(dpkg-deb -f "$deb")
field() { sed -n "s/^$1: //p" <<<"$control"; }
[[ $(field Package) == shadelab ]] || { echo "check-deb: Package is not shadelab" >&2; exit 1; }
[[ $(field Version) == 1.0.0 ]] || { echo "check-deb: Version is '$(field Version)', not 1.0.0" >&2; exit 1; }
depends=$(field Depends)
# From dpkg-shlibdeps: one package for each library of THIRD-PARTY.md's table, with a version.
for want in "libgif7 (>=" "libpng16-16 (>=" "libglfw3 (>=" "libepoxy0 (>=" "libc6 (>=" \
    "libjpeg62-turbo (>=" "libtinygltf2d" "libegl-mesa0"; do
    if [[ $depends != *"$want"* ]]; then
        echo "check-deb: Depends lacks '$want': $depends" >&2
        exit 1
    fi
done
if [[ $depends == *imagequant* ]]; then
    echo "check-deb: Depends names libimagequant (GPL-3.0+): $depends" >&2
    exit 1
fi
listing=$(dpkg-deb -c "$deb")
grep -q '\./usr/bin/shadelab$' <<<"$listing" ||
    { echo "check-deb: the package holds no ./usr/bin/shadelab" >&2; exit 1; }
dpkg-deb -I "$deb" control
echo "check-deb: $(basename "$deb"): $(wc -l <<<"$listing") entries"
