#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Makes HairInbetween's multi-layer test keys (made by the project, CC0) from
# keys.0001.exr and keys.0013.exr (make_keys.py): each lock of a key (a
# connected region of its alpha, grown from the lock's root) becomes one
# named layer, premultiplied RGBA, beside the main RGBA (the whole key):
#   layered/keys.0001.exr, layered/keys.0013.exr
#       channels R G B A, fringe.left.{R,G,B,A} (the left lock),
#       lock1.{R,G,B,A} (the right lock), in that (stacking) order
#   layered/missing.0001.exr (= layered/keys.0001.exr),
#   layered/missing.0013.exr: key B without the layer fringe.left
#   layered/lockonly.0001.exr, layered/lockonly.0013.exr: keys.* without the
#       main RGBA (only the two lock layers), as a painting program that
#       exports one layer per lock writes them
# Run: python3 make_layered.py in tests/data/hair (numpy and OpenImageIO).
import os

import numpy as np
import OpenImageIO as oiio

ROOTS = [(58, 14), (104, 14)]  # make_keys.py's roots (x, row from the top)


def read(path):
    inp = oiio.ImageInput.open(path)
    px = np.asarray(inp.read_image(oiio.FLOAT), dtype=np.float32)
    inp.close()
    return px  # rows from the top, R G B A


def region(alpha, seed):
    """The 8-connected region of alpha > 0 holding the ink nearest seed."""
    ink = alpha > 0
    ys, xs = np.nonzero(ink)
    k = np.argmin((xs - seed[0]) ** 2 + (ys - seed[1]) ** 2)
    m = np.zeros_like(ink)
    m[ys[k], xs[k]] = True
    while True:
        g = m.copy()
        g[1:, :] |= m[:-1, :]
        g[:-1, :] |= m[1:, :]
        g[:, 1:] |= g[:, :-1].copy()
        g[:, :-1] |= g[:, 1:].copy()
        g &= ink
        if (g == m).all():
            return m
        m = g


def write(path, main, layers):
    """`main` RGBA (None: no main layer) and the named RGBA layers."""
    h, w, _ = (main if main is not None else layers[0][1]).shape
    names = ["R", "G", "B", "A"] if main is not None else []
    planes = [main] if main is not None else []
    for name, px in layers:
        names += [name + "." + c for c in "RGBA"]
        planes.append(px)
    spec = oiio.ImageSpec(w, h, len(names), "half")
    spec.channelnames = tuple(names)
    spec.attribute("compression", "zip")
    out = oiio.ImageOutput.create(path)
    out.open(path, spec)
    out.write_image(np.concatenate(planes, axis=2))
    out.close()


def split(key):
    left = region(key[..., 3], ROOTS[0])
    right = region(key[..., 3], ROOTS[1])
    assert not (left & right).any() and ((left | right) == (key[..., 3] > 0)).all()
    return key * left[..., None], key * right[..., None]


os.makedirs("layered", exist_ok=True)
for f in (1, 13):
    key = read("keys.%04d.exr" % f)
    left, right = split(key)
    write("layered/keys.%04d.exr" % f, key, [("fringe.left", left), ("lock1", right)])
    write("layered/lockonly.%04d.exr" % f, None, [("fringe.left", left), ("lock1", right)])
    if f == 1:
        write("layered/missing.0001.exr", key, [("fringe.left", left), ("lock1", right)])
    else:
        write("layered/missing.0013.exr", right, [("lock1", right)])
