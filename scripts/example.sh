#!/usr/bin/env bash
# The README's first command: installs the dependencies, builds celfx and its
# bundles, and runs the main job on the bundled example, writing a multi-layer
# EXR per frame and PNG previews under out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh build -DCMAKE_BUILD_TYPE=Release -DCELFX_BUILD_TESTS=OFF
mkdir -p out/example
# Eight frames of a walk cycle (SuperTux, see tests/data/SOURCES.md); `@` is
# one digit of the frame number.
./build/bin/celfx tests/data/characters/tux_walk/walk-@.png \
  --fx org.celfx.Blur size=2,2 \
  -o out/example/tux_blur.####.exr --preview out/example/tux_blur.####.png
echo "example: multi-layer EXRs and PNG previews are in $(pwd)/out/example/"
