#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Makes the HairInbetween test keys (made by the project, CC0): two hair
# locks hanging from a head line at the top of a 160x144 frame, drawn as
# tapered strands with a dark outline over a brown fill (antialiased by 4x4
# supersampling, premultiplied RGBA, half float).
#   keys.0001.exr  key A: both locks hanging, gently curved
#   keys.0013.exr  key B: both locks blown to the right (about 40 degrees)
#   bad/line.0001.exr, bad/line.0005.exr: key B's second lock is a 1 px line
#   bad/extra.0001.exr, bad/extra.0005.exr: key B has a third lock
# Run: python3 make_keys.py (needs numpy and OpenImageIO's Python module);
# make_forked.py draws with its strand(), draw() and render().
import math
import os

import numpy as np
import OpenImageIO as oiio

W, H, SS = 160, 144, 4
FILL = np.array([0.45, 0.25, 0.12])
LINE = np.array([0.08, 0.04, 0.03])


def strand(root, angle0, bend, length=100.0, width=13.0, n=200):
    """Centre points and half widths of a strand: direction angle (from
    straight down, positive towards +x) angle0 + bend * s / length."""
    pts, hw = [], []
    p = np.array(root, float)
    step = length / n
    for i in range(n + 1):
        s = i * step
        pts.append(p.copy())
        hw.append(0.5 * width * (1 - s / length) + 0.3)
        a = angle0 + bend * s / length
        p = p + step * np.array([math.sin(a), math.cos(a)])
    return np.array(pts), np.array(hw)


def draw(canvas_a, canvas_c, pts, hw, line_w=1.6):
    ys, xs = np.mgrid[0:H * SS, 0:W * SS]
    px = (xs + 0.5) / SS
    py = (ys + 0.5) / SS
    dmin = np.full(px.shape, 1e9)
    rel = np.full(px.shape, 1e9)
    for (cx, cy), r in zip(pts, hw):
        d = np.hypot(px - cx, py - cy)
        inside = d - r
        better = inside < rel
        rel = np.where(better, inside, rel)
        dmin = np.where(better, d, dmin)
    shape = rel <= 0
    outline = shape & (rel > -line_w)
    col = np.where(outline[..., None], LINE, FILL)
    canvas_a |= shape
    canvas_c[shape] = col[shape]


def render(strands, path):
    a = np.zeros((H * SS, W * SS), bool)
    c = np.zeros((H * SS, W * SS, 3))
    for pts, hw, *rest in strands:
        draw(a, c, pts, hw, *rest)
    rgba = np.concatenate([c * a[..., None], a[..., None].astype(float)], axis=2)
    small = rgba.reshape(H, SS, W, SS, 4).mean(axis=(1, 3)).astype(np.float32)
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    spec = oiio.ImageSpec(W, H, 4, "half")
    spec.channelnames = ("R", "G", "B", "A")
    spec.attribute("compression", "zip")
    out = oiio.ImageOutput.create(path)
    out.open(path, spec)
    out.write_image(small)
    out.close()


def main():
    roots = [(58.0, 14.0), (104.0, 14.0)]
    key_a = [strand(roots[0], 0.10, -0.25), strand(roots[1], -0.05, 0.30)]
    key_b = [strand(roots[0], -0.75, 0.35, length=96), strand(roots[1], -0.70, 0.20, length=96)]
    render(key_a, "keys.0001.exr")
    render(key_b, "keys.0013.exr")

    line = strand(roots[1], -0.5, 0.0, width=0.0)
    render(key_a, "bad/line.0001.exr")
    render([key_b[0], (line[0], np.full(len(line[1]), 0.5))], "bad/line.0005.exr")
    render(key_a, "bad/extra.0001.exr")
    render(key_b + [strand((150.0, 60.0), 0.0, 0.0, length=40, width=8)], "bad/extra.0005.exr")


if __name__ == "__main__":
    main()
