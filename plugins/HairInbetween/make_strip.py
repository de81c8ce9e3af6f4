#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Draws docs/images/hair_strip.png for the README: the raster_keys golden
# case's frames 1, 3, ..., 13 (key A, in-betweens, key B) over a light
# background, with each lock's joints (the skeleton's linkage, simulated)
# and deformed mesh outline drawn over. Inputs: the golden case's outputs
# (ctest -R golden.HairInbetween.raster_keys) and the frames the glue test
# writes (ctest -R HairGlue.DataKeysSkeletonsAndFrames).
#   python3 plugins/HairInbetween/make_strip.py build/test_output
import json
import sys

import numpy as np

from strip import over_background, rgba, write_png

out_dir = sys.argv[1] if len(sys.argv) > 1 else "build/test_output"
frames = json.load(open(f"{out_dir}/hair_inbetween_frames.json"))
H = frames["height"]
shown = [1, 3, 5, 7, 9, 11, 13]
tiles = []


def line(img, p, q, col):
    n = int(max(abs(q[0] - p[0]), abs(q[1] - p[1])) * 2) + 1
    for t in np.linspace(0, 1, n):
        x, y = p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])
        r, c = int(H - y), int(x)
        if 0 <= r < img.shape[0] and 0 <= c < img.shape[1]:
            img[r, c] = col


for f in shown:
    img = over_background(rgba(f"{out_dir}/golden/HairInbetween/raster_keys/out.{f:04d}.exr", "hair."), (0.93, 0.93, 0.9))
    for lock in frames["locks"]:
        fr = lock["frames"][f - 1]
        c = fr["contour"]
        for i in range(len(c)):
            line(img, c[i], c[(i + 1) % len(c)], (0.2, 0.45, 0.9))
        j = fr["joints"]
        for i in range(len(j) - 1):
            line(img, j[i], j[i + 1], (1.0, 0.85, 0.1))
        for p in j:
            r, cc = int(H - p[1]), int(p[0])
            img[max(r - 1, 0):r + 2, max(cc - 1, 0):cc + 2] = (0.9, 0.1, 0.1)
    img[:, -1] = 0.5
    tiles.append(img)
write_png(np.concatenate(tiles, axis=1), "docs/images/hair_strip.png")
