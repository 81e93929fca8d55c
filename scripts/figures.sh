#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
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
"$bin" compare --layout landscape --preset --labels params --size 200x150 -o "$tmp/compare-slide.png"
"$bin" sweep --model phong --param h --values 1,4,16,64,128 --size 200x150 -o "$tmp/sweep-phong-h.png"
"$bin" sweep --model cook-torrance --param roughness --values 0.05,0.1,0.2,0.3,0.5 --size 200x150 \
    -o "$tmp/sweep-cook-torrance-roughness.png"
"$bin" plot shininess -o "$tmp/shininess.svg"
"$bin" plot shininess -o "$tmp/shininess.png"
"$bin" plot lobe --model phong,blinn,cook-torrance,strauss --incidence 45 \
    -o "$tmp/lobe-isotropic.png"
"$bin" plot lobe --model ward,ashikhmin-shirley,lambert --incidence 30 \
    -o "$tmp/lobe-anisotropic.png"
"$bin" pitfalls -o "$tmp/pitfalls"
"$bin" render lights --size 640x360 -o "$tmp/scene-lights.png"
"$bin" render textures --size 640x360 -o "$tmp/scene-textures.png"
"$bin" render materials --size 640x360 -o "$tmp/scene-materials.png"
"$bin" render "$root/docs/scenes/sky-light.json" --size 640x320 -o "$tmp/sky-light.png"
"$bin" render forest --size 640x360 -o "$tmp/forest.png"
"$bin" render forest-night --size 640x360 --time 3 -o "$tmp/forest-night.png"
for t in 0 6 12; do
    "$bin" render solar-system --size 640x360 --time $t -o "$tmp/solar-system-t$t.png"
done
"$bin" render showcase --size 640x360 --time 2 -o "$tmp/showcase.png"
for t in 0 2; do
    "$bin" render vase --size 640x360 --time $t -o "$tmp/vase-t$t.png"
done
"$bin" render models --size 640x360 -o "$tmp/models-scene.png"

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
mode, each model with its preset material (docs/lighting.md, "Presets"; the title says so, and
`--no-preset` draws the raw defaults instead, where Cook-Torrance shows no highlight, Strauss a
washed-out disc and Ashikhmin-Shirley a black body). Flat shading shows the facets; Gouraud
smears the highlights across whole triangles; per-fragment Phong shading keeps them round.
`constant` ignores normals, so its three cells are identical.

![Every lighting model in flat, Gouraud and Phong shading](images/compare-grid.png)

`shadelab compare four-spheres --size 240x135 -o models.png`: the same 24 combinations on the
lecture's scene, a light at the origin among four spheres seen from above. Each sphere is lit
on the side that faces the light; the rest shows only the ambient term (Strauss's preset brings
the scene's ambient intensity down to 0.2, since its ambient term rd·(1 − s³)(1 − t) would
otherwise light the dark side brightly). The GL tests
compare every one of these 24 pictures with the CPU reference.

![The four-spheres scene under every lighting model and shading mode](images/models.png)

Both grids are anti-aliased with 4 samples per pixel (`--samples`, default 4 for figures; the
renders the tests compare with the CPU reference keep 1).

## For a slide: landscape, presets and parameter labels

`shadelab compare --layout landscape --preset --labels params --size 200x150 -o compare-slide.png`:
one column per model, each with its preset material (docs/lighting.md; the default, named here
for scripts written before it was), and each cell's parameters under it. With the presets
Cook-Torrance has a visible highlight, Strauss a shadow side, and Ashikhmin-Shirley its
diffuse colour. Text grows with `--size` above 180 pixels a
cell; `--theme light` renders on white for white slides.

![Every model with its preset, in landscape, with parameter labels](images/compare-slide.png)

## Sweeps: one parameter, one row

`shadelab sweep --model phong --param h --values 1,4,16,64,128 --size 200x150 -o sweep-phong-h.png`:
the lecture's shininess slide, rendered.

