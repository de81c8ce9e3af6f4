# SPDX-License-Identifier: Apache-2.0
# What the README strips' scripts (make_strip.py, make_clone_strip.py,
# make_one_key_strip.py, make_schedule_strip.py, make_collider_strip.py,
# make_forked_strip.py) share: a layer's RGBA over the display window, over
# a light background, and the tiles joined and written as an 8-bit PNG.
import sys

import numpy as np
import OpenImageIO as oiio


def rgba(path, layer=""):
    """The layer's premultiplied RGBA over the file's display window (the
    data window of a node's output is its ink)."""
    buf = oiio.ImageBuf(path)
    names = list(buf.spec().channelnames)
    idx = [names.index(layer + c) for c in "RGBA"]
    return buf.get_pixels(oiio.FLOAT, buf.roi_full)[..., idx]


def over_background(a, background):
    """Premultiplied RGBA over a flat colour (a grey level or an RGB triple)."""
    return a[..., :3] + (1 - a[..., 3:4]) * np.asarray(background)


def ruled_strip(rows, rule=0.5):
    """Rows of tiles (RGB arrays of one size) joined into one image, a thin
    grey rule at each tile's right edge and under each row."""
    joined = []
    for tiles in rows:
        for tile in tiles:
            tile[:, -1] = rule
        row = np.concatenate(tiles, axis=1)
        row[-1, :] = rule
        joined.append(row)
    return np.concatenate(joined, axis=0)


def write_png(strip, path):
    """A float RGB image (clipped to 0..1) as an 8-bit PNG."""
    strip = np.ascontiguousarray(np.clip(strip, 0, 1), dtype=np.float32)
    out = oiio.ImageBuf(oiio.ImageSpec(strip.shape[1], strip.shape[0], 3, oiio.UINT8))
    out.set_pixels(oiio.ROI(), strip)
    if not out.write(path):
        sys.exit("cannot write " + path + ": " + out.geterror())
    print("wrote", path, strip.shape)
