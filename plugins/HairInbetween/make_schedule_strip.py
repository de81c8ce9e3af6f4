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

import numpy as np

from strip import over_background, rgba, write_png

out_dir = sys.argv[1] if len(sys.argv) > 1 else "build/test_output"
case_out = os.path.join(out_dir, "golden/HairInbetween/raster_keys")
here = os.path.dirname(os.path.abspath(__file__))

rows = []
for variant in ("wind", "late_wind"):
    tiles = []
    for f in range(1, 14, 2):
        tile = over_background(rgba(os.path.join(case_out, variant, f"out.{f:04d}.exr"), "hair."), (0.93, 0.93, 0.9))
        tile[:, -1] = 0.5  # a thin grey rule between frames
        tiles.append(tile)
    row = np.concatenate(tiles, axis=1)
    row[-1, :] = 0.5
    rows.append(row)
write_png(np.concatenate(rows, axis=0), os.path.normpath(os.path.join(here, "../../docs/images/hair_schedules_strip.png")))
