#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Makes the HairInbetween Collider test matte (made by the project, CC0): a
# disc to the right of the test keys' locks (../keys.0001.exr, 160x144), in
# the way of the right lock when a wind to +x swings it, as RGBA half float
# with the disc in every channel (the node reads alpha). Pixel centres
# inside the circle are 1, others 0 (a hard matte: the distances the tests
# state are then the circle's to within half a pixel).
#   disc.exr  centre (132, 96) in canonical pixels (y up), radius 20
# Run: python3 make_collider.py (needs numpy and OpenImageIO's Python module).
import os

import numpy as np
import OpenImageIO as oiio

W, H = 160, 144
CX, CY, R = 132.0, 96.0, 20.0


def main():
    ys, xs = np.mgrid[0:H, 0:W]
    # Row 0 of the file is the top: canonical y = H - 1 - row.
    inside = ((xs + 0.5 - CX) ** 2 + (H - 1 - ys + 0.5 - CY) ** 2) < R * R
    px = np.repeat(inside[:, :, None], 4, axis=2).astype(np.float32)
    spec = oiio.ImageSpec(W, H, 4, oiio.HALF)
    spec.channelnames = ("R", "G", "B", "A")
    spec.attribute("compression", "zip")
    out = oiio.ImageOutput.create(os.path.join(os.path.dirname(os.path.abspath(__file__)), "disc.exr"))
    out.open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "disc.exr"), spec)
    out.write_image(px)
    out.close()


if __name__ == "__main__":
    main()