![Phong's h from 1 to 128](images/sweep-phong-h.png)

`shadelab sweep --model cook-torrance --param roughness --values 0.05,0.1,0.2,0.3,0.5 ...`: the
microfacet highlight spreads and fades as the roughness grows.

![Cook-Torrance's roughness from 0.05 to 0.5](images/sweep-cook-torrance-roughness.png)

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

## Maps on a material

`shadelab render materials --size 640x360 -o scene-materials.png`: the same bricks twice, on
the left with their normal and roughness maps (`scenes/textures/bricks-normal.png`,
`bricks-roughness.png`, made by `make textures`), on the right without, both lit by a sun low
from the right, so the mortar's grooves and the bevels show on the left wall only. In front:
a Cook-Torrance sphere whose specular map lets only a checker's light squares shine, a lamp
whose emissive map glows unlit, a crate whose occlusion map darkens the ambient light in the
mortar, and a tree whose bark has a normal map. The ground's grass is filtered
anisotropically. Between the walls and the front row, a polished copper and a rough plastic
sphere: the whole scene is lit by its sky too (`environmentLight`, below). `shadelab scenes`
lists what each object shows; docs/lighting.md, "Maps", has the rules.

![Every map on a material](images/scene-materials.png)

## Reflections of the sky

`shadelab render docs/scenes/sky-light.json --size 640x320 -o sky-light.png`: a polished copper
sphere (Cook-Torrance, GGX, roughness 0.1, f0 (0.95, 0.64, 0.54), no diffuse colour) and a rough
plastic one (GGX, roughness 0.6, f0 0.04, an orange-red rd) under the textures scene's cube-map
sky, with `"environmentLight": {"intensity": 1}` and no ambient term. The copper mirrors the
sky: blue at the top, the pale horizon band, the brown ground below, tinted by its own f0,
and the sun's highlight; the plastic shows its own colour lit from every side, brighter on top
where the sky is, with only a faint, blurred sheen. docs/lighting.md, "Environment light",
has each model's rule; the GL tests hold both kinds of sphere to a brute-force integral of
the sky.

![A polished copper and a rough plastic sphere lit by the sky](images/sky-light.png)

## The built-in scenes of the semester

`shadelab render forest --size 640x360`: 64 trees and 64 bushes of 24 seeds each, placed by
a fixed-seed generator (scripts/make-forests.py writes scenes/forest.json), on a ground whose
grass texture repeats 30 times (`uvScale`), under a gradient sky and a sun from behind the
camera's left shoulder. The trunks and crowns share one texture, the bark-and-leaves atlas
`scenes/textures/plant.png`.

![The forest by day](images/forest.png)

`shadelab render forest-night --size 640x360 --time 3`: the same forest in the dark, lit by the
flashlight the camera carries (the bright ellipse on the ground) and by five fireflies, small
constant-colour icospheres on closed Bézier loops, each carrying a point light
(`"attachedTo"`) that lights the crowns and grass around it.

![The forest by night, with fireflies](images/forest-night.png)

`shadelab render solar-system --size 640x360 --time T` for T = 0, 6 and 12: the sun is a point
light attached to the sun's sphere; the planets ride on spinning groups (orbits) and spin on
their own axes; the moon's orbit is a group inside the earth's system, so it circles the earth
as the earth circles the sun; the comet's nucleus and tail are one group on a closed Bézier
loop with `align`, so the tail trails behind.

![The solar system at t = 0](images/solar-system-t0.png)
![The solar system at t = 6](images/solar-system-t6.png)
![The solar system at t = 12](images/solar-system-t12.png)

`shadelab render showcase --size 640x360 --time 2`: every lighting model three times, left to
right constant, Lambert, Phong, Blinn-Phong, Cook-Torrance, Strauss, Ward and
Ashikhmin-Shirley, on teapots (back, every other one spinning), tori (middle, all spinning) and
cylinders, cones and icospheres (front, in Phong, Gouraud and flat shading).

![Every lighting model on the new meshes](images/showcase.png)

`shadelab render vase --size 640x360 --time T` for T = 0 and 2: the project's own sample model,
a fluted vase turned on a lathe by scripts/make-vase.py (scenes/models/vase.obj, compiled into
the binary like the images). The file has no normals: on the left it is loaded as it is, so
every face gets its face normal and the facets show; on the right with `"normals": "smooth"`,
angle-weighted vertex normals with a 30 degree crease, so the body is smooth and the rim and
the foot, at 90 degrees, stay sharp. Both spin at 18 degrees a second: at t = 2 the flutes have
turned by 36 degrees.

![The vase at t = 0: faceted and smooth normals](images/vase-t0.png)
![The vase at t = 2, turned by 36 degrees](images/vase-t2.png)

`shadelab render models --size 640x360`: the project's own models drawn with their own
materials. On the left the crate, `scenes/models/crate.obj` (written by
scripts/make-obj-models.py): one OBJ file of two parts, `sides` with the material `planks`
(textured by `map_Kd crate.png`) and `lid` with `iron` (dark, with a tight highlight, `Ns 90`),
both from its `crate.mtl`, so the scene gives it no material at all; each part is an object of
its own, `crate/sides` and `crate/lid`, which `shadelab pick` reports. On the right the vase, with
the scene's glaze and smooth normals.

![The models scene: the crate with its two materials beside the vase](images/models-scene.png)

A viewer screenshot after a right click planted a tree in the forest (made under Xvfb, not by
this script, since it needs a window):
`shadelab view forest --size 640x360 --frames 6 --input plant.txt --screenshot viewer-planted.png`
with `plant.txt` holding `2 click 320 250 right` and `3 click 320 250`: the new tree stands in
the clearing, selected, so outlined in orange.

![The forest in the viewer after a right click planted a tree](images/viewer-planted.png)

## The lecture's pitfalls, each beside its fix

`shadelab pitfalls -o pitfalls` renders each mistake for real, through the teaching paths of
the renderer (render/Teaching.h) and the camera's projection override, beside the same scene
done right. The command also writes [an index page](images/pitfalls/index.html).

MD
    pitfall_sections
} >"$tmp/gallery.md"

rm -rf "$images/pitfalls"
mv "$tmp/pitfalls" "$images/pitfalls"
for f in compare-grid.png models.png compare-slide.png sweep-phong-h.png \
    sweep-cook-torrance-roughness.png shininess.svg shininess.png lobe-isotropic.png lobe-anisotropic.png \
    scene-lights.png scene-textures.png scene-materials.png sky-light.png forest.png forest-night.png solar-system-t0.png \
    solar-system-t6.png solar-system-t12.png showcase.png vase-t0.png vase-t2.png models-scene.png; do
    mv "$tmp/$f" "$images/$f"
done
mv "$tmp/gallery.md" "$root/docs/gallery.md"
echo "figures: wrote docs/gallery.md and its images in docs/images/"
