#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Benchmark: ShadowCaster over a plate on a 1920x1080 16-frame EXR sequence,
with where celfx's time goes per frame, against oiiotool doing the same reads
and writes (the character and the plate in, 16 channels out, zip), in one run.

Runs, interleaved (median of --runs each):
  oiiotool        reads both sequences, writes 16 float channels per frame
  oiiotool half   the same, 16 half channels: the peer of celfx default,
                  which writes half too (like with like: each celfx run is
                  compared with the oiiotool run of its output type)
  celfx today     what celfx did before multi-plane: one render per output
                  layer, float outputs, each frame written before the next
                  renders (CELFX_HOST_NO_MULTIPLANE=1 CELFX_NO_WRITE_OVERLAP=1,
                  --node-type float, --keep-data-window: outputs written
                  over the node's whole region of definition)
  celfx float     one render per frame, float outputs, frame N written while
                  frame N+1 renders, outputs over the pixels they cover
  celfx default   one render per frame, layers as the node declares (half)
Prints celfx's per-frame phases (read, colour, host copies, render, write;
from `celfx -v`), the ratios to oiiotool and the speed-up of the defaults over
today's. Run on demand:

    python3 bench/frame_phases.py --celfx build/bin/celfx --plugin-path build/OFX/Plugins [--runs 3] [--threads 2]
"""
import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

CHANNELS = ",".join(["R", "G", "B", "A"] + [f"{l}.{c}" for l in ("character", "comp", "shadow") for c in "RGBA"])


def timed(cmd, env):
    t0 = time.perf_counter()
    r = subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=env)
    return time.perf_counter() - t0, r.stderr


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--celfx", required=True)
    ap.add_argument("--plugin-path", required=True)
    ap.add_argument("--oiiotool", default=shutil.which("oiiotool") or "oiiotool")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--frames", type=int, default=16)
    ap.add_argument("--size", default="1920x1080")
    args = ap.parse_args()
    w, h = (int(v) for v in args.size.split("x"))
    last = args.frames

    with tempfile.TemporaryDirectory() as tmp:
        p = lambda name: os.path.join(tmp, name)  # noqa: E731
        # A character: an opaque figure standing on the lower third, cropped to
        # the frame; a noisy plate. Every frame the same pixels.
        x0, x1, y0, y1 = w * 2 // 5, w * 3 // 5, h // 4, h * 5 // 6
        subprocess.run([args.oiiotool, "--pattern", "constant:color=0,0,0,0", args.size, "4",
                        "--box:color=0.8,0.5,0.3,1:fill=1", f"{x0},{y0},{x1},{y1}", "-d", "half",
                        "--compression", "zip", "-o", p("char.0001.exr")], check=True)
        subprocess.run([args.oiiotool, "--pattern", "noise:type=uniform:min=0:max=1", args.size, "4",
                        "-d", "half", "--compression", "zip", "-o", p("plate.0001.exr")], check=True)
        for f in range(2, last + 1):
            for n in ("char", "plate"):
                shutil.copy(p(f"{n}.0001.exr"), p(f"{n}.{f:04d}.exr"))
        env = dict(os.environ, OFX_PLUGIN_PATH=args.plugin_path, OCIO="")
        legacy = dict(env, CELFX_HOST_NO_MULTIPLANE="1", CELFX_NO_WRITE_OVERLAP="1")
        celfx = [args.celfx, "--no-progress", "-v", "--threads", str(args.threads), p("char.####.exr"), "--frames",
                 f"1-{last}", "--fx", "org.celfx.ShadowCaster", "--clip", "Background=" + p("plate.####.exr"),
                 "--compression", "zip"]
        def oiiotool(dtype):
            return ([args.oiiotool, "--threads", str(args.threads), "--frames", f"1-{last}", p("char.#.exr"),
                     p("plate.#.exr"), "--chappend", "--dup", "--chappend", "--chnames", CHANNELS, "-d", dtype,
                     "--compression", "zip", "-o", p(f"oiio_{dtype}.#.exr")], env)

        runs = {
            "oiiotool": oiiotool("float"),
            "oiiotool half": oiiotool("half"),
            "celfx today": (celfx + ["--node-type", "float", "--keep-data-window", "-o", p("today.####.exr")], legacy),
            "celfx float": (celfx + ["--node-type", "float", "-o", p("float.####.exr")], env),
            "celfx default": (celfx + ["-o", p("default.####.exr")], env),
        }
        times = {k: [] for k in runs}
        phases = {}
        for _ in range(args.runs):
            for name, (cmd, e) in runs.items():  # interleaved, so drift hits every run alike
                t, err = timed(cmd, e)
                times[name].append(t)
                m = re.search(r"per frame: (.*)", err)
                if m:
                    phases[name] = m.group(1)
        med = {k: statistics.median(v) for k, v in times.items()}
        print(f"ShadowCaster over a plate, {args.size} x {last} frames, {args.threads} threads, "
              f"median of {args.runs} runs")
        for name in runs:
            line = f"  {name:14s} {med[name] * 1000 / last:7.1f} ms/frame"
            if name in phases:
                line += f"   ({phases[name]})"
            print(line)
        for name, peer in (("celfx today", "oiiotool"), ("celfx float", "oiiotool"),
                           ("celfx default", "oiiotool half")):
            print(f"  ratio {name} / {peer} = {med[name] / med[peer]:.2f}")
        print(f"  speed-up of celfx default over celfx today = {med['celfx today'] / med['celfx default']:.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
