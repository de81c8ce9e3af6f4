#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Draws docs/images/hair_schedules_strip.png for the README: the raster_keys
# golden case's interval with the wind (windSpeed 400) under the two
# convergence schedules, frames 1, 3, ..., 13: top row Blend (its 'wind'
# variant), bottom row Late (thesis) (its 'late_wind' variant). Input: the
# case's outputs (ctest -R golden.HairInbetween.raster_keys).
#   python3 plugins/HairInbetween/make_schedule_strip.py build/test_output
import os
import sys

from strip import over_background, rgba, ruled_strip, write_png

out_dir = sys.argv[1] if len(sys.argv) > 1 else "build/test_output"
case_out = os.path.join(out_dir, "golden/HairInbetween/raster_keys")
here = os.path.dirname(os.path.abspath(__file__))

rows = []
for variant in ("wind", "late_wind"):
    tiles = []
    for f in range(1, 14, 2):
        tile = over_background(rgba(os.path.join(case_out, variant, f"out.{f:04d}.exr"), "hair."), (0.93, 0.93, 0.9))
        tiles.append(tile)
    rows.append(tiles)
write_png(ruled_strip(rows), os.path.normpath(os.path.join(here, "../../docs/images/hair_schedules_strip.png")))
