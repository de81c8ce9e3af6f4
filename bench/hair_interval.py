#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Benchmark: issue 9's HairInbetween target end to end through `celfx`.

A 24-frame interval (keys at frames 1 and 25, files only there) of 30 locks
of 20 links (jointCount=21) at 1920x1080, simulated, selected and rendered
by `celfx --threads N --fx org.celfx.HairInbetween`, beside a named peer
measured in the same run: `celfx --threads N` copying the node's 25 output
frames (passthrough: read + write of the same frames and layers). Prints the
median wall time of each over --runs runs, the ratio, and celfx -v's
per-frame phases of the node run (target: the node run under 2 s on 2
threads). Run on demand:

    python3 bench/hair_interval.py --celfx build/bin/celfx --plugin-path build/OFX/Plugins [--runs 3]
"""
import argparse
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
import OpenImageIO as oiio

W, H, LOCKS = 1920, 1080, 30


def key(length, swing, bend):
    """30 tapered strands hanging from a head line, turned by swing (+ bend)
    from straight down; premultiplied RGBA, rows from the top."""
    img = np.zeros((H, W, 4), np.float32)
    spacing = (W - 200) / (LOCKS - 1)
    for lock in range(LOCKS):
        p = np.array([100 + lock * spacing, 60.0])
        pts, rad = [], []
        for i in range(101):
            t = i / 100
            pts.append(p.copy())
            rad.append(9.0 * (1 - t) + 1.0)
            a = swing + bend * t + 0.01 * lock
            p = p + (length / 100) * np.array([math.sin(a), math.cos(a)])
        pts, rad = np.array(pts), np.array(rad)
        x1, y1 = np.maximum(0, pts.min(0).astype(int) - 12)
        x2, y2 = np.minimum([W, H], pts.max(0).astype(int) + 12)
        ys, xs = np.mgrid[y1:y2, x1:x2]
        q = np.stack([xs + 0.5, ys + 0.5], -1)[..., None, :]
        d = (np.sqrt(((q - pts) ** 2).sum(-1)) - rad).min(-1)
        a = np.clip(0.5 - d, 0, 1)[..., None]
        line = (d > -2.0)[..., None]
        rgb = np.where(line, [0.08, 0.04, 0.03], [0.45, 0.25, 0.12])
        sub = img[y1:y2, x1:x2]
        sub[..., :3] = rgb * a + sub[..., :3] * (1 - a)
        sub[..., 3:] = a + sub[..., 3:] * (1 - a)
    return img


def write(path, px):
    spec = oiio.ImageSpec(W, H, 4, "half")
    spec.attribute("compression", "zip")
    out = oiio.ImageOutput.create(path)
    out.open(path, spec)
    out.write_image(px)
    out.close()


def timed(cmd):
    t0 = time.perf_counter()
    run = subprocess.run(cmd, check=True, capture_output=True, text=True)
    return time.perf_counter() - t0, run.stdout + run.stderr


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--celfx", required=True)
    ap.add_argument("--plugin-path", required=True)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        write(os.path.join(d, "keys.0001.exr"), key(300, 0.05, -0.1))
        write(os.path.join(d, "keys.0025.exr"), key(290, -0.5, -0.2))
        base = [args.celfx, "--plugin-path", args.plugin_path, "--threads", str(args.threads)]
        node = base + [os.path.join(d, "keys.####.exr"), "--frames", "1-25", "-v", "--fx", "org.celfx.HairInbetween",
                       "jointCount=21", "-o", os.path.join(d, "out.####.exr")]
        peer = base + [os.path.join(d, "out.####.exr"), "--frames", "1-25", "-o", os.path.join(d, "copy.####.exr")]
        tn, tp, log = [], [], ""
        for _ in range(args.runs):
            t, log = timed(node)
            tn.append(t)
            tp.append(timed(peer)[0])
        n, p = statistics.median(tn), statistics.median(tp)
        phases = [line for line in log.splitlines() if "per frame" in line]
        print(f"HairInbetween, 30 locks x 20 links, 24-frame interval, {W}x{H}, --threads {args.threads} "
              f"(median of {args.runs}, wall):")
        print(f"  node run (celfx, simulated + selected + rendered + written): {n:.3f} s "
              f"(target < 2 s: {'met' if n < 2 else 'MISSED'})")
        print(f"  peer (celfx passthrough of the node's 25 output frames):    {p:.3f} s")
        print(f"  ratio node / peer: {n / p:.2f}")
        for line in phases:
            print("  node " + line.strip())
    return 0


if __name__ == "__main__":
    sys.exit(main())
