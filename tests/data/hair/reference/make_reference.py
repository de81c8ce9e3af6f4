#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Makes HairInbetween's Clone motion reference (made by the project, CC0):
# 24 frames of one long lock of another character, hanging from the top of
# a 160x144 frame and swaying in a gust: the lock's direction at arc length
# s (fraction u = s / length) is
#   a(u, t) = sway(t) + lag(t) * u + flutter(t, u) * u
# with the tip lagging the root (a wave travelling down the lock), drawn as
# make_keys.py draws keys (grey fill, dark outline, 4x4 supersampled,
# premultiplied RGBA, half float).
#   ref.0001.exr .. ref.0024.exr
# Run: python3 make_reference.py (needs numpy and OpenImageIO's Python module).
import math
import os

import numpy as np
import OpenImageIO as oiio

W, H, SS = 160, 144, 4
FILL = np.array([0.55, 0.55, 0.60])
LINE = np.array([0.10, 0.10, 0.12])
ROOT = (80.0, 10.0)
LENGTH, WIDTH, N = 112.0, 15.0, 160
PERIOD = 16.0  # frames of one sway


def direction(u, t):
    phase = 2 * math.pi * t / PERIOD
    ramp = 1 - math.exp(-t / 2.5)  # at rest on frame 1, the gust builds up
    sway = 0.55 * ramp * math.sin(phase)
    lag = 0.45 * ramp * math.sin(phase - 1.2)
    flutter = 0.12 * ramp * math.sin(2 * math.pi * (t / 5.0 - 1.5 * u))
    return sway + lag * u + flutter * u


def lock(t):
    pts, hw = [], []
    p = np.array(ROOT, float)
    step = LENGTH / N
    for i in range(N + 1):
        u = i / N
        pts.append(p.copy())
        hw.append(0.5 * WIDTH * (1 - u) + 0.3)
        a = direction(u, t)
        p = p + step * np.array([math.sin(a), math.cos(a)])  # y down: 0 hangs straight down
    return np.array(pts), np.array(hw)


def render(pts, hw, path, line_w=1.6):
    ys, xs = np.mgrid[0:H * SS, 0:W * SS]
    px, py = (xs + 0.5) / SS, (ys + 0.5) / SS
    rel = np.full(px.shape, 1e9)
    for (cx, cy), r in zip(pts, hw):
        rel = np.minimum(rel, np.hypot(px - cx, py - cy) - r)
    shape = rel <= 0
    outline = shape & (rel > -line_w)
    col = np.where(outline[..., None], LINE, FILL)
    rgba = np.concatenate([col * shape[..., None], shape[..., None].astype(float)], axis=2)
    small = rgba.reshape(H, SS, W, SS, 4).mean(axis=(1, 3)).astype(np.float32)
    spec = oiio.ImageSpec(W, H, 4, "half")
    spec.channelnames = ("R", "G", "B", "A")
    spec.attribute("compression", "zip")
    out = oiio.ImageOutput.create(path)
    out.open(path, spec)
    out.write_image(small)
    out.close()


here = os.path.dirname(os.path.abspath(__file__))
for f in range(1, 25):
    render(*lock(f - 1), os.path.join(here, "ref.%04d.exr" % f))
