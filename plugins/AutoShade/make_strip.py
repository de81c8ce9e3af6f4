#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Draws docs/images/autoshade_morevna.png for the README: lines, flats, the
# orientation map (vectors), the normals (N, as 0.5 + 0.5 N) and the shaded
# result of the README's plain call on the Morevna head, cropped to the head,
# side by side over white. Run the plain call first, then:
#   python3 plugins/AutoShade/make_strip.py out.exr [docs/images/autoshade_morevna.png]
# (out.exr from: celfx head45_flats.png --fx org.celfx.AutoShade
#  --clip Lines=head45_lines_only.png -o out.exr, in tests/data/lineart/morevna_saha_head45)
import os
import sys

import numpy as np
import OpenImageIO as oiio

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "..", "tests", "data", "lineart", "morevna_saha_head45")
HEIGHT = 240  # of each panel, in pixels
GAP = 6       # black separator


def read(path):
    buf = oiio.ImageBuf(path)
    if buf.has_error:
        sys.exit(f"{path}: {buf.geterror()}")
    return buf


def layer(buf, prefix, channels):
    names = list(buf.spec().channelnames)
    px = buf.get_pixels(oiio.FLOAT, buf.roi_full)
    return np.stack([px[:, :, names.index(f"{prefix}.{c}")] for c in channels], axis=-1)


def to_srgb(linear):
    a = np.clip(linear, 0.0, 1.0)
    return np.where(a <= 0.0031308, 12.92 * a, 1.055 * np.power(a, 1 / 2.4) - 0.055)


def over_white(rgb, alpha):
    """Straight rgb (display-referred) over white by alpha."""
    a = np.clip(alpha, 0.0, 1.0)[..., None]
    return rgb * a + (1.0 - a)


def main():
    exr = sys.argv[1] if len(sys.argv) > 1 else "out.exr"
    dst = sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "..", "..", "docs", "images", "autoshade_morevna.png")
    out = read(exr)
    flats = read(os.path.join(DATA, "head45_flats.png")).get_pixels(oiio.FLOAT)
    lines = read(os.path.join(DATA, "head45_lines_only.png")).get_pixels(oiio.FLOAT)

    shaded = layer(out, "shaded", "RGBA")
    alpha = shaded[..., 3]
    unpremult = shaded[..., :3] / np.maximum(alpha, 1e-6)[..., None]
    vectors = layer(out, "vectors", "RGBA")
    normals = layer(out, "N", "XYZ")
    inside = np.maximum(flats[..., 3], lines[..., 3])

    panels = [
        over_white(np.zeros_like(lines[..., :3]), lines[..., 3]),
        over_white(flats[..., :3], flats[..., 3]),
        over_white(np.clip(vectors[..., :3] / np.maximum(vectors[..., 3], 1e-6)[..., None], 0, 1), vectors[..., 3]),
        over_white(np.clip(0.5 + 0.5 * normals, 0, 1), (np.abs(normals).sum(axis=-1) > 0) * flats[..., 3]),
        over_white(to_srgb(unpremult), alpha),
    ]
    rows, cols = np.nonzero(inside > 0)
    pad = 20
    r0, r1 = max(rows.min() - pad, 0), min(rows.max() + pad, inside.shape[0])
    c0, c1 = max(cols.min() - pad, 0), min(cols.max() + pad, inside.shape[1])
    width = int(round((c1 - c0) * HEIGHT / (r1 - r0)))
    strip = []
    for i, p in enumerate(panels):
        crop = oiio.ImageBuf(np.ascontiguousarray(p[r0:r1, c0:c1], dtype=np.float32))
        small = oiio.ImageBufAlgo.resize(crop, roi=oiio.ROI(0, width, 0, HEIGHT, 0, 1, 0, 3))
        strip.append(small.get_pixels(oiio.FLOAT))
        if i + 1 < len(panels):
            strip.append(np.zeros((HEIGHT, GAP, 3), np.float32))
    img = oiio.ImageBuf(np.ascontiguousarray(np.concatenate(strip, axis=1)))
    if not img.write(dst, oiio.UINT8):
        sys.exit(f"{dst}: {img.geterror()}")
    print(f"wrote {dst}")


if __name__ == "__main__":
    main()
