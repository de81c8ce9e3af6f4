#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Draws docs/images/hair_forked_strip.png for the README: a forked lock
# (tests/data/hair/forked, thesis Fig. 3-11). Top row: the one_key_forked
# golden case, one key in a wind of 300 px/s, frames 1, 3, 6, 9, 12 and 16;
# bottom row: the forked_keys case, the in-betweens from key 1 to key 13,
# frames 1, 3, 5, 7, 9 and 13. Input: the cases' outputs
# (ctest -R "golden.HairInbetween.(one_key_forked|forked_keys)").
#   python3 plugins/HairInbetween/make_forked_strip.py build/test_output
import os
import sys

from strip import over_background, rgba, ruled_strip, write_png

out_dir = sys.argv[1] if len(sys.argv) > 1 else "build/test_output"
here = os.path.dirname(os.path.abspath(__file__))

rows = []
for case, frames in (("one_key_forked", (1, 3, 6, 9, 12, 16)), ("forked_keys", (1, 3, 5, 7, 9, 13))):
    tiles = []
    for f in frames:
        path = os.path.join(out_dir, "golden/HairInbetween", case, f"out.{f:04d}.exr")
        tile = over_background(rgba(path, "hair."), (0.93, 0.93, 0.9))
        tiles.append(tile)
    rows.append(tiles)
write_png(ruled_strip(rows), os.path.normpath(os.path.join(here, "../../docs/images/hair_forked_strip.png")))
