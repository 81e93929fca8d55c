#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# make test-web: native renders and picks from build/shadelab, then the page of build-web/ in
# headless chromium (tests/web/test-web.mjs) compared with them.
#   scripts/test-web.sh WEB_DIR NATIVE_BUILD_DIR
# SHADELAB_WEB_SHOTS=DIR keeps the page's screenshots there, to look at.
set -euo pipefail
web=${1:?usage: test-web.sh WEB_DIR NATIVE_BUILD_DIR}
native=${2:?usage: test-web.sh WEB_DIR NATIVE_BUILD_DIR}
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"

# puppeteer-core exactly as package-lock.json pins it; it never downloads a browser.
if [[ ! -d node_modules/puppeteer-core ]]; then
    PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
models=$("$native/shadelab" models | awk '$1 ~ /^[0-9]+$/ {print $2}')
for model in $models; do
    for shading in flat gouraud phong; do
        "$native/shadelab" render four-spheres --model "$model" --shading "$shading" \
            --size 320x240 -o "$work/$model-$shading.png" >/dev/null
    done
done
# Flat shading with shadows, which the page draws without a geometry stage, and the same scenes
# in Phong shading, which the page draws as the desktop does (what the flat ones are held to).
for scene in forest lights; do
    for shading in flat phong; do
        "$native/shadelab" render "$scene" --shading "$shading" --size 320x240 \
            -o "$work/$scene-$shading.png" >/dev/null
    done
done
# Term views (docs/lighting.md): the page's term menu against render --term.
for term in ambient diffuse; do
    "$native/shadelab" render four-spheres --term "$term" --size 320x240 \
        -o "$work/term-$term.png" >/dev/null
done
"$native/shadelab" render four-spheres --term specular --model ward --size 320x240 \
    -o "$work/term-specular.png" >/dev/null
# A scene of the large images the page fetches when first needed (the Earth, the sky's faces).
"$native/shadelab" render tests/data/web/lazy-earth.json --size 320x240 \
    -o "$work/lazy-earth.png" >/dev/null
"$native/shadelab" pick four-spheres --size 320x240 --at 100,120 --at 200,100 --at 5,5 \
    >"$work/pick.jsonl"

TMPDIR=$work node tests/web/test-web.mjs "$web" "$work" "${SHADELAB_WEB_SHOTS:-}"
