#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The scaling table of docs/performance.md: frame time against object count, optimised and
# naive in the same run. N small spheres (1 to 10 000) on a grid that fills the view, and the
# same N with nine in ten behind the camera. Usage: scripts/bench-scaling.sh [build/shadelab]
set -euo pipefail
shadelab=${1:-build/shadelab}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# 10 000 spheres of 2880 triangles are 28.8 M, over the loader's default budget of 20 M
# (docs/security.md): this bench asks for them on purpose.
export SHADELAB_MAX_TRIANGLES=40000000

python3 - "$dir" <<'PY'
import json, math, sys
out = sys.argv[1]
for n in (1, 10, 100, 1000, 10000):
    for outside in (False, True):
        inside = n // 10 if outside else n  # 1 sphere "outside": none in view
        k = max(1, math.ceil(math.sqrt(max(inside, 1))))
        # The view at z = -30 spans about +-27.7 by +-15.6 (fovY 60, 16:9).
        sx, sy = 50.0 / k, 28.0 / k
        r = min(1.0, 0.4 * min(sx, sy))
        objects = []
        for i in range(n):
            j = i if i < inside else i - inside
            x = -25 + sx * (j % k + 0.5) if k > 1 else 0.0
            y = -14 + sy * (j // k + 0.5) if k > 1 else 0.0
            z = -30.0 if i < inside else 30.0
            objects.append({"mesh": "sphere", "material": "blue",
                            "transform": [{"translate": [x, y, z]}, {"scale": r}]})
        name = "spheres-%d%s" % (n, "-outside" if outside else "")
        scene = {"format": 1, "name": name, "size": [1280, 720],
                 "camera": {"eye": [0, 0, 0], "target": [0, 0, -1], "fovY": 60,
                            "near": 0.1, "far": 100},
                 "lights": [{"type": "directional", "direction": [-0.3, -0.5, -1]}],
                 "materials": {"blue": {"model": "phong", "rd": [0.385, 0.647, 0.812],
                                        "rs": 1, "h": 40}},
                 "objects": objects}
        json.dump(scene, open("%s/%s.json" % (out, name), "w"))
PY

echo "| spheres | in view | optimised ms | naive ms | naive/optimised |"
echo "|---:|---:|---:|---:|---:|"
for n in 1 10 100 1000 10000; do
    for suffix in "" "-outside"; do
        line=$("$shadelab" bench --scene "$dir/spheres-$n$suffix.json" --repetitions 3 \
            --min-time 0.1 | tail -n 1)
        # "NAME WxH: median A ms, naive B ms, naive/optimised R"
        read -r fast slow ratio < <(echo "$line" |
            sed -E 's/.*median ([0-9.]+) ms, naive ([0-9.]+) ms, naive\/optimised ([0-9.]+).*/\1 \2 \3/')
        inview=$n
        [[ -n $suffix ]] && inview=$((n / 10))
        echo "| $n | $inview | $fast | $slow | $ratio |"
    done
done
