#!/usr/bin/env bash
# The suite's example, chained as the compositing step it replaces:
#   1. line art + flats (the Morevna head, CC0) through AutoShade: shade and
#      highlights from the drawing alone;
#   2. the shaded character through ShadowCaster over a plate (the meadow):
#      its cast shadow on the ground, composited;
#   3. two hair keys (frames 1 and 13) through HairInbetween: the 11
#      in-betweens by simulation.
# Each step writes multi-layer EXRs and PNG previews.
#
#   example_run.sh [CELFX [DATA [OUT]]]
# runs it with CELFX (default: ../bin/celfx beside this script, the release's
# layout) on the files of DATA (default: data/ beside it; in the source tree,
# tests/data) into OUT (default: ./out/example). scripts/example.sh runs it in
# the build tree; the release carries it as example/example.sh with its inputs.
#   example_run.sh --inputs
# prints the files of DATA it reads (scripts/package.sh copies those).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
inputs=(
  SOURCES.md
  lineart/morevna_saha_head45/LICENSE.morevna-characters.txt
  lineart/morevna_saha_head45/head45_flats_480x270.png
  lineart/morevna_saha_head45/head45_lines_480x270.png
  backgrounds/small/meadow_480x270.png
  hair/keys.0001.exr
  hair/keys.0013.exr
)
if [ "${1:-}" = "--inputs" ]; then
  printf '%s\n' "${inputs[@]}"
  exit 0
fi
celfx="${1:-$here/../bin/celfx}"
data="${2:-$here/data}"
out="${3:-$PWD/out/example}"
mkdir -p "$out"
head="$data/lineart/morevna_saha_head45"

# 1 + 2 in one chain: ShadowCaster's Source is AutoShade's shaded output.
"$celfx" "$head/head45_flats_480x270.png" \
  --fx org.celfx.AutoShade --clip "Lines=$head/head45_lines_480x270.png" \
  --fx org.celfx.ShadowCaster lightAzimuth=-35 lightElevation=35 blur=3 opacity=0.7 \
       --clip "Background=$data/backgrounds/small/meadow_480x270.png" \
  -o "$out/character.exr" \
  --preview "shaded=$out/shaded.png" --preview "shadow=$out/shadow.png" --preview "comp=$out/comp.png"

# 3: keys only at frames 1 and 13 (the others are absent).
"$celfx" "$data/hair/keys.####.exr" --frames 1-13 --fx org.celfx.HairInbetween \
  -o "$out/hair.####.exr" --preview "hair=$out/hair.####.png"

echo "example: character.exr (AutoShade's layers, then ShadowCaster's shadow and comp over the plate),"
echo "         hair.0001-0013.exr (HairInbetween) and PNG previews are in $out/"
