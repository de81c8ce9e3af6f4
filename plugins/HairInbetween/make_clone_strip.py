#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Draws docs/images/hair_clone_strip.png for the README: the clone_motion
# golden case's reference (top row: tests/data/hair/reference, another
# character's lock in a gust) and its result (bottom row: the two locks of
# key frame 1 driven by the torques measured on it), frames 1, 3, ..., 23,
# over a light background. Input: the case's outputs
# (ctest -R golden.HairInbetween.clone_motion).
#   python3 plugins/HairInbetween/make_clone_strip.py build/test_output
import os
import sys

import numpy as np

from strip import over_background, rgba, write_png

out_dir = sys.argv[1] if len(sys.argv) > 1 else "build/test_output"
case_out = os.path.join(out_dir, "golden/HairInbetween/clone_motion")
here = os.path.dirname(os.path.abspath(__file__))
reference = os.path.join(here, "../../tests/data/hair/reference")
BACKGROUND = 0.92

rows = []
for pattern, layer in ((os.path.join(reference, "ref.%04d.exr"), ""), (os.path.join(case_out, "out.%04d.exr"), "hair.")):
    tiles = []
    for f in range(1, 25, 2):
        tile = over_background(rgba(pattern % f, layer), BACKGROUND)
        tile[:, -1] = 0.75  # a thin grey rule between frames
        tiles.append(tile)
    rows.append(np.concatenate(tiles, axis=1))
dst = os.path.join(here, "../../docs/images/hair_clone_strip.png")
write_png(np.concatenate(rows, axis=0), os.path.normpath(dst))
