#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Draws docs/images/hair_one_key_strip.png for the README: the
# one_key_moving_head golden case's frames 1, 5, 9, 13, 17, 21, 27 and 48
# (one key, the head keyed 30 px right over frames 1-13, then still) over a
# light background, the head (the anchor) marked in red on each, its path
# so far in grey. Input: the golden case's outputs
# (ctest -R golden.HairInbetween.one_key_moving_head).
#   python3 plugins/HairInbetween/make_one_key_strip.py build/test_output
import sys

import numpy as np

from strip import over_background, rgba, write_png

out_dir = sys.argv[1] if len(sys.argv) > 1 else "build/test_output"
shown = [1, 5, 9, 13, 17, 21, 27, 48]


def head_x(f):  # the case's keyed anchor: 82 -> 112 px over frames 1-13
    return 82 + 30 * min(1.0, (f - 1) / 12)


tiles = []
for f in shown:
    img = over_background(rgba(f"{out_dir}/golden/HairInbetween/one_key_moving_head/out.{f:04d}.exr", "hair."),
                          (0.93, 0.93, 0.9))
    h = img.shape[0]
    r = h - 140  # the anchor's y (140 px, y up)
    img[r, int(head_x(1)):int(head_x(f)) + 1] = (0.6, 0.6, 0.6)
    c = int(round(head_x(f)))
    img[max(r - 2, 0):r + 3, c - 2:c + 3] = (0.9, 0.1, 0.1)
    img[:, -1] = 0.5
    tiles.append(img)
write_png(np.concatenate(tiles, axis=1), "docs/images/hair_one_key_strip.png")
