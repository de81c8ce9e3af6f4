#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""AutoShade's shade on the same drawing moved, turned, scaled, or rendered
at proxy scale (issue 18 part 3): does it hold still?

The Morevna front view (tests/data/lineart/morevna_saha_head0, 1920x1080,
the plain call) is transformed with oiiotool (lines and flats alike; the
untransformed run goes through the same identity warp, so both read the same
kind of file), shaded with celfx, and the shade matte (shade.A >= 0.5) mapped
back onto the original's grid. Prints the IoU with the original's shade
inside the character (the pixels where both alphas are >= 0.5):

  translate +40,+24 px  a whole-pixel move (mapped back exactly): 1.000 expected
  rotate 6 deg          about the frame's centre (target >= 0.90)
  scale 0.8             about the frame's centre (target >= 0.90)
  proxy 0.5             --scale 0.5 against the full render box-averaged 2x2
                        (and the shade share of each)

Run on demand (about ten seconds of solves):

    python3 bench/autoshade_grid.py --celfx build/bin/celfx --plugin-path build/OFX/Plugins [-- name=value ...]
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from autoshade_artist import HEAD0, channel  # noqa: E402  (one reader for both benches)

W, H = 1920, 1080
CX, CY = W / 2, H / 2


def warp_args(matrix):
    return ["--warp:recompute_roi=0", ",".join(f"{v:g}" for v in matrix)]


def scale_matrix(k):
    # oiiotool's 3x3 is row-vector form: [x y 1] M; scaling about the centre.
    return [k, 0, 0, 0, k, 0, CX * (1 - k), CY * (1 - k), 1]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--celfx", required=True)
    ap.add_argument("--plugin-path", required=True)
    ap.add_argument("--oiiotool", default=shutil.which("oiiotool") or "oiiotool")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("params", nargs="*", help="name=value for the node (after --)")
    args = ap.parse_args()
    env = dict(os.environ, OFX_PLUGIN_PATH=args.plugin_path)
    env.pop("OCIO", None)
    flats, lines = os.path.join(HEAD0, "head0_flats.png"), os.path.join(HEAD0, "head0_lines_only.png")

    with tempfile.TemporaryDirectory() as tmp:
        def p(name):
            return os.path.join(tmp, name)

        def oiio(src, transform, dst):
            subprocess.run([args.oiiotool, src] + transform + ["-d", "float", "-o", dst], check=True)

        def shade(tag, transform, extra=()):
            oiio(flats, transform, p(tag + "_flats.exr"))
            oiio(lines, transform, p(tag + "_lines.exr"))
            out = p(tag + ".exr")
            cmd = [args.celfx, "--no-progress", "--threads", str(args.threads), *extra, p(tag + "_flats.exr"),
                   "--fx", "org.celfx.AutoShade", *args.params, "--clip", "Lines=" + p(tag + "_lines.exr"),
                   "-o", out]
            subprocess.run(cmd, env=env, check=True, capture_output=True)
            return out

        def back(path, transform, tag):
            """The shade matte and alpha of `path` mapped back by `transform`."""
            subprocess.run([args.oiiotool, path, "--ch", "shade.A,A", "--chnames", "R,G"] + transform +
                           ["-o", p(tag + "_back.exr")], check=True)
            return channel(p(tag + "_back.exr"), "R") >= 0.5, channel(p(tag + "_back.exr"), "G") >= 0.5

        def iou(a, b, inside):
            a, b = a & inside, b & inside
            return (a & b).sum() / max((a | b).sum(), 1)

        base = shade("base", warp_args([1, 0, 0, 0, 1, 0, 0, 0, 1]))
        s0, a0 = channel(base, "shade.A") >= 0.5, channel(base, "A") >= 0.5
        rows = []
        dx, dy = 40, 24
        moved = shade("move", warp_args([1, 0, 0, 0, 1, 0, dx, dy, 1]))
        sm, am = channel(moved, "shade.A") >= 0.5, channel(moved, "A") >= 0.5
        rows.append((f"translate +{dx},+{dy} px", iou(s0[:H - dy, :W - dx], sm[dy:, dx:], a0[:H - dy, :W - dx] & am[dy:, dx:])))
        turned = shade("rot", ["--rotate:center=%g,%g:recompute_roi=0" % (CX, CY), "6"])
        sr, ar = back(turned, ["--rotate:center=%g,%g:recompute_roi=0" % (CX, CY), "-6"], "rot")
        rows.append(("rotate 6 deg", iou(s0, sr, a0 & ar)))
        small = shade("small", warp_args(scale_matrix(0.8)))
        ss, as_ = back(small, warp_args(scale_matrix(1 / 0.8)), "small")
        rows.append(("scale 0.8", iou(s0, ss, a0 & as_)))
        half = shade("half", warp_args([1, 0, 0, 0, 1, 0, 0, 0, 1]), ("--scale", "0.5"))
        sh, ah = channel(half, "shade.A") >= 0.5, channel(half, "A") >= 0.5
        full = channel(base, "shade.A")[:H // 2 * 2, :W // 2 * 2].reshape(H // 2, 2, W // 2, 2).mean(axis=(1, 3))
        inside = ah & (channel(base, "A")[::2, ::2] >= 0.5)
        rows.append(("proxy 0.5", iou(full >= 0.5, sh, inside)))
        print(f"{'transform':22} {'IoU':>6}   params: {' '.join(args.params) or '(defaults)'}")
        for name, v in rows:
            print(f"{name:22} {v:6.3f}")
        print(f"{'proxy 0.5 shade share':22} {sh[inside].mean():6.3f} (full, box-averaged: {(full >= 0.5)[inside].mean():.3f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
