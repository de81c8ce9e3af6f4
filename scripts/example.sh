#!/usr/bin/env bash
# The README's first command: installs the dependencies, builds celfx and its
# bundles, and runs the suite's example (scripts/example_run.sh: AutoShade ->
# ShadowCaster over a plate, and HairInbetween), writing multi-layer EXRs and
# PNG previews under out/example/. The release runs the same script as
# example/example.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh build -DCMAKE_BUILD_TYPE=Release -DCELFX_BUILD_TESTS=OFF
bash scripts/example_run.sh build/bin/celfx tests/data out/example
