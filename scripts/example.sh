#!/usr/bin/env bash
# The README's first command: installs the dependencies, builds celfx and its
# bundles, and runs the main job on the bundled example, writing a multi-layer
# EXR per frame and PNG previews under out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh build -DCMAKE_BUILD_TYPE=Release -DCELFX_BUILD_TESTS=OFF
mkdir -p out/example
# Eight frames of a walk cycle (SuperTux, see tests/data/SOURCES.md) crossing
# a road: ShadowCaster casts the character's shadow onto the plate. `@` is
# one digit of the frame number.
./build/bin/celfx tests/data/characters/tux_walk_720p/walk-@.png \
  --fx org.celfx.ShadowCaster lightAzimuth=-35 lightElevation=35 blur=5 simplify=3 opacity=0.75 \
  --clip Background=tests/data/backgrounds/bg_meadow.jpg \
  -o out/example/shadow.####.exr --preview comp=out/example/comp.####.png \
  --preview shadow=out/example/shadow.####.png
echo "example: multi-layer EXRs (rgba, shadow, character, comp) and PNG previews are in $(pwd)/out/example/"
