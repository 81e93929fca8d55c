#!/usr/bin/env bash
# Regenerates docs/gallery.md and its figures in docs/images/ (`make figures`).
#
#   scripts/figures.sh [PATH/TO/shadelab]      default: build/shadelab
#
# Every figure is rendered into a temporary directory first; only when all of them succeeded
# do they replace the committed ones, so a failed run leaves docs/ as it was. Renders are
# bit-identical run to run on llvmpipe, so an unchanged tree gives an unchanged git diff.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=${1:-$root/build/shadelab}
if [[ ! -x $bin ]]; then
    echo "figures: '$bin' is not an executable; build it first (make build)" >&2
    exit 1
fi
bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")

images=$root/docs/images
mkdir -p "$images"
tmp=$(mktemp -d "$root/docs/.figures.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

# Sizes are kept modest so the committed images stay small.
"$bin" compare --size 160x120 -o "$tmp/compare-grid.png"
"$bin" compare four-spheres --size 240x135 -o "$tmp/models.png"
"$bin" plot shininess -o "$tmp/shininess.svg"
"$bin" plot shininess -o "$tmp/shininess.png"
"$bin" plot lobe --model phong,blinn,cook-torrance,strauss --incidence 45 \
    -o "$tmp/lobe-isotropic.png"
"$bin" plot lobe --model ward,ashikhmin-shirley,lambert --incidence 30 \
    -o "$tmp/lobe-anisotropic.png"
"$bin" pitfalls -o "$tmp/pitfalls"
"$bin" render lights --size 640x360 -o "$tmp/scene-lights.png"
"$bin" render textures --size 640x360 -o "$tmp/scene-textures.png"

# One caption per pitfall, taken from the index page so that the gallery and the page can
# never disagree: "<img src=...>" gives the file, "<figcaption>" the text.
pitfall_sections() {
    local image="" line caption title
    while IFS= read -r line; do
        if [[ $line == '<img src="'* ]]; then
            image=${line#<img src=\"}
            image=${image%%\"*}
        elif [[ $line == '<figcaption>'* ]]; then
            caption=$(sed -e 's/<figcaption><b>/**/; s/<\/b>/**/; s/<\/figcaption>//' \
                          -e "s/&#39;/'/g; s/&quot;/\"/g; s/&lt;/</g; s/&gt;/>/g; s/&amp;/\\&/g" \
                          <<<"$line")
            title=${caption#\*\*}
            title=${title%%.\*\**}
            printf '![%s](images/pitfalls/%s)\n\n%s\n\n' "$title" "$image" "$caption"
        fi
    done <"$tmp/pitfalls/index.html"
}

{
    cat <<'MD'
# Gallery: figures for slides

Every figure here is made by `make figures` (scripts/figures.sh), headless, with the commands
shown; rerun it after changing a model or a shader and commit what changes.

## Every lighting model in every shading mode

`shadelab compare --size 160x120 -o compare-grid.png`: the built-in compare-sphere (a coarse
24 × 16 sphere lit from the upper left), one row per lighting model, one column per shading
mode. Flat shading shows the facets; Gouraud smears the Phong and Blinn highlights across
whole triangles; per-fragment Phong shading keeps them round. `constant` ignores normals, so
its three cells are identical.

![Every lighting model in flat, Gouraud and Phong shading](images/compare-grid.png)

`shadelab compare four-spheres --size 240x135 -o models.png`: the same 24 combinations on the
lecture's scene, a light at the origin among four spheres seen from above. Each sphere is lit
on the side that faces the light; the rest shows only the ambient term (Strauss's ambient term
is rd·(1 − s³)(1 − t), so with the scene's ambient intensity 1 it is bright). The GL tests
compare every one of these 24 pictures with the CPU reference.

![The four-spheres scene under every lighting model and shading mode](images/models.png)

## Shininess: cos(θ)^h

`shadelab plot shininess -o shininess.svg` (also as [PNG](images/shininess.png)): Phong's
specular falloff for h = 1 … 128. Every curve peaks at θ = 0, where V is the mirror
direction R, and a larger h gives a narrower highlight.

![cos(θ)^h for h = 1, 2, 4, …, 128](images/shininess.svg)

## BRDF lobes

`shadelab plot lobe --model phong,blinn,cook-torrance,strauss --incidence 45 -o lobe-isotropic.png`:
c(L), the light reflected towards V, for L at 45° from the normal, with V swept over the
plane of incidence. Phong's lobe is centred on the mirror direction R; Blinn-Phong with the
same h is broader and leans towards grazing; Cook-Torrance and Strauss are mostly diffuse
with these default parameters.

![Isotropic lobes at 45° incidence](images/lobe-isotropic.png)

`shadelab plot lobe --model ward,ashikhmin-shirley,lambert --incidence 30 -o lobe-anisotropic.png`:
the anisotropic models get two panels, the plane through the tangent T and the plane through
the bitangent B. Ward (alphaX 0.1, alphaY 0.4) is narrow along T and wide along B;
Ashikhmin-Shirley (nu 10, nv 100) the other way round. Ward's original form grows without
bound at grazing angles, so its curve is clipped at the rim there.

![Anisotropic lobes in the tangent and bitangent planes](images/lobe-anisotropic.png)

## Lights: point, directional, spot and the flashlight

`shadelab render lights --size 640x360 -o scene-lights.png`: every kind of light over a floor.
An orange point light at the left fades with distance. A blue spot above the teapot has a soft
edge: full light inside 14 degrees, fading to none at 22. A white spot above the column has a
hard edge (16 = 16 degrees), the course's reflector. The small warm disc in the middle is the
flashlight: the camera carries it, so it lights whatever the camera looks at (the viewer's L
key switches it). A dim directional light gives every surface a little light from above.

![Point, directional, soft and hard spot lights, and the flashlight](images/scene-lights.png)

## Textures and a sky

`shadelab render textures --size 640x360 -o scene-textures.png`: every kind of mesh textured
with the project's own images (`scenes/textures/`, made by `make textures`). The grass repeats
8 times across the ground (`uvScale`); the board under the crate is the procedural `checker`;
the Earth is an equirectangular map on the sphere, upright, north at the top; bricks on the
cube and the column, wood on the teapot, and one bark-and-leaves image on the tree and the bush.
The sky is a cube map of six images; it turns with the camera and never moves with it.

![Textured meshes under a cube-map sky](images/scene-textures.png)

## The lecture's pitfalls, each beside its fix

`shadelab pitfalls -o pitfalls` renders each mistake for real, through the teaching paths of
the renderer (render/Teaching.h) and the camera's projection override, beside the same scene
done right. The command also writes [an index page](images/pitfalls/index.html).

MD
    pitfall_sections
} >"$tmp/gallery.md"

rm -rf "$images/pitfalls"
mv "$tmp/pitfalls" "$images/pitfalls"
for f in compare-grid.png models.png shininess.svg shininess.png lobe-isotropic.png lobe-anisotropic.png \
    scene-lights.png scene-textures.png; do
    mv "$tmp/$f" "$images/$f"
done
mv "$tmp/gallery.md" "$root/docs/gallery.md"
echo "figures: wrote docs/gallery.md and its images in docs/images/"
