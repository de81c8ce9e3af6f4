#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Draws docs/images/hair_collider_strip.png for the README: the collider_wind
# golden case, frames 1, 4, 8, 10, 12 and 16 of one key in a wind of
# 400 px/s: top row without the Collider (its 'no_collider' variant), bottom
# row with the disc (light blue) as the Collider. Input: the case's outputs
# (ctest -R golden.HairInbetween.collider_wind).
#   python3 plugins/HairInbetween/make_collider_strip.py build/test_output
import os
import sys

import numpy as np

from strip import over_background, rgba, ruled_strip, write_png

out_dir = sys.argv[1] if len(sys.argv) > 1 else "build/test_output"
case_out = os.path.join(out_dir, "golden/HairInbetween/collider_wind")
here = os.path.dirname(os.path.abspath(__file__))
disc = rgba(os.path.join(here, "../../tests/data/hair/collider/disc.exr"))[..., 3:4] > 0.5

rows = []
for variant in ("no_collider", ""):
    tiles = []
    for f in (1, 4, 8, 10, 12, 16):
        background = np.where(disc, (0.62, 0.74, 0.92), (0.93, 0.93, 0.9))
        tile = over_background(rgba(os.path.join(case_out, variant, f"out.{f:04d}.exr"), "hair."), background)
        tiles.append(tile)
    rows.append(tiles)
write_png(ruled_strip(rows), os.path.normpath(os.path.join(here, "../../docs/images/hair_collider_strip.png")))
