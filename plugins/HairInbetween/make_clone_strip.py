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
import OpenImageIO as oiio

out_dir = sys.argv[1] if len(sys.argv) > 1 else "build/test_output"
case_out = os.path.join(out_dir, "golden/HairInbetween/clone_motion")
here = os.path.dirname(os.path.abspath(__file__))
reference = os.path.join(here, "../../tests/data/hair/reference")
BACKGROUND = 0.92


def rgba(path, layer):
    """The layer's premultiplied RGBA over the file's display window."""
    buf = oiio.ImageBuf(path)
    names = list(buf.spec().channelnames)
    idx = [names.index(layer + c) for c in "RGBA"]
    return buf.get_pixels(oiio.FLOAT, buf.roi_full)[..., idx]


def over_background(a):
    return a[..., :3] + (1 - a[..., 3:4]) * BACKGROUND


rows = []
for pattern, layer in ((os.path.join(reference, "ref.%04d.exr"), ""), (os.path.join(case_out, "out.%04d.exr"), "hair.")):
    tiles = []
    for f in range(1, 25, 2):
        tile = over_background(rgba(pattern % f, layer))
        tile[:, -1] = 0.75  # a thin grey rule between frames
        tiles.append(tile)
    rows.append(np.concatenate(tiles, axis=1))
strip = np.ascontiguousarray(np.concatenate(rows, axis=0), dtype=np.float32)
dst = os.path.join(here, "../../docs/images/hair_clone_strip.png")
out = oiio.ImageBuf(oiio.ImageSpec(strip.shape[1], strip.shape[0], 3, oiio.UINT8))
out.set_pixels(oiio.ROI(), strip)
if not out.write(dst):
    sys.exit("cannot write " + dst + ": " + out.geterror())
print("wrote", os.path.normpath(dst))
